// Experiment E1 (Table 3.1) on the simulated plant: subject A strapped, 40 dB SNR
// position noise, thesis gains; prints our table beside the thesis's.
#include <gtest/gtest.h>

#include <cstdio>

#include "ulel/experiments/thesis_e1.hpp"

using namespace ulel;

TEST(SlowAdaptiveThesisE1, EstimatorBetterThanWithoutOnEveryJoint) {
  const auto r = experiments::runThesisE1();
  const auto row = [](const char* l, const experiments::ThesisE1Column& c) {
    std::printf("%-16s rte %.3f %.3f %.3f %%  max|tau| %.2f %.2f %.2f Nm  max|e| %.4f %.4f %.4f rad\n", l,
                c.rte_percent[0], c.rte_percent[1], c.rte_percent[2], c.max_tau_Nm[0], c.max_tau_Nm[1], c.max_tau_Nm[2],
                c.max_abs_error_rad[0], c.max_abs_error_rad[1], c.max_abs_error_rad[2]);
  };
  row("ours without", r.without_estimator);
  row("ours with", r.with_estimator);
  row("thesis without", r.thesis_without_estimator);
  row("thesis with", r.thesis_with_estimator);
  EXPECT_TRUE(r.estimator_better_on_every_joint);
  for (int j = 0; j < 3; ++j) {
    EXPECT_LT(r.with_estimator.rte_percent[j], r.without_estimator.rte_percent[j]) << j;
    // Thesis: without the estimator the torques are "higher and oscillating".
    EXPECT_LT(r.with_estimator.max_tau_Nm[j], r.without_estimator.max_tau_Nm[j]) << j;
  }
  // The run really moved each joint through its E1 amplitude.
  EXPECT_EQ(r.with_estimator.cycles, r.without_estimator.cycles);
  EXPECT_GT(r.with_estimator.cycles, 30000);
}
