// Conservation and equilibrium of the simulated plant's exact rigid body.
#include <gtest/gtest.h>

#include <cmath>

#include "plant_test_configs.hpp"
#include "ulel/model/dynamics.hpp"

namespace {
using ulel::Vec3;
using namespace ulel::sim;

// Largest |E(t) - E(0)| over 10 s of free motion, relative to the peak kinetic
// energy (the energy being exchanged; the potential's zero is arbitrary).
double relativeEnergyDrift(const PlantConfig& config, const Vec3& q0, const Vec3& dq0) {
  Plant plant(config);
  plant.reset(q0, dq0);
  const double e0 = plant.mechanicalEnergy();
  double max_drift = 0.0, max_kinetic = 0.0;
  for (int k = 0; k < 10000; ++k) {
    plant.step(Vec3::Zero());
    const double e = plant.mechanicalEnergy();
    max_drift = std::max(max_drift, std::abs(e - e0));
    // Kinetic energy with rotor inertia: 1/2 dq^T (M + diag Ia) dq.
    Vec3 dq = plant.state().dq_radps;
    auto M = ulel::model::inertiaMatrix(config.device.geometry, plant.trueExoskeletonChi() + plant.armChi(),
                                        plant.state().q_rad);
    M.diagonal() += plant.reflectedInertia();
    max_kinetic = std::max(max_kinetic, 0.5 * dq.dot(M * dq));
  }
  EXPECT_GT(max_kinetic, 0.5) << "the motion must actually exchange energy";
  return max_drift / max_kinetic;
}

TEST(PlantEnergy, ConservedWithoutArm) {
  const PlantConfig c = plant_test::idealConfig();
  EXPECT_LT(relativeEnergyDrift(c, Vec3(1.2, 0.4, 0.6), Vec3(0.5, -1.0, 2.0)), 1e-6);
}

TEST(PlantEnergy, ConservedWithArmAndWithoutReflectedInertia) {
  PlantConfig c = plant_test::idealConfig();
  c.arm = plant_test::rigidSubjectA();
  EXPECT_LT(relativeEnergyDrift(c, Vec3(1.2, 0.4, 0.6), Vec3(0.5, -1.0, 2.0)), 1e-6);
  c.include_reflected_inertia = false;
  EXPECT_LT(relativeEnergyDrift(c, Vec3(1.2, 0.4, 0.6), Vec3(0.5, -1.0, 2.0)), 1e-6);
}

TEST(PlantEnergy, FrictionDissipates) {
  PlantConfig c = plant_test::idealConfig();
  c.friction = FrictionModel::SmoothCoulomb;
  Plant plant(c);
  plant.reset(Vec3(1.2, 0.4, 0.6), Vec3(0.5, -1.0, 2.0));
  double e_prev = plant.mechanicalEnergy();
  for (int k = 0; k < 2000; ++k) {
    plant.step(Vec3::Zero());
    const double e = plant.mechanicalEnergy();
    EXPECT_LE(e, e_prev + 1e-9) << "at step " << k;
    e_prev = e;
  }
}

// Gravity-only equilibrium of chi_nom by hand: G3 = g (MX3 s3 + MY3 c3) c12 = 0
// -> q3 = atan2(-MY3, MX3); then G2 = 0 -> tan(q1+q2) = -MY2R / (MX2R + MX3 c3 - MY3 s3);
// then G1 - G2 = g (MX1R s1 + MY1 c1) = 0 -> tan q1 = -MY1 / MX1R.
Vec3 handEquilibrium(const ulel::Chi& chi) {
  const double q3 = std::atan2(-chi[12], chi[11]);
  const double a = chi[4] + chi[11] * std::cos(q3) - chi[12] * std::sin(q3);
  const double q12 = std::atan2(-chi[5], a);
  const double q1 = std::atan2(-chi[2], chi[1]);
  return {q1, q12 - q1, q3};
}

TEST(PlantEquilibrium, RestsWhereGravityVanishes) {
  const PlantConfig c = plant_test::idealConfig();
  const Vec3 qs = handEquilibrium(c.device.chi);
  ASSERT_LT(ulel::model::gravityVector(c.device.geometry, c.device.chi, qs).norm(), 1e-12);
  Plant plant(c);
  plant.reset(qs);
  for (int k = 0; k < 5000; ++k) plant.step(Vec3::Zero());
  EXPECT_LT((plant.state().q_rad - qs).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(plant.state().dq_radps.norm(), 1e-9);
}

TEST(PlantEquilibrium, MovesWhenStartedOffIt) {
  const PlantConfig c = plant_test::idealConfig();
  const Vec3 qs = handEquilibrium(c.device.chi);
  Plant plant(c);
  plant.reset(qs + Vec3(0.05, 0.05, 0.05));
  double max_speed = 0.0;
  for (int k = 0; k < 3000; ++k) {
    plant.step(Vec3::Zero());
    max_speed = std::max(max_speed, plant.state().dq_radps.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(max_speed, 0.05);
}

}  // namespace
