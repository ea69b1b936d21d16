// Passive resistance fit: tau_h = -k (q - q0) - b dq + c recovered from synthetic data.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ulel/identify/passive_resistance.hpp"

using namespace ulel;

TEST(IdentificationPassiveResistance, RecoversStiffnessViscosityAndRestAngleFromNoisyPassiveMotion) {
  // Elbow-like values (experiments.md): k = 1.2 N·m/rad about 107 deg, b = 0.05 s * k; wrist k = 1.
  const Vec3 k(0.0, 1.2, 1.0), b(0.0, 0.06, 0.05), rest(0.0, 107.0 * M_PI / 180.0, 0.05);
  identify::PassiveResistanceAccumulator acc(Vec3(0.0, 1.5, 0.0));
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.02);  // N·m, observer noise
  for (int n = 0; n < 200000; ++n) {
    const double t = n * 1e-3;
    const Vec3 q(0.5 * std::sin(0.4 * t), 1.0 + 0.7 * std::sin(0.9 * t), 0.5 * std::sin(1.3 * t + 0.3));
    const Vec3 dq(0.2 * std::cos(0.4 * t), 0.63 * std::cos(0.9 * t), 0.65 * std::cos(1.3 * t + 0.3));
    Vec3 tau = -k.cwiseProduct(q - rest) - b.cwiseProduct(dq);
    for (int j = 0; j < 3; ++j) tau[j] += noise(rng);
    acc.add(q, dq, tau);
  }
  for (int j : {1, 2}) {
    const auto f = acc.fit(j);
    ASSERT_TRUE(f.valid);
    EXPECT_NEAR(f.stiffness_Nmprad, k[j], 0.01 * k[j]) << j;
    EXPECT_NEAR(f.viscosity_Nmsprad, b[j], 0.1 * b[j]) << j;
    EXPECT_NEAR(f.rest_angle_rad, rest[j], 0.01) << j;
    EXPECT_NEAR(f.rms_residual_Nm, 0.02, 0.002) << j;  // the injected noise level
    EXPECT_GT(f.r_squared, 0.9);
  }
  // Joint 1 has no resistance: k, b ~ 0 and the fit explains nothing.
  const auto f0 = acc.fit(0);
  ASSERT_TRUE(f0.valid);
  EXPECT_NEAR(f0.stiffness_Nmprad, 0.0, 0.005);
  EXPECT_LT(f0.r_squared, 0.01);
}

TEST(IdentificationPassiveResistance, NoMotionIsReportedInvalidAndAccumulatorDoesNotAllocate) {
  identify::PassiveResistanceAccumulator acc;
  Eigen::internal::set_is_malloc_allowed(false);
  for (int n = 0; n < 1000; ++n) acc.add(Vec3(0.3, 0.3, 0.3), Vec3::Zero(), Vec3(1, 1, 1));
  const auto f = acc.fit(1);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_FALSE(f.valid);
  EXPECT_EQ(acc.samples(), 1000);
}
