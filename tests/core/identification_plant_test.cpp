// Identification experiments (online | ls) on the simulated plant against the
// plant's true parameters (trueExoskeletonChi + armChi).
#include <gtest/gtest.h>

#include <cstdio>

#include "ulel/experiments/identification.hpp"
#include "ulel/model/device_config.hpp"

using namespace ulel;
using experiments::IdentificationMethod;

namespace {
void print(const char* label, const experiments::IdentificationResult& r) {
  std::printf("%s: rel torque error %.3f %% (floor with true chi %.3f %%), rel model error %.3f %%\n", label,
              100 * r.relative_torque_error, 100 * r.relative_torque_error_true_chi, 100 * r.relative_model_error);
  for (int i = 0; i < kParams; ++i)
    std::printf("  %-5s true %9.4f est %9.4f  rel %8.2f %%\n", model::chiNames()[static_cast<size_t>(i)], r.chi_true[i],
                r.chi_estimated[i], 100 * r.rel_error[i]);
  if (r.friction)
    for (size_t j = 0; j < 3; ++j)
      std::printf("  ramps joint %zu: Fc %.4f Fv %.4f\n", j + 1, (*r.friction)[j].coulomb_Nm,
                  (*r.friction)[j].viscous_Nmsprad);
}

experiments::IdentificationResult run(IdentificationMethod m, std::optional<double> snr,
                                      std::optional<sim::HumanArmConfig> subject = std::nullopt) {
  experiments::IdentificationOptions o;
  o.method = m;
  o.position_snr_db = snr;
  o.subject = subject;
  return experiments::runIdentification(o);
}
}  // namespace

TEST(SlowIdentificationPlant, NoiseFreeBothMethodsRecoverThePlantModel) {
  // Without noise the only mismatch left is filtering, actuator lag/delay and the
  // plant's smooth friction: the identified model must reproduce the true torque
  // to ~1 % and the dominant parameters to a few percent.
  for (auto m : {IdentificationMethod::Online, IdentificationMethod::LeastSquares}) {
    const auto r = run(m, std::nullopt);
    print(m == IdentificationMethod::Online ? "online, no noise" : "ls, no noise", r);
    EXPECT_LT(r.relative_model_error, 0.02);
    EXPECT_LT(r.relative_torque_error, 0.02);
    EXPECT_LE(r.relative_torque_error, r.relative_torque_error_true_chi * 1.0001);  // LS/online fit the data
    for (int i : {1, 4, 5})  // MX1R, MX2R, MY2R: the gravity terms
      EXPECT_LT(r.rel_error[i], 0.03) << model::chiNames()[static_cast<size_t>(i)];
    if (m == IdentificationMethod::LeastSquares) {  // the CAD box keeps it physical
      ASSERT_TRUE(r.identified_device.has_value()) << r.device_problem;
      EXPECT_EQ(r.identified_device->chi, r.chi_estimated);
    } else if (!r.identified_device) {  // online is unconstrained: refused with the field named
      EXPECT_NE(r.device_problem.find("chi."), std::string::npos);
    }
  }
}

TEST(SlowIdentificationPlant, FortyDbNoiseOnlineAndLsNearTheirNoiseFloor) {
  // 40 dB SNR position noise: the filtered signals themselves disagree with the
  // true model by relative_torque_error_true_chi (the floor). Both methods must
  // fit the data at least as well as the true parameters do, and the identified
  // model must stay within 5 % of the true torque on noise-free states
  // (observed ~3 %, set mostly by the SVF-filtered noise in ddq_f).
  for (auto m : {IdentificationMethod::Online, IdentificationMethod::LeastSquares}) {
    const auto r = run(m, 40.0);
    print(m == IdentificationMethod::Online ? "online, 40 dB" : "ls, 40 dB", r);
    EXPECT_LT(r.relative_torque_error, r.relative_torque_error_true_chi);
    EXPECT_LT(r.relative_model_error, 0.05);
    EXPECT_LT(r.rel_error[1], 0.05);  // MX1R: shoulder gravity, the largest torque
    if (m == IdentificationMethod::LeastSquares) {
      for (size_t j = 0; j < 3; ++j) {  // ramps (eq. 2.26)
        EXPECT_NEAR((*r.friction)[j].coulomb_Nm, r.chi_true[13 + static_cast<int>(j)],
                    0.2 * r.chi_true[13 + static_cast<int>(j)])
            << j;
        EXPECT_NEAR((*r.friction)[j].viscous_Nmsprad, r.chi_true[16 + static_cast<int>(j)],
                    0.3 * r.chi_true[16 + static_cast<int>(j)])
            << j;
      }
    }
  }
}

TEST(SlowIdentificationPlant, WithSubjectTheArmIsPartOfTheIdentifiedParameters) {
  const auto r = run(IdentificationMethod::LeastSquares, std::nullopt, sim::HumanArmConfig::subjectA());
  print("ls, subject A, no noise", r);
  // The arm's passive stiffness/damping is not in chi: allow a little more.
  EXPECT_LT(r.relative_model_error, 0.05);
  EXPECT_LT(r.rel_error[1], 0.05);  // MX1R now includes the arm (true value ~30 % above CAD)
}

TEST(IdentificationPlant, RejectsBadOptionsAndMethodNames) {
  EXPECT_EQ(experiments::parseIdentificationMethod("ls"), IdentificationMethod::LeastSquares);
  EXPECT_THROW((void)experiments::parseIdentificationMethod("rls"), std::invalid_argument);
  experiments::IdentificationOptions o;
  o.duration_s = 5.0;
  EXPECT_THROW((void)experiments::runIdentification(o), std::invalid_argument);
}
