// Friction models and the stretch reflex of the simulated plant.
#include <gtest/gtest.h>

#include <cmath>

#include "plant_test_configs.hpp"
#include "ulel/model/dynamics.hpp"

namespace {
using ulel::Vec3;
using namespace ulel::sim;

PlantConfig stickSlip() {
  PlantConfig c = plant_test::idealConfig();
  c.friction = FrictionModel::StickSlip;
  c.stiction_ratio = 1.5;
  return c;
}

TEST(PlantFriction, StickSlipSticksBelowBreakaway) {
  const PlantConfig c = stickSlip();
  Plant plant(c);
  const Vec3 q(0.5, 0.9, 0.1);
  const Vec3 G = ulel::model::gravityVector(c.device.geometry, c.device.chi, q);
  const Vec3 fs = 1.5 * c.device.chi.segment<3>(13);
  plant.reset(q);
  // Net torque 0.9 Fs beyond gravity on every joint: held by stiction.
  for (int k = 0; k < 500; ++k) plant.step(G + 0.9 * fs);
  EXPECT_LT((plant.state().q_rad - q).norm(), 1e-12);
  EXPECT_EQ(plant.state().dq_radps, Vec3::Zero());
}

TEST(PlantFriction, StickSlipBreaksAwayAbove) {
  const PlantConfig c = stickSlip();
  Plant plant(c);
  const Vec3 q(0.5, 0.9, 0.1);
  const Vec3 G = ulel::model::gravityVector(c.device.geometry, c.device.chi, q);
  const Vec3 fs = 1.5 * c.device.chi.segment<3>(13);
  plant.reset(q);
  // Only the wrist above breakaway: it moves, the others stay (coupling is small).
  const Vec3 tau = G + Vec3(0.5 * fs[0], 0.5 * fs[1], 1.1 * fs[2]);
  for (int k = 0; k < 200; ++k) plant.step(tau);
  EXPECT_GT(plant.state().q_rad[2] - q[2], 1e-3);
  EXPECT_LT(std::abs(plant.state().q_rad[0] - q[0]), 1e-6);
}

TEST(PlantFriction, SmoothCoulombOpposesMotion) {
  PlantConfig c = plant_test::idealConfig();
  c.friction = FrictionModel::SmoothCoulomb;
  c.device.geometry.gravity_mps2 = 0.0;
  Plant plant(c);
  plant.reset(Vec3(0.5, 0.9, 0.1), Vec3(0.0, 0.0, 1.0));
  const Vec3 a = plant.acceleration(Vec3(0.5, 0.9, 0.1), Vec3(0.0, 0.0, 1.0), Vec3::Zero(), 0.0);
  // With only the wrist moving (fast enough that tanh = 1), the friction torque is Fc3 + Fv3.
  Eigen::Matrix3d M = ulel::model::inertiaMatrix(c.device.geometry, c.device.chi, Vec3(0.5, 0.9, 0.1));
  M.diagonal() += c.device.reflectedInertia();
  const Vec3 h =
      ulel::model::coriolisMatrix(c.device.geometry, c.device.chi, Vec3(0.5, 0.9, 0.1), Vec3(0.0, 0.0, 1.0)) *
      Vec3(0.0, 0.0, 1.0);
  const Vec3 friction(0.0, 0.0, c.device.chi[15] * std::tanh(100.0) + c.device.chi[18]);
  EXPECT_LT((M * a + h + friction).norm(), 1e-9);
}

PlantConfig reflexConfig() {
  PlantConfig c = plant_test::idealConfig();
  c.arm = plant_test::rigidSubjectA();
  c.arm->reflex_gain_Nmsprad = Vec3(0.0, 2.0, 0.0);
  c.arm->reflex_threshold_radps = Vec3::Constant(0.3);
  c.device.geometry.gravity_mps2 = 0.0;
  return c;
}

TEST(PlantFriction, ReflexOnlyAboveThresholdVelocity) {
  const PlantConfig c = reflexConfig();
  Plant plant(c);
  const Vec3 q(0.5, 1.0, 0.0);
  Eigen::Matrix3d Ma = ulel::model::inertiaMatrix(c.device.geometry, plant.armChi(), q);
  for (double w : {0.1, 0.29, 0.5, 1.0, -0.8}) {
    plant.reset(q, Vec3(0.0, w, 0.0));
    const auto& s = plant.state();
    const Vec3 coriolis =
        ulel::model::coriolisMatrix(c.device.geometry, plant.armChi(), q, Vec3(0.0, w, 0.0)) * Vec3(0.0, w, 0.0);
    // tau_h + M_arm ddq + C_arm dq is the reflex alone here (no spring, damping or gravity).
    const Vec3 reflex = s.tau_h_Nm + Ma * s.ddq_radps2 + coriolis;
    const double expected = std::abs(w) > 0.3 ? -2.0 * (std::abs(w) - 0.3) * (w > 0 ? 1.0 : -1.0) : 0.0;
    EXPECT_NEAR(reflex[1], expected, 1e-9) << "w = " << w;
    EXPECT_NEAR(reflex[0], 0.0, 1e-9);
  }
}

}  // namespace
