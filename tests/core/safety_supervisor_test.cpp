// The supervisor's check() on synthetic inputs: each rule trips at its bound,
// with the documented action, flag and offending value.
#include "ulel/session/safety_supervisor.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace ulel::session {
namespace {

class SafetySupervisorTest : public ::testing::Test {
 protected:
  SafetySupervisorTest() : config_(SafetyConfig::fromDevice(model::defaultDeviceConfig())), sup_(config_) {
    measured_.q_rad = Vec3(0.5, 1.0, 0.0);
    ref_.q_rad = measured_.q_rad;
  }
  SafetyVerdict check(SupervisionScope scope = SupervisionScope::Tracking) {
    SafetyInput in;
    in.measured = &measured_;
    in.reference = &ref_;
    in.u_Nm = u_;
    in.tau_h_hat_Nm = tau_h_ ? &*tau_h_ : nullptr;
    in.lateness_s = lateness_s_;
    in.consecutive_overruns = overruns_;
    in.backend_ok = backend_ok_;
    in.scope = scope;
    return sup_.check(in);
  }
  SafetyConfig config_;
  SafetySupervisor sup_;
  JointState measured_;
  trajectory::ReferenceSample ref_;
  Vec3 u_ = Vec3(1.0, 1.0, 0.1);
  std::optional<Vec3> tau_h_;
  double lateness_s_ = 0.0;
  std::uint32_t overruns_ = 0;
  bool backend_ok_ = true;
};

TEST_F(SafetySupervisorTest, NominalStatePassesUnchanged) {
  const SafetyVerdict v = check();
  EXPECT_EQ(v.action, SafetyAction::None);
  EXPECT_EQ(v.flags, 0u);
  EXPECT_EQ(v.u_Nm, u_);
}

TEST_F(SafetySupervisorTest, DefaultsComeFromTheDeviceTables) {
  const auto dev = model::defaultDeviceConfig();
  EXPECT_DOUBLE_EQ(config_.joints[1].device_min_rad, dev.joints[1].q_min_rad + 0.02);
  EXPECT_DOUBLE_EQ(config_.joints[2].device_max_rad, dev.joints[2].q_max_rad - 0.02);
  EXPECT_DOUBLE_EQ(config_.joints[0].max_torque_Nm, 85.08);  // Table 2.1 nominal torque
}

TEST_F(SafetySupervisorTest, TorqueAboveTheLimitIsSaturatedWithSign) {
  u_ = Vec3(-100.0, 5.0, 7.0);  // joint 0 limit 85.08, joint 2 limit 6.72
  const SafetyVerdict v = check();
  EXPECT_EQ(v.action, SafetyAction::Saturate);
  EXPECT_EQ(v.flags, bit(SafetyRule::TorqueLimit));
  EXPECT_DOUBLE_EQ(v.u_Nm[0], -85.08);
  EXPECT_DOUBLE_EQ(v.u_Nm[1], 5.0);
  EXPECT_DOUBLE_EQ(v.u_Nm[2], 6.72);
  EXPECT_EQ(v.joint, 0);
}

TEST_F(SafetySupervisorTest, RangeOfMotionOnMeasuredAndReference) {
  measured_.q_rad[1] = config_.joints[1].device_max_rad + 1e-3;
  ref_.q_rad = measured_.q_rad;
  SafetyVerdict v = check();
  EXPECT_EQ(v.action, SafetyAction::ControlledStop);
  EXPECT_EQ(v.rule, SafetyRule::RangeOfMotion);
  EXPECT_EQ(v.joint, 1);
  EXPECT_DOUBLE_EQ(v.limit, config_.joints[1].device_max_rad);
  // Patient ROM tighter than the device's.
  config_.joints[2].patient_max_rad = 0.2;
  SafetySupervisor tight(config_);
  measured_.q_rad = Vec3(0.5, 1.0, 0.25);
  ref_.q_rad = measured_.q_rad;
  SafetyInput in;
  in.measured = &measured_;
  in.reference = &ref_;
  v = tight.check(in);
  EXPECT_EQ(v.rule, SafetyRule::RangeOfMotion);
  EXPECT_EQ(v.joint, 2);
  EXPECT_DOUBLE_EQ(v.limit, 0.2);
  // Not checked while braking (a controlled stop near a limit must not re-trip).
  in.scope = SupervisionScope::Braking;
  EXPECT_EQ(tight.check(in).action, SafetyAction::None);
}

TEST_F(SafetySupervisorTest, VelocityLimit) {
  measured_.dq_radps[2] = -(config_.joints[2].max_speed_radps + 0.01);
  const SafetyVerdict v = check();
  EXPECT_EQ(v.action, SafetyAction::ControlledStop);
  EXPECT_EQ(v.rule, SafetyRule::Velocity);
  EXPECT_EQ(v.joint, 2);
  EXPECT_EQ(check(SupervisionScope::Braking).action, SafetyAction::None);  // the stop is decelerating
}

TEST_F(SafetySupervisorTest, TrackingErrorIsASafeStopWithZeroTorque) {
  ref_.q_rad[0] += 0.21;
  const SafetyVerdict v = check();
  EXPECT_EQ(v.action, SafetyAction::SafeStop);
  EXPECT_EQ(v.rule, SafetyRule::TrackingError);
  EXPECT_NEAR(v.value, 0.21, 1e-12);
  EXPECT_EQ(v.u_Nm, Vec3::Zero());
  ref_.q_rad[0] -= 0.02;  // 0.19 < 0.2
  EXPECT_EQ(check().action, SafetyAction::None);
}

TEST_F(SafetySupervisorTest, InteractionTorqueHoldsOnlyWhileTracking) {
  tau_h_ = Vec3(0.0, -3.5, 0.0);  // elbow bound 3 N·m
  SafetyVerdict v = check();
  EXPECT_EQ(v.action, SafetyAction::Hold);
  EXPECT_EQ(v.rule, SafetyRule::InteractionTorque);
  EXPECT_EQ(v.joint, 1);
  EXPECT_DOUBLE_EQ(v.value, -3.5);
  EXPECT_EQ(check(SupervisionScope::Holding).action, SafetyAction::None);
  tau_h_.reset();  // no observer: rule inactive
  EXPECT_EQ(check().action, SafetyAction::None);
}

TEST_F(SafetySupervisorTest, NonFiniteAnywhereIsASafeStop) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  measured_.q_rad[1] = nan;
  EXPECT_EQ(check().rule, SafetyRule::NonFinite);
  EXPECT_EQ(check(SupervisionScope::Passive).action, SafetyAction::SafeStop);
  measured_.q_rad[1] = 1.0;
  ref_.ddq_radps2[0] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(check().rule, SafetyRule::NonFinite);
  ref_.ddq_radps2[0] = 0.0;
  u_[2] = nan;
  SafetyVerdict v = check();
  EXPECT_EQ(v.rule, SafetyRule::NonFinite);
  EXPECT_EQ(v.u_Nm, Vec3::Zero());
  u_[2] = 0.0;
  tau_h_ = Vec3(0.0, nan, 0.0);
  EXPECT_EQ(check().rule, SafetyRule::NonFinite);
}

TEST_F(SafetySupervisorTest, DeadlineWatchdogOnLatenessOrRunOfOverruns) {
  lateness_s_ = 0.0051;
  SafetyVerdict v = check(SupervisionScope::Passive);
  EXPECT_EQ(v.rule, SafetyRule::DeadlineWatchdog);
  EXPECT_EQ(v.action, SafetyAction::SafeStop);
  lateness_s_ = 0.004;
  overruns_ = 9;
  EXPECT_EQ(check().action, SafetyAction::None);
  overruns_ = 10;
  EXPECT_EQ(check().rule, SafetyRule::DeadlineWatchdog);
}

TEST_F(SafetySupervisorTest, BackendHealthAndLimitSwitch) {
  backend_ok_ = false;
  EXPECT_EQ(check(SupervisionScope::Passive).rule, SafetyRule::BackendHealth);
  backend_ok_ = true;
  measured_.comm_timeout = true;
  EXPECT_EQ(check().rule, SafetyRule::BackendHealth);
  measured_.comm_timeout = false;
  measured_.joints[2].drive_fault = true;
  SafetyVerdict v = check();
  EXPECT_EQ(v.rule, SafetyRule::BackendHealth);
  EXPECT_EQ(v.joint, 2);
  measured_.joints[2].drive_fault = false;
  measured_.joints[0].limit_switch_low = true;
  v = check();
  EXPECT_EQ(v.rule, SafetyRule::LimitSwitch);
  EXPECT_EQ(v.action, SafetyAction::SafeStop);
  EXPECT_EQ(v.joint, 0);
}

TEST_F(SafetySupervisorTest, SeverestActionWinsAndAllFlagsAreReported) {
  u_[0] = 200.0;                  // saturate
  measured_.dq_radps[1] = 10.0;   // controlled stop
  measured_.comm_timeout = true;  // safe stop
  const SafetyVerdict v = check();
  EXPECT_EQ(v.action, SafetyAction::SafeStop);
  EXPECT_EQ(v.rule, SafetyRule::BackendHealth);
  EXPECT_EQ(v.flags, bit(SafetyRule::TorqueLimit) | bit(SafetyRule::Velocity) | bit(SafetyRule::BackendHealth));
}

TEST(SafetyConfigValidation, NamesTheOffendingField) {
  SafetyConfig c = SafetyConfig::fromDevice(model::defaultDeviceConfig());
  c.joints[1].patient_max_rad = 3.0;
  const auto error = validate(c);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->find("joints[1]"), std::string::npos) << *error;
  EXPECT_THROW(SafetySupervisor{c}, std::invalid_argument);
  c = SafetyConfig::fromDevice(model::defaultDeviceConfig());
  c.joints[0].max_torque_Nm = -1.0;
  EXPECT_NE(validate(c)->find("joints[0].max_torque_Nm"), std::string::npos);
  c = SafetyConfig::fromDevice(model::defaultDeviceConfig());
  c.max_consecutive_overruns = 0;
  EXPECT_TRUE(validate(c).has_value());
}

}  // namespace
}  // namespace ulel::session
