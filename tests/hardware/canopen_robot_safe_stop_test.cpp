// Each failure the simulated drives inject (failure_injection.hpp) drives the
// CANopen master into its documented safe state (canopen_robot.hpp, "Safe
// stop"): the cause latched and named, an unhealthy sample reported, zero
// torque and the CiA 402 quick stop sent, the drives quick-stopped or disabled
// with their brakes engaged, and no way back to torque without recover().
// Socketpair, lockstep (1 ms cycles on the drives' clock).
#include <gtest/gtest.h>
#include <sys/socket.h>

#include <string>

#include "canopen_robot_rig.hpp"
#include "ulel/hardware/canopen_sim/failure_injection.hpp"
#include "ulel/model/dynamics.hpp"

namespace ulel::hardware {
namespace {

using canopen_sim::FailureKind;
using session::BackendState;
using session::BackendStatus;
using session::DriveState;
using test::kQ0;
using test::Rig;

// Gravity compensation + PD about kQ0: the brakes released, torque flowing.
session::JointCommand holdPose(const session::JointState& js) {
  const model::DeviceConfig dev = model::defaultDeviceConfig();
  session::JointCommand c;
  c.brake_engaged = {false, false, false};
  const Vec3 kp(400.0, 200.0, 40.0), kd(40.0, 20.0, 2.0);
  c.torque_Nm = model::gravityVector(dev.geometry, dev.chi, js.q_rad) + kp.cwiseProduct(kQ0 - js.q_rad) -
                kd.cwiseProduct(js.dq_radps);
  return c;
}

bool stopped(DriveState s) {
  return s == DriveState::QuickStopActive || s == DriveState::SwitchOnDisabled || s == DriveState::Fault;
}

struct Case {
  FailureKind kind;
  SafeStopCause cause;
  bool bus_alive;  // the drives still take the master's frames (else they stop on their own, 0x6007)
};

class SafeStopOnInjectedFailure : public ::testing::TestWithParam<Case> {};

TEST_P(SafeStopOnInjectedFailure, MasterLatchesZeroTorqueQuickStopAndTheDrivesStop) {
  const Case c = GetParam();
  CanopenRobotConfig m;
  m.max_missed_cycles = 3;
  Rig rig(m);
  rig.startUp();
  session::JointState js;
  for (int k = 0; k < 30; ++k) ASSERT_EQ(rig.cycle(holdPose, js), BackendStatus::Ok) << k;
  for (int j = 0; j < 3; ++j) ASSERT_EQ(rig.drives->cia402State(j), DriveState::OperationEnabled);
  ASSERT_FALSE(rig.robot->safeStop().active());

  canopen_sim::inject(*rig.drives, {c.kind, 1}, rig.t_ns);
  bool unhealthy = false;
  int k = 0;
  for (; k < 300 && !rig.robot->safeStop().active(); ++k) {
    (void)rig.cycle(holdPose, js);
    unhealthy = unhealthy || !js.healthy();
  }
  ASSERT_TRUE(rig.robot->safeStop().active()) << "no safe stop after " << k << " cycles";
  EXPECT_EQ(rig.robot->safeStop().cause, c.cause) << toString(rig.robot->safeStop().cause);
  EXPECT_TRUE(unhealthy) << "the engine must see an unhealthy sample";
  EXPECT_NE(std::string(rig.robot->lastError()).find(toString(c.cause)), std::string::npos) << rig.robot->lastError();
  EXPECT_EQ(rig.robot->state(), BackendState::Active);

  // The engine keeps asking for torque; the master sends zero torque and quick stop regardless. The drives
  // that still hear it stop at once; off the bus they stop on their own when the master's heartbeat is
  // missing for 0x1016's 100 ms.
  for (int i = 0; i < (c.bus_alive ? 30 : 150); ++i) (void)rig.cycle(holdPose, js);
  for (int j = 0; j < 3; ++j) {
    EXPECT_TRUE(stopped(rig.drives->cia402State(j))) << "drive " << j << ": " << toString(rig.drives->cia402State(j));
    if (c.bus_alive) {
      EXPECT_EQ(rig.drives->dictionary(j).number(0x6071, 0), 0u) << "drive " << j << " target torque";
      const auto cw = rig.drives->dictionary(j).number(0x6040, 0).value_or(0xFFFF);
      EXPECT_TRUE(cw == 0x0002u || cw == 0x0000u)
          << "drive " << j << ": controlword " << cw << " is neither quick stop nor disable voltage";
    }
  }
  // Off the bus the drives step the arm on their own clock (kFreeRunAfterPeriods): the brakes engage too.
  for (int i = 0; i < 300 && !(rig.drives->brakeEngaged(0) && rig.drives->brakeEngaged(2)); ++i)
    (void)rig.cycle(holdPose, js);
  EXPECT_TRUE(rig.drives->brakeEngaged(0));
  EXPECT_TRUE(rig.drives->brakeEngaged(2));
  EXPECT_LT(rig.drives->plant().state().dq_radps.cwiseAbs().maxCoeff(), 0.05) << "the arm is held";
  if (c.kind == FailureKind::DriveFault) {
    EXPECT_TRUE(js.joints[1].drive_fault);
    EXPECT_EQ(rig.drives->cia402State(1), DriveState::Fault);
  }
  if (c.cause == SafeStopCause::BusOff) {
    EXPECT_TRUE(js.comm_timeout);
  }
}

INSTANTIATE_TEST_SUITE_P(Failures, SafeStopOnInjectedFailure,
                         ::testing::Values(Case{FailureKind::HeartbeatLoss, SafeStopCause::CommTimeout, true},
                                           Case{FailureKind::Emcy, SafeStopCause::Emcy, true},
                                           // the EMCY arrives before the TPDO with the Fault statusword
                                           Case{FailureKind::DriveFault, SafeStopCause::Emcy, true},
                                           Case{FailureKind::BusOff, SafeStopCause::BusOff, false},
                                           Case{FailureKind::TpdoMissing, SafeStopCause::CommTimeout, true},
                                           Case{FailureKind::TxStall, SafeStopCause::CommTimeout, false}),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           std::string n = canopen_sim::toString(i.param.kind);
                           std::erase(n, '-');
                           return n;
                         });

// A drive that falls silent before its first heartbeat of the session (here: between configure() and
// activate()) is still caught: the consumer stays armed from start-up, so it expires within its time.
TEST(SafeStop, ADriveSilentFromActivationOnExpiresWithinTheConsumerTime) {
  CanopenRobotConfig m;
  Rig rig(m);
  rig.drives->start();
  ASSERT_EQ(rig.robot->configure(), BackendStatus::Ok) << rig.robot->lastError();
  rig.drives->setHeartbeatSilenced(1, true);
  ASSERT_EQ(rig.robot->activate(), BackendStatus::Ok) << rig.robot->lastError();
  rig.drives->stop();
  rig.t_ns = rig.drives->now();
  (void)rig.drives->poll(rig.t_ns);
  session::JointState js;
  int k = 0;
  for (; k < 400 && !rig.robot->safeStop().active(); ++k) (void)rig.cycle(holdPose, js);
  ASSERT_TRUE(rig.robot->safeStop().active()) << "no safe stop after " << k << " cycles";
  EXPECT_EQ(rig.robot->safeStop().cause, SafeStopCause::CommTimeout);
  // 0x1016 of the master: 100 ms = 100 cycles after activation (cyclic time 0), never before.
  EXPECT_GE(k, m.master_consumer_ms);
  EXPECT_LE(k, m.master_consumer_ms + 3);
}

// A TPDO stream that is late by one SYNC looks on the wire like an on-time one with one more period of
// latency: the master sees one missed cycle (Timeout, within max_missed_cycles) and goes on.
TEST(SafeStop, ATpdoStreamLateByOneSyncCostsOneMissedCycleAndIsTolerated) {
  Rig rig;
  rig.startUp();
  session::JointState js;
  for (int k = 0; k < 10; ++k) ASSERT_EQ(rig.cycle(holdPose, js), BackendStatus::Ok);
  canopen_sim::inject(*rig.drives, {FailureKind::TpdoLate, 0}, rig.t_ns);
  int timeouts = 0;
  for (int k = 0; k < 50; ++k) timeouts += rig.cycle(holdPose, js) == BackendStatus::Timeout ? 1 : 0;
  EXPECT_EQ(timeouts, 1);
  EXPECT_EQ(rig.robot->missedCycles(), 1u);
  EXPECT_FALSE(rig.robot->safeStop().active());
  EXPECT_TRUE(js.healthy());
}

TEST(SafeStop, AStalledTxQueueDropsFramesWithinTheBoundAndLatches) {
  CanopenRobotConfig m;
  m.max_missed_cycles = 100'000;  // missing TPDOs alone never time out here
  m.master_consumer_ms = 60'000;  // nor the drives' heartbeats: the TX queue is what stops the master
  m.drive_consumer_ms = 60'000;
  Rig rig(m);
  rig.startUp();
  session::JointState js;
  for (int k = 0; k < 10; ++k) ASSERT_EQ(rig.cycle(holdPose, js), BackendStatus::Ok);
  canopen_sim::inject(*rig.drives, {FailureKind::TxStall, 0}, rig.t_ns);
  int k = 0;
  for (; k < 2000 && !rig.robot->safeStop().active(); ++k) (void)rig.cycle(holdPose, js);
  ASSERT_EQ(rig.robot->safeStop().cause, SafeStopCause::TxStall)
      << k << " cycles, " << rig.robot->bus().counters().tx_dropped << " dropped, "
      << rig.robot->bus().counters().tx_would_block << " would block, " << rig.robot->bus().counters().tx_frames
      << " sent";
  EXPECT_GT(rig.robot->bus().counters().tx_dropped, 0u);
  EXPECT_TRUE(js.comm_timeout);
  EXPECT_FALSE(js.healthy());
}

TEST(SafeStop, LatchSurvivesDeactivateAndOnlyRecoverClearsIt) {
  Rig rig;
  rig.startUp();
  session::JointState js;
  for (int k = 0; k < 20; ++k) ASSERT_EQ(rig.cycle(holdPose, js), BackendStatus::Ok);
  canopen_sim::inject(*rig.drives, {FailureKind::Emcy, 2}, rig.t_ns);
  for (int k = 0; k < 40; ++k) (void)rig.cycle(holdPose, js);
  ASSERT_EQ(rig.robot->safeStop().cause, SafeStopCause::Emcy);
  EXPECT_EQ(rig.robot->safeStop().joint, 2);
  EXPECT_EQ(rig.robot->safeStop().emcy_code, canopen_sim::kInjectedEmcyCode);
  EXPECT_TRUE(js.joints[2].drive_fault) << "an EMCY is reported on its joint";
  rig.drives->start();
  ASSERT_EQ(rig.robot->deactivate(), BackendStatus::Ok) << rig.robot->lastError();
  for (int j = 0; j < 3; ++j) EXPECT_EQ(rig.drives->cia402State(j), DriveState::SwitchOnDisabled);
  EXPECT_EQ(rig.robot->activate(), BackendStatus::Error);
  EXPECT_NE(std::string(rig.robot->lastError()).find("acknowledge"), std::string::npos) << rig.robot->lastError();
  for (int j = 0; j < 3; ++j) EXPECT_EQ(rig.drives->cia402State(j), DriveState::SwitchOnDisabled);
  ASSERT_EQ(rig.robot->recover(), BackendStatus::Ok) << rig.robot->lastError();
  EXPECT_FALSE(rig.robot->safeStop().active());
  ASSERT_EQ(rig.robot->activate(), BackendStatus::Ok) << rig.robot->lastError();
  rig.drives->stop();
}

TEST(SafeStop, AnSdoAbortStopsTheConfigurationAndNamesTheDrive) {
  Rig rig;
  canopen_sim::inject(*rig.drives, {FailureKind::SdoAbort, 1}, 0);
  rig.drives->start();
  EXPECT_EQ(rig.robot->configure(), BackendStatus::Error);
  rig.drives->stop();
  const std::string e = rig.robot->lastError();
  EXPECT_NE(e.find("0x08000022"), std::string::npos) << e;
  EXPECT_NE(e.find("2"), std::string::npos) << e;
  EXPECT_EQ(rig.robot->state(), BackendState::Unconfigured);
  for (int j = 0; j < 3; ++j) EXPECT_NE(rig.drives->cia402State(j), DriveState::OperationEnabled);
}

TEST(FailureInjection, ParsesKindsNodesAndTimesAndNamesWhatIsWrong) {
  const std::array<std::uint8_t, 3> nodes{4, 5, 6};
  EXPECT_EQ(canopen_sim::parseFailure("fault:5", nodes).kind, FailureKind::DriveFault);
  EXPECT_EQ(canopen_sim::parseFailure("fault:5", nodes).drive, 1);
  EXPECT_EQ(canopen_sim::parseFailure("bus-off", nodes).drive, 0);
  const auto s = canopen_sim::parseScheduledFailure("1.5:tpdo-late:6", nodes);
  EXPECT_DOUBLE_EQ(s.at_s, 1.5);
  EXPECT_EQ(s.failure.kind, FailureKind::TpdoLate);
  EXPECT_EQ(s.failure.drive, 2);
  const auto message = [&](const std::string& t) {
    try {
      (void)canopen_sim::parseScheduledFailure(t, nodes);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("1:melt").find("unknown failure 'melt'"), std::string::npos);
  EXPECT_NE(message("1:fault:7").find("node 7 is not one of"), std::string::npos);
  EXPECT_NE(message("1:fault:x").find("'x' is not a node id"), std::string::npos);
  EXPECT_NE(message("-1:fault").find("'-1'"), std::string::npos);
  EXPECT_NE(message("fault").find("AT_S:KIND"), std::string::npos);
}

}  // namespace
}  // namespace ulel::hardware
