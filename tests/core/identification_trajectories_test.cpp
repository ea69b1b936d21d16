// Reference motions of the identification and E1 experiments: derivatives
// against central finite differences, ranges, and the documented shape.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "ulel/experiments/excitation_trajectories.hpp"
#include "ulel/identify/identified_device.hpp"

using namespace ulel;

namespace {
void expectConsistentDerivatives(const trajectory::ReferenceTrajectory& r, double T) {
  const double h = 1e-5;
  for (double t = 0.013; t < T; t += 0.097) {
    const auto a = r.sample(t - h), b = r.sample(t), c = r.sample(t + h);
    EXPECT_LT((b.dq_radps - (c.q_rad - a.q_rad) / (2 * h)).cwiseAbs().maxCoeff(), 1e-5) << t;
    EXPECT_LT((b.ddq_radps2 - (c.dq_radps - a.dq_radps) / (2 * h)).cwiseAbs().maxCoeff(), 1e-4) << t;
  }
}
}  // namespace

TEST(IdentificationTrajectories, FourierExcitationIsSmoothAndStaysInsideTheRangeOfMotion) {
  const auto dev = model::defaultDeviceConfig();
  const experiments::FourierExcitation f(dev, 10.0, 0.1);
  expectConsistentDerivatives(f, 10.0);
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  for (int k = 0; k < 10000; ++k) {
    const Vec3 q = f.sample(k * 1e-3).q_rad;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  for (int j = 0; j < 3; ++j) {
    EXPECT_GE(lo[j], dev.joints[static_cast<size_t>(j)].q_min_rad + 0.1 - 1e-3) << j;
    EXPECT_LE(hi[j], dev.joints[static_cast<size_t>(j)].q_max_rad - 0.1 + 1e-3) << j;
    EXPECT_GT(hi[j] - lo[j], 0.5 * (dev.joints[static_cast<size_t>(j)].q_max_rad -
                                    dev.joints[static_cast<size_t>(j)].q_min_rad - 0.2));
  }
  EXPECT_TRUE(f.sample(3.0).q_rad.isApprox(f.sample(13.0).q_rad, 1e-9));  // periodic
}

TEST(IdentificationTrajectories, E1MovesOneJointAtATimeFromRestAtZero) {
  const experiments::E1Trajectory e;
  const double deg = std::numbers::pi / 180.0;
  EXPECT_TRUE(e.sample(0.0).q_rad.isZero());
  EXPECT_TRUE(e.sample(0.0).dq_radps.isZero());
  expectConsistentDerivatives(e, e.duration());
  // Peaks: shoulder 60 deg at 5 s, elbow 90 deg at 14 s, wrist +-30 deg at 23 s / 31 s.
  EXPECT_NEAR(e.sample(5.0).q_rad[0], 60 * deg, 1e-12);
  EXPECT_NEAR(e.sample(14.0).q_rad[1], 90 * deg, 1e-12);
  EXPECT_NEAR(e.sample(23.0).q_rad[2], 30 * deg, 1e-12);
  EXPECT_NEAR(e.sample(31.0).q_rad[2], -30 * deg, 1e-12);
  for (double t = 0.0; t < e.duration(); t += 0.01) {
    const Vec3 q = e.sample(t).q_rad;
    int moving = 0;
    for (int j = 0; j < 3; ++j) moving += std::abs(q[j]) > 1e-12;
    EXPECT_LE(moving, 1) << t;
  }
  EXPECT_TRUE(e.sample(e.duration()).q_rad.isZero(1e-12));
  EXPECT_DOUBLE_EQ(e.duration(), 36.0);
}

TEST(IdentificationTrajectories, ConstantVelocitySweepCruisesAtTheRequestedSpeed) {
  const experiments::ConstantVelocitySweep s(Vec3(0.2, 0.5, 0.0), 1, 1.7, 0.3, 0.5);
  expectConsistentDerivatives(s, s.duration());
  const double mid = 0.5 * (s.cruiseStart() + s.cruiseEnd());
  EXPECT_DOUBLE_EQ(s.sample(mid).dq_radps[1], 0.3);
  EXPECT_DOUBLE_EQ(s.sample(mid).ddq_radps2[1], 0.0);
  EXPECT_NEAR(s.sample(s.duration()).q_rad[1], 1.7, 1e-12);
  EXPECT_DOUBLE_EQ(s.sample(mid).q_rad[0], 0.2);  // others hold
  EXPECT_THROW(experiments::ConstantVelocitySweep(Vec3::Zero(), 0, 0.05, 0.3, 0.5), std::invalid_argument);
}

TEST(IdentificationTrajectories, IdentifiedDeviceConfigCarriesChiAndRefusesUnphysicalValues) {
  const auto base = model::defaultDeviceConfig();
  Chi chi = base.chi;
  chi[1] = 3.5;
  const auto d = identify::identifiedDeviceConfig(base, chi);
  EXPECT_EQ(d.chi, chi);
  EXPECT_EQ(d.joints[1].transmission_ratio, base.joints[1].transmission_ratio);
  chi[10] = -0.001;  // ZZ3 < 0
  try {
    (void)identify::identifiedDeviceConfig(base, chi);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ZZ3"), std::string::npos);
  }
}
