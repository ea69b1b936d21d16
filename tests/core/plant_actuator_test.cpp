// Actuator model of the simulated plant: saturation, current-loop lag, delay.
#include <gtest/gtest.h>

#include <cmath>

#include "plant_test_configs.hpp"
#include "ulel/model/dynamics.hpp"

namespace {
using ulel::Vec3;
using namespace ulel::sim;

TEST(PlantActuator, SaturationClampsAtPeakTorque) {
  PlantConfig c = plant_test::idealConfig();
  c.saturate_torque = true;
  Plant plant(c);
  plant.reset(Vec3(0.5, 0.8, 0.0));
  plant.step(Vec3(1000.0, -1000.0, 5.0));
  const auto& j = c.device.joints;
  EXPECT_DOUBLE_EQ(plant.state().tau_motor_Nm[0], j[0].peak_torque_Nm);
  EXPECT_DOUBLE_EQ(plant.state().tau_motor_Nm[1], -j[1].peak_torque_Nm);
  EXPECT_DOUBLE_EQ(plant.state().tau_motor_Nm[2], 5.0);  // within the limit: untouched
}

TEST(PlantActuator, LagHasConfiguredTimeConstant) {
  PlantConfig c = plant_test::idealConfig();
  c.current_loop_time_constant_s = 0.02;  // 20 periods, so it can be sampled
  Plant plant(c);
  plant.reset(Vec3(0.5, 0.8, 0.0));
  const Vec3 cmd(10.0, 4.0, 1.0);
  for (int k = 0; k < 20; ++k) plant.step(cmd);
  // After one time constant: 1 - e^-1 = 63.2 % of the step.
  EXPECT_LT((plant.state().tau_motor_Nm - (1.0 - std::exp(-1.0)) * cmd).norm(), 1e-9);
  for (int k = 0; k < 80; ++k) plant.step(cmd);  // 5 T
  EXPECT_NEAR(plant.state().tau_motor_Nm[0], 10.0 * (1.0 - std::exp(-5.0)), 1e-9);
}

TEST(PlantActuator, LagIsIntegratedConsistentlyWithinThePeriod) {
  // With the lag on, the motion equals an ideal plant driven by the exact lagged torque
  // (cross-check against a fine explicit integration of the same ODE).
  PlantConfig c = plant_test::idealConfig();
  c.current_loop_time_constant_s = 0.0005;
  Plant plant(c);
  const Vec3 q0(0.5, 0.8, 0.1);
  plant.reset(q0);
  const Vec3 cmd(15.0, 6.0, 0.5);
  for (int k = 0; k < 50; ++k) plant.step(cmd);
  // Reference: semi-analytic RK4 with 100x finer steps through Plant::acceleration.
  Vec3 q = q0, dq = Vec3::Zero();
  const double h = 1e-3 / 400.0;
  for (int k = 0; k < 50 * 400; ++k) {
    const double t = k * h;
    auto tau = [&](double s) { return Vec3(cmd * (1.0 - std::exp(-s / 0.0005))); };
    const Vec3 a1 = plant.acceleration(q, dq, tau(t), t);
    const Vec3 a2 = plant.acceleration(q + 0.5 * h * dq, dq + 0.5 * h * a1, tau(t + 0.5 * h), t);
    const Vec3 a3 = plant.acceleration(q + 0.5 * h * (dq + 0.5 * h * a1), dq + 0.5 * h * a2, tau(t + 0.5 * h), t);
    const Vec3 a4 = plant.acceleration(q + h * (dq + 0.5 * h * a2), dq + h * a3, tau(t + h), t);
    q += h / 6.0 * (dq + 2.0 * (dq + 0.5 * h * a1) + 2.0 * (dq + 0.5 * h * a2) + (dq + h * a3));
    dq += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  }
  EXPECT_LT((plant.state().q_rad - q).norm(), 1e-8);
}

TEST(PlantActuator, DelayShiftsByOnePeriod) {
  PlantConfig c = plant_test::idealConfig();
  c.command_delay = true;
  Plant plant(c);
  plant.reset(Vec3(0.5, 0.8, 0.0));
  plant.step(Vec3(3.0, 2.0, 1.0));
  EXPECT_EQ(plant.state().tau_motor_Nm, Vec3::Zero());
  plant.step(Vec3(-1.0, 0.5, 0.2));
  EXPECT_EQ(plant.state().tau_motor_Nm, Vec3(3.0, 2.0, 1.0));
  plant.step(Vec3::Zero());
  EXPECT_EQ(plant.state().tau_motor_Nm, Vec3(-1.0, 0.5, 0.2));
}

TEST(PlantActuator, StepDoesNotAllocate) {
  Plant plant(plant_test::fullFidelityConfig());
  plant.reset(Vec3(0.5, 0.8, 0.0));
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 100; ++k) plant.step(Vec3(5.0, 2.0, 0.1));
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(plant.state().q_rad.allFinite());
}

TEST(PlantActuator, BadConfigIsRefusedWithFieldName) {
  PlantConfig c;
  c.substeps = 0;
  try {
    Plant p(c);
    ADD_FAILURE() << "accepted substeps = 0";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("substeps"), std::string::npos);
  }
  c = PlantConfig{};
  c.current_loop_time_constant_s = -1.0;
  EXPECT_THROW(Plant{c}, std::invalid_argument);
  c = PlantConfig{};
  c.position_signal_rms_rad[2] = 0.0;
  EXPECT_THROW(Plant{c}, std::invalid_argument);
}

}  // namespace
