// The simulated robot backend: lifecycle, lockstep stepping, brakes and every
// fault-injection hook, checked against the plant it wraps.
#include "ulel/hardware/simulated_robot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "ulel/model/dynamics.hpp"

namespace ulel::hardware {
namespace {

using session::BackendState;
using session::BackendStatus;
using session::JointCommand;
using session::JointState;

SimulatedRobotConfig config() {
  SimulatedRobotConfig c;
  c.q0_rad = Vec3(0.3, 1.0, 0.0);
  return c;
}

SimulatedRobot activeRobot(const SimulatedRobotConfig& c = config()) {
  SimulatedRobot r(c);
  EXPECT_EQ(r.configure(), BackendStatus::Ok);
  EXPECT_EQ(r.activate(), BackendStatus::Ok);
  return r;
}

JointCommand released(const Vec3& torque = Vec3::Zero()) {
  JointCommand c;
  c.torque_Nm = torque;
  c.brake_engaged = {false, false, false};
  return c;
}

TEST(SimulatedRobot, InjectedActivationFaultLeavesTheRobotInErrorWithBrakesOn) {
  SimulatedRobotConfig c = config();
  c.fail_activation = true;
  SimulatedRobot r(c);
  ASSERT_EQ(r.configure(), BackendStatus::Ok);
  EXPECT_EQ(r.activate(), BackendStatus::Error);
  EXPECT_EQ(r.state(), BackendState::Error);
  EXPECT_NE(std::string(r.lastError()).find("activation"), std::string::npos) << r.lastError();
  JointState s;
  EXPECT_EQ(r.read(s), BackendStatus::NotActive);  // never active: no cyclic exchange
  EXPECT_EQ(r.recover(), BackendStatus::Ok);
  EXPECT_EQ(r.state(), BackendState::Inactive);
  EXPECT_EQ(r.activate(), BackendStatus::Error);  // the fault persists: every attempt fails
}

TEST(SimulatedRobot, LifecycleFollowsTheDocumentedStates) {
  SimulatedRobot r(config());
  JointState s;
  EXPECT_EQ(r.state(), BackendState::Unconfigured);
  EXPECT_EQ(r.read(s), BackendStatus::NotActive);
  EXPECT_EQ(r.activate(), BackendStatus::NotActive);  // wrong state: nothing happens
  EXPECT_NE(std::string(r.lastError()).find("unconfigured"), std::string::npos) << r.lastError();
  EXPECT_EQ(r.configure(), BackendStatus::Ok);
  EXPECT_EQ(r.state(), BackendState::Inactive);
  EXPECT_EQ(r.write(JointCommand{}), BackendStatus::NotActive);
  EXPECT_EQ(r.activate(), BackendStatus::Ok);
  EXPECT_EQ(r.state(), BackendState::Active);
  EXPECT_EQ(r.read(s), BackendStatus::Ok);
  EXPECT_EQ(r.recover(), BackendStatus::NotActive);  // only from Error
  EXPECT_EQ(r.deactivate(), BackendStatus::Ok);
  EXPECT_EQ(r.state(), BackendState::Inactive);
  EXPECT_TRUE(r.lastCommand().brake_engaged[0]);
}

TEST(SimulatedRobot, RejectsBadConfigurationAndFaults) {
  SimulatedRobotConfig c = config();
  c.q0_rad[1] = 2.5;  // beyond the elbow's 110 deg switch
  EXPECT_THROW(SimulatedRobot{c}, std::invalid_argument);
  SimulatedRobot r(config());
  FaultInjection f;
  f.joint = 3;
  EXPECT_THROW(r.injectFault(f), std::invalid_argument);
  f.joint = 0;
  f.kind = FaultKind::Stall;
  f.value = -1.0;
  EXPECT_THROW(r.injectFault(f), std::invalid_argument);
}

TEST(SimulatedRobot, EachWriteAdvancesThePlantOnePeriod) {
  SimulatedRobot r = activeRobot();
  JointState s;
  for (int i = 0; i < 250; ++i) {
    ASSERT_EQ(r.read(s), BackendStatus::Ok);
    ASSERT_EQ(r.write(JointCommand{}), BackendStatus::Ok);
  }
  EXPECT_NEAR(r.plant().state().t_s, 0.25, 1e-12);
  EXPECT_EQ(r.writes(), 250u);
  ASSERT_EQ(r.read(s), BackendStatus::Ok);
  EXPECT_EQ(s.q_rad, r.plant().measurement().q_rad);  // no fault: the plant's encoder as is
}

TEST(SimulatedRobot, BrakesHoldTheArmWhereUnbrakedItFalls) {
  SimulatedRobot braked = activeRobot(), free = activeRobot();
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(braked.write(JointCommand{}), BackendStatus::Ok);  // zero torque, brakes engaged
    ASSERT_EQ(free.write(released()), BackendStatus::Ok);        // zero torque, brakes released
  }
  const Vec3 q0 = config().q0_rad;
  EXPECT_LT((braked.plant().state().q_rad - q0).cwiseAbs().maxCoeff(), 2e-3);
  EXPECT_GT((free.plant().state().q_rad - q0).cwiseAbs().maxCoeff(), 0.1);  // gravity wins without brakes
  JointState s;
  ASSERT_EQ(braked.read(s), BackendStatus::Ok);
  EXPECT_TRUE(s.joints[0].brake_engaged);
}

TEST(SimulatedRobot, CommTimeoutReturnsStaleDataAndTheDrivesBrake) {
  SimulatedRobot r = activeRobot();
  r.injectFault({FaultKind::CommTimeout, 0, 0.1, 0.05, 0.0});
  JointState s, before;
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(r.read(before), BackendStatus::Ok);
    ASSERT_EQ(r.write(released(Vec3(0.0, 5.0, 0.0))), BackendStatus::Ok);
  }
  EXPECT_EQ(r.read(s), BackendStatus::Timeout);
  EXPECT_TRUE(s.comm_timeout);
  EXPECT_FALSE(s.healthy());
  EXPECT_EQ(s.q_rad, before.q_rad);  // stale
  EXPECT_EQ(r.write(released()), BackendStatus::Timeout);
  for (int i = 0; i < 60; ++i) (void)r.write(released(Vec3(0.0, 5.0, 0.0)));
  EXPECT_EQ(r.read(s), BackendStatus::Ok);  // window over
  EXPECT_FALSE(s.comm_timeout);
}

TEST(SimulatedRobot, EncoderHooksAlterOnlyTheirJointAndWindow) {
  SimulatedRobot r = activeRobot();
  r.injectFault({FaultKind::EncoderJump, 1, 0.0, 0.01, 0.25});
  r.injectFault({FaultKind::EncoderNaN, 2, 0.02, 0.01, 0.0});
  r.injectFault({FaultKind::EncoderFreeze, 0, 0.04, 0.5, 0.0});
  JointState s;
  ASSERT_EQ(r.read(s), BackendStatus::Ok);
  EXPECT_DOUBLE_EQ(s.q_rad[1], r.plant().measurement().q_rad[1] + 0.25);
  EXPECT_DOUBLE_EQ(s.q_rad[0], r.plant().measurement().q_rad[0]);
  for (int i = 0; i < 20; ++i) (void)r.write(released());
  ASSERT_EQ(r.read(s), BackendStatus::Ok);
  EXPECT_TRUE(std::isnan(s.q_rad[2]));
  EXPECT_DOUBLE_EQ(s.q_rad[1], r.plant().measurement().q_rad[1]);  // jump window over
  for (int i = 0; i < 20; ++i) (void)r.write(released());
  ASSERT_EQ(r.read(s), BackendStatus::Ok);
  const double frozen = s.q_rad[0];
  for (int i = 0; i < 200; ++i) (void)r.write(released());  // falls under gravity
  ASSERT_EQ(r.read(s), BackendStatus::Ok);
  EXPECT_EQ(s.q_rad[0], frozen);
  EXPECT_GT(std::fabs(r.plant().measurement().q_rad[0] - frozen), 0.01);
}

TEST(SimulatedRobot, HealthHooksSetTheirFlags) {
  SimulatedRobot r = activeRobot();
  r.injectFault({FaultKind::DriveFault, 2, 0.0, 1.0, 0.0});
  r.injectFault({FaultKind::LimitSwitch, 0, 0.0, 1.0, -1.0});
  JointState s;
  ASSERT_EQ(r.read(s), BackendStatus::Ok);
  EXPECT_TRUE(s.joints[2].drive_fault);
  EXPECT_FALSE(s.joints[1].drive_fault);
  EXPECT_TRUE(s.joints[0].limit_switch_low);
  EXPECT_FALSE(s.joints[0].limit_switch_high);
  EXPECT_FALSE(s.healthy());
}

TEST(SimulatedRobot, RealLimitSwitchTripsAtTheDeviceLimit) {
  SimulatedRobotConfig c = config();
  c.q0_rad = Vec3(0.3, 1.0, 0.69);  // wrist just below its 40 deg (0.698 rad) switch
  SimulatedRobot r = activeRobot(c);
  JointState s;
  bool pressed = false;
  for (int i = 0; i < 1000 && !pressed; ++i) {
    (void)r.write(released(Vec3(0.0, 0.0, 2.0)));  // drive the wrist up into the stop
    ASSERT_EQ(r.read(s), BackendStatus::Ok);
    pressed = s.joints[2].limit_switch_high;
  }
  EXPECT_TRUE(pressed);
  EXPECT_GE(r.plant().state().q_rad[2], model::defaultDeviceConfig().joints[2].q_max_rad);
}

TEST(SimulatedRobot, ExternalTorqueActsOnItsJoint) {
  SimulatedRobot pushed = activeRobot(), reference = activeRobot();
  pushed.injectFault({FaultKind::ExternalTorque, 2, 0.0, 1.0, 0.5});
  // Hold both with the true gravity torque; only the pushed wrist moves.
  for (int i = 0; i < 200; ++i) {
    const auto hold = [](const SimulatedRobot& r) {
      return model::gravityVector(model::defaultDeviceConfig().geometry, r.plant().trueExoskeletonChi(),
                                  r.plant().state().q_rad);
    };
    (void)pushed.write(released(hold(pushed)));
    (void)reference.write(released(hold(reference)));
  }
  const Vec3 d = pushed.plant().state().q_rad - reference.plant().state().q_rad;
  EXPECT_GT(d[2], 0.01);
  // Only inertial coupling reaches the other joints.
  EXPECT_LT(std::fabs(d[0]), 1e-3 * d[2]);
  EXPECT_LT(std::fabs(d[1]), 1e-3 * d[2]);
}

}  // namespace
}  // namespace ulel::hardware
