// The backend seam's per-joint drive state, quick stop and sample times (robot_backend.hpp) on both
// backends: the CANopen master against the simulated drives over a socketpair (lockstep), and the
// simulated robot. The drives' own state (SimulatedDrives::cia402State) is the independent reference
// for what the master reports.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "canopen_robot_rig.hpp"
#include "ulel/hardware/canopen/cia402.hpp"
#include "ulel/hardware/simulated_robot.hpp"
#include "ulel/model/dynamics.hpp"

namespace ulel::hardware {
namespace {

using session::BackendState;
using session::BackendStatus;
using session::DriveState;
using session::JointCommand;
using session::JointState;
using test::kQ0;
using test::Rig;

// Gravity compensation plus a push on every joint: the arm moves when the drives take the torque.
JointCommand pushing(const JointState& js) {
  const model::DeviceConfig dev = model::defaultDeviceConfig();
  JointCommand c;
  c.brake_engaged = {false, false, false};
  c.torque_Nm = model::gravityVector(dev.geometry, dev.chi, js.q_rad) + Vec3(2.0, 1.0, 0.2);
  return c;
}

TEST(CanopenDriveState, EachJointReportsTheDriveStateItsDriveIsIn) {
  Rig rig;
  rig.startUp();
  JointState js;
  const auto braked = [](const JointState&) { return JointCommand{}; };
  for (int i = 0; i < 5; ++i) (void)rig.cycle(braked, js);
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_EQ(js.joints[j].drive_state, DriveState::SwitchedOn) << j;
    EXPECT_EQ(rig.drives->cia402State(j), DriveState::SwitchedOn);
    EXPECT_EQ(js.joints[j].fault_code, 0);
    EXPECT_EQ(js.joints[j].warnings & session::drive_warning::kNotRemote, 0) << "the simulated drives are remote";
  }
  for (int i = 0; i < 5; ++i) (void)rig.cycle(pushing, js);
  for (int j = 0; j < kJoints; ++j) EXPECT_EQ(js.joints[j].drive_state, DriveState::OperationEnabled) << j;
}

TEST(CanopenDriveState, ADriveFaultCarriesItsErrorCodeAndStateOnItsJointOnly) {
  Rig rig;
  rig.startUp();
  JointState js;
  for (int i = 0; i < 10; ++i) (void)rig.cycle(pushing, js);
  rig.drives->raiseFault(1, 0x3210, rig.t_ns);  // DC link over-voltage
  for (int i = 0; i < 10; ++i) (void)rig.cycle(pushing, js);
  ASSERT_EQ(rig.drives->cia402State(1), DriveState::Fault);
  EXPECT_EQ(js.joints[1].drive_state, DriveState::Fault);
  EXPECT_EQ(js.joints[1].fault_code, 0x3210);
  EXPECT_TRUE(js.joints[1].drive_fault);
  for (int j : {0, 2}) {
    EXPECT_EQ(js.joints[j].fault_code, 0) << j;
    EXPECT_NE(js.joints[j].drive_state, DriveState::Fault) << j;
  }
}

TEST(CanopenQuickStop, TheDrivesReportQuickStopActiveAndTakeNoTorqueUntilDeactivate) {
  CanopenRobotConfig master;
  master.quick_stop_option = 6;  // 0x605A = 6: ramp, then stay in Quick stop active
  Rig rig(master);
  rig.startUp();
  JointState js;
  for (int i = 0; i < 20; ++i) (void)rig.cycle(pushing, js);
  ASSERT_EQ(rig.drives->cia402State(0), DriveState::OperationEnabled);
  ASSERT_EQ(rig.robot->quickStop(), BackendStatus::Ok);
  for (int i = 0; i < 10; ++i) (void)rig.cycle(pushing, js);  // the engine's command is ignored from now on
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_EQ(rig.drives->cia402State(j), DriveState::QuickStopActive) << j;
    EXPECT_EQ(js.joints[j].drive_state, DriveState::QuickStopActive) << j;
    EXPECT_EQ(rig.drives->targetTorquePermille(j), 0) << j;
    EXPECT_FALSE(js.joints[j].drive_fault) << j;
  }
  EXPECT_TRUE(js.healthy());  // a quick stop is not a fault
  EXPECT_FALSE(rig.robot->safeStop().active());
  rig.drives->start();
  ASSERT_EQ(rig.robot->deactivate(), BackendStatus::Ok) << rig.robot->lastError();
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_EQ(rig.drives->cia402State(j), DriveState::SwitchOnDisabled) << j;
    EXPECT_TRUE(rig.drives->brakeEngaged(j)) << j;
  }
  // Not latched like a fault: the next session enables the drives without an acknowledgement.
  ASSERT_EQ(rig.robot->activate(), BackendStatus::Ok) << rig.robot->lastError();
  rig.drives->stop();
  EXPECT_FALSE(rig.robot->quickStopRequested());
}

TEST(CanopenQuickStop, WithTheDefaultOptionTheDrivesEndInSwitchOnDisabledWithTheBrakes) {
  Rig rig;  // 0x605A = 2: ramp, then Switch on disabled
  rig.startUp();
  JointState js;
  for (int i = 0; i < 20; ++i) (void)rig.cycle(pushing, js);
  ASSERT_EQ(rig.robot->quickStop(), BackendStatus::Ok);
  bool saw_quick_stop = false;
  for (int i = 0; i < 400; ++i) {
    (void)rig.cycle(pushing, js);
    saw_quick_stop = saw_quick_stop || js.joints[0].drive_state == DriveState::QuickStopActive;
  }
  EXPECT_TRUE(saw_quick_stop);
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_EQ(rig.drives->cia402State(j), DriveState::SwitchOnDisabled) << j;
    EXPECT_TRUE(rig.drives->brakeEngaged(j)) << j;
    EXPECT_EQ(js.joints[j].drive_state, DriveState::SwitchOnDisabled) << j;
  }
}

TEST(CanopenQuickStop, ADriveHeldInQuickStopActiveIsDisabledForItsBrakeOnceTheEngineAsksForIt) {
  // 0x605A = 6: after its ramp the drive stays in Quick stop active, powered, with the brake released. When the
  // engine then commands the brakes (its e-stop and safe stops do), the master disables it after quick_stop_hold_ns
  // so that the brake function engages, well within the engine's 0.25 s wait for the brake feedback.
  CanopenRobotConfig master;
  master.quick_stop_option = 6;
  Rig rig(master);
  rig.startUp();
  JointState js;
  for (int i = 0; i < 20; ++i) (void)rig.cycle(pushing, js);
  ASSERT_EQ(rig.robot->quickStop(), BackendStatus::Ok);
  const auto braked = [](const JointState&) { return JointCommand{}; };  // every brake commanded engaged
  int cycles = 0;
  bool saw_quick_stop = false;
  while (cycles < 400 && !(js.joints[0].brake_engaged && js.joints[1].brake_engaged && js.joints[2].brake_engaged)) {
    (void)rig.cycle(braked, js);
    saw_quick_stop = saw_quick_stop || js.joints[0].drive_state == DriveState::QuickStopActive;
    ++cycles;
  }
  EXPECT_TRUE(saw_quick_stop) << "the quick stop ramp comes first";
  const int hold_cycles = static_cast<int>(master.quick_stop_hold_ns / 1'000'000);
  EXPECT_GE(cycles, hold_cycles) << "not before the drive's hold time";
  EXPECT_LE(cycles, hold_cycles + 5) << "brakes engaged within " << cycles << " cycles";
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_EQ(rig.drives->cia402State(j), DriveState::SwitchOnDisabled) << j;
    EXPECT_TRUE(rig.drives->brakeEngaged(j)) << j;
    EXPECT_EQ(rig.drives->targetTorquePermille(j), 0) << j;
  }
  // Still quick-stopped: the engine's released brakes do not bring the drives back.
  for (int i = 0; i < 20; ++i) (void)rig.cycle(pushing, js);
  for (int j = 0; j < kJoints; ++j) EXPECT_NE(rig.drives->cia402State(j), DriveState::OperationEnabled) << j;
}

TEST(CanopenQuickStop, IsRefusedOutsideActive) {
  Rig rig;
  EXPECT_EQ(rig.robot->quickStop(), BackendStatus::NotActive);
  EXPECT_FALSE(rig.robot->quickStopRequested());
}

TEST(CanopenSampleTime, EachJointCarriesItsTpdosReceptionTime) {
  Rig rig;
  rig.startUp();
  JointState js;
  const auto braked = [](const JointState&) { return JointCommand{}; };
  std::array<std::int64_t, kJoints> previous{};
  for (int i = 0; i < 5; ++i) {
    (void)rig.cycle(braked, js);
    const std::int64_t after = can::monotonicNowNs();
    for (int j = 0; j < kJoints; ++j) {
      const std::int64_t t = js.sample_time_ns[static_cast<std::size_t>(j)];
      EXPECT_GT(t, previous[static_cast<std::size_t>(j)]) << "cycle " << i << " joint " << j;
      EXPECT_LE(t, after) << "cycle " << i << " joint " << j;
      previous[static_cast<std::size_t>(j)] = t;
    }
  }
  // A missing TPDO: that joint keeps the time of its last sample, the others move on.
  rig.drives->dropTpdos(2, 2);
  (void)rig.cycle(braked, js);  // reads the TPDOs sent before the drop
  const std::array<std::int64_t, kJoints> kept = js.sample_time_ns;
  (void)rig.cycle(braked, js);
  EXPECT_EQ(js.sample_time_ns[2], kept[2]);
  EXPECT_GT(js.sample_time_ns[0], kept[0]);
}

SimulatedRobotConfig simConfig() {
  SimulatedRobotConfig c;
  c.q0_rad = kQ0;
  return c;
}

TEST(SimulatedDriveState, BrakedEnabledFaultedAndQuickStoppedLikeACia402Drive) {
  SimulatedRobot r(simConfig());
  ASSERT_EQ(r.configure(), BackendStatus::Ok);
  ASSERT_EQ(r.activate(), BackendStatus::Ok);
  r.injectFault({hardware::FaultKind::DriveFault, 2, 0.05, 0.01, 0x2310});
  JointState s;
  ASSERT_EQ(r.read(s), BackendStatus::Ok);
  for (int j = 0; j < kJoints; ++j) EXPECT_EQ(s.joints[j].drive_state, DriveState::SwitchedOn);
  for (int k = 0; k < 55; ++k) {
    ASSERT_EQ(r.read(s), BackendStatus::Ok);
    ASSERT_EQ(r.write(pushing(s)), BackendStatus::Ok);
  }
  ASSERT_EQ(r.read(s), BackendStatus::Ok);
  EXPECT_EQ(s.joints[0].drive_state, DriveState::OperationEnabled);
  EXPECT_EQ(s.joints[2].drive_state, DriveState::Fault);
  EXPECT_EQ(s.joints[2].fault_code, 0x2310);
  EXPECT_EQ(s.joints[0].fault_code, 0);
  for (int k = 0; k < 20; ++k) {  // past the fault window: the code stays until the next activate()
    ASSERT_EQ(r.read(s), BackendStatus::Ok);
    ASSERT_EQ(r.write(pushing(s)), BackendStatus::Ok);
  }
  EXPECT_EQ(s.joints[2].fault_code, 0x2310);
  EXPECT_NE(s.joints[2].drive_state, DriveState::Fault);
}

TEST(SimulatedQuickStop, IgnoresTheCommandFromThenOnAndHoldsTheArm) {
  SimulatedRobot r(simConfig());
  ASSERT_EQ(r.configure(), BackendStatus::Ok);
  EXPECT_EQ(r.quickStop(), BackendStatus::NotActive);
  ASSERT_EQ(r.activate(), BackendStatus::Ok);
  JointState s;
  const auto shove = [](const JointState& js) {  // past Coulomb friction on every joint
    JointCommand c = pushing(js);
    c.torque_Nm += Vec3(6.0, 4.0, 0.8);
    return c;
  };
  for (int k = 0; k < 100; ++k) {
    ASSERT_EQ(r.read(s), BackendStatus::Ok);
    ASSERT_EQ(r.write(shove(s)), BackendStatus::Ok);
  }
  ASSERT_GT(r.plant().state().dq_radps.cwiseAbs().maxCoeff(), 0.05);  // moving
  ASSERT_EQ(r.quickStop(), BackendStatus::Ok);
  for (int k = 0; k < 500; ++k) {
    ASSERT_EQ(r.read(s), BackendStatus::Ok);
    ASSERT_EQ(r.write(shove(s)), BackendStatus::Ok);
  }
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_EQ(s.joints[j].drive_state, DriveState::QuickStopActive);
    EXPECT_TRUE(s.joints[j].brake_engaged);
    EXPECT_TRUE(r.lastCommand().brake_engaged[j]);
  }
  EXPECT_EQ(r.lastCommand().torque_Nm, Vec3::Zero());
  EXPECT_LT(r.plant().state().dq_radps.cwiseAbs().maxCoeff(), 1e-2);  // stopped
  ASSERT_EQ(r.deactivate(), BackendStatus::Ok);
  ASSERT_EQ(r.activate(), BackendStatus::Ok);
  ASSERT_EQ(r.read(s), BackendStatus::Ok);
  EXPECT_EQ(s.joints[0].drive_state, DriveState::SwitchedOn);  // cleared for the next session
}

TEST(SimulatedSampleTime, IsTheSimulatedTimeOfTheSample) {
  SimulatedRobot r(simConfig());
  ASSERT_EQ(r.configure(), BackendStatus::Ok);
  ASSERT_EQ(r.activate(), BackendStatus::Ok);
  JointState s;
  for (int k = 0; k < 10; ++k) {
    ASSERT_EQ(r.read(s), BackendStatus::Ok);
    for (int j = 0; j < kJoints; ++j)
      EXPECT_EQ(s.sample_time_ns[static_cast<std::size_t>(j)], std::llround(r.plant().state().t_s * 1e9));
    EXPECT_EQ(s.sample_time_ns[0], static_cast<std::int64_t>(k) * 1'000'000);
    ASSERT_EQ(r.write(JointCommand{}), BackendStatus::Ok);
  }
}

}  // namespace
}  // namespace ulel::hardware
