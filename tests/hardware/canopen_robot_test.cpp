// The CANopen master backend against the simulated drives over a socketpair:
// configuration and start-up with the drives answering in a thread (real time),
// then the cyclic exchange in lockstep (the test alternates master and drives),
// compared with the direct SimulatedRobot on the same plant.
#include "ulel/hardware/canopen_robot.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <memory>

#include "canopen_robot_rig.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"
#include "ulel/hardware/simulated_robot.hpp"
#include "ulel/model/dynamics.hpp"

namespace ulel::hardware {
namespace {

using canopen_sim::SimulatedDrives;
using canopen_sim::SimulatedDrivesConfig;
using session::BackendState;
using session::BackendStatus;
using session::DriveState;
using test::kQ0;
using test::Rig;

// PD + nominal gravity about a cosine excursion from kQ0 (1 s period).
session::JointCommand law(const session::JointState& js, long k) {
  const model::DeviceConfig dev = model::defaultDeviceConfig();
  const double t = static_cast<double>(k) * 1e-3;
  const Vec3 a(0.2, 0.3, 0.2);
  const double w = 2.0 * std::numbers::pi;
  const Vec3 qd = kQ0 + 0.5 * a * (1.0 - std::cos(w * t));
  const Vec3 dqd = 0.5 * a * w * std::sin(w * t);
  const Vec3 kp(400.0, 200.0, 40.0), kd(40.0, 20.0, 2.0);
  session::JointCommand c;
  c.brake_engaged = {false, false, false};
  c.torque_Nm = model::gravityVector(dev.geometry, dev.chi, js.q_rad) + kp.cwiseProduct(qd - js.q_rad) +
                kd.cwiseProduct(dqd - js.dq_radps);
  return c;
}

TEST(CanopenRobot, ConfiguresTheDrivesOverSdoAndStartsThem) {
  Rig rig;
  rig.startUp();
  EXPECT_EQ(rig.robot->state(), BackendState::Active);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(rig.drives->nmtState(j), canopen::NmtState::Operational);
    EXPECT_EQ(rig.drives->cia402State(j), DriveState::SwitchedOn);  // brakes still engaged
    EXPECT_TRUE(rig.drives->brakeEngaged(j));
    const auto& od = rig.drives->dictionary(j);
    EXPECT_EQ(od.number(0x6060, 0), 10u);
    EXPECT_EQ(od.number(0x1017, 0), 20u);
    EXPECT_EQ(od.number(0x1016, 1), (0x7Fu << 16) | 100u);
    EXPECT_EQ(od.number(0x6007, 0), 3u);
    EXPECT_EQ(od.number(0x1A00, 0), 3u);
    EXPECT_EQ(od.number(0x1A00, 2), 0x60640020u);
    EXPECT_EQ(od.number(0x1600, 2), 0x60710010u);
    EXPECT_EQ(od.number(0x1800, 2), 1u);
    EXPECT_EQ(rig.robot->drives()[j].vendor_id, 0xFBu);
    EXPECT_EQ(rig.robot->drives()[j].serial, 0x5101u + j);
  }
}

TEST(CanopenRobot, RefusesADriveWhoseRatedTorqueDiffersFromTheDeviceConfiguration) {
  CanopenRobotConfig m;
  m.device.joints[1].nominal_torque_Nm = 30.0;
  m.device.joints[1].peak_torque_Nm = 60.0;
  Rig rig(m);
  rig.drives->start();
  EXPECT_EQ(rig.robot->configure(), BackendStatus::Error);
  EXPECT_NE(std::string(rig.robot->lastError()).find("joints[1]"), std::string::npos) << rig.robot->lastError();
  EXPECT_EQ(rig.robot->state(), BackendState::Unconfigured);
  rig.drives->stop();
}

TEST(CanopenRobot, RefusesAConfigurationThatDoesNotFitTheBus) {
  CanopenRobotConfig m;
  m.bitrate_bps = 500'000.0;  // 745 bits per 1 ms cycle = 149 % of a 500 kbit/s bus
  int fds[2];
  ASSERT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0);
  ::close(fds[1]);
  try {
    CanopenRobot robot(can::SocketCanTransport::adopt(fds[0]), m);
    FAIL() << "accepted a 149 % bus load";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("exceeds the 80 % budget"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2 ms"), std::string::npos) << e.what();
  }
  m.bitrate_bps = 500'000.0;
  m.period_s = 2e-3;  // 74.5 % + heartbeats: fits
  ASSERT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0);
  ::close(fds[1]);
  EXPECT_NO_THROW(CanopenRobot(can::SocketCanTransport::adopt(fds[0]), m));
}

TEST(CanopenRobot, SdoAbortDuringConfigurationIsNamed) {
  Rig rig;
  rig.drives->abortSdo(2, 0x6060, 0, 0x06090030);
  rig.drives->start();
  EXPECT_EQ(rig.robot->configure(), BackendStatus::Error);
  const std::string e = rig.robot->lastError();
  EXPECT_NE(e.find("0x6060"), std::string::npos) << e;
  EXPECT_NE(e.find("node 3"), std::string::npos) << e;
  rig.drives->stop();
}

void compareWithDirect(bool quantize, double tolerance_rad) {
  Rig rig;
  rig.startUp();
  SimulatedRobotConfig direct_config;
  direct_config.q0_rad = kQ0;
  SimulatedRobot direct(direct_config);
  ASSERT_EQ(direct.configure(), BackendStatus::Ok);
  ASSERT_EQ(direct.activate(), BackendStatus::Ok);

  double dev_10 = 0.0, max_dev = 0.0, max_track = 0.0, max_excursion = 0.0;
  session::JointState js_can, js_direct;
  for (long k = 0; k < 2000; ++k) {
    ASSERT_EQ(rig.cycle([k](const session::JointState& js) { return law(js, k); }, js_can), BackendStatus::Ok)
        << "cycle " << k;
    ASSERT_EQ(direct.read(js_direct), BackendStatus::Ok);
    session::JointCommand c = law(js_direct, k);
    if (quantize) {
      // The drives' torque resolution, by hand: one per mille of 0x6076 = round(tau_nom / N in uN·m), times N.
      for (int j = 0; j < 3; ++j) {
        const model::JointSpec spec = model::defaultDeviceConfig().joints[static_cast<std::size_t>(j)];
        const double step =
            std::round(spec.nominal_torque_Nm / spec.transmission_ratio * 1e6) * 1e-9 * spec.transmission_ratio;
        c.torque_Nm[j] = std::round(c.torque_Nm[j] / step) * step;
      }
    }
    ASSERT_EQ(direct.write(c), BackendStatus::Ok);
    // What each controller saw at loop k. (The drives' plant itself is one step ahead of its sample: it
    // stepped right after sampling at the SYNC.)
    const double dev = (js_can.q_rad - js_direct.q_rad).cwiseAbs().maxCoeff();
    max_dev = std::max(max_dev, dev);
    if (k == 1000) dev_10 = dev;
    max_excursion = std::max(max_excursion, std::fabs(rig.drives->plant().state().q_rad[1] - kQ0[1]));
    max_track = std::max(max_track, (js_can.q_rad - rig.drives->plant().measurement().q_rad).cwiseAbs().maxCoeff());
  }
  for (int j = 0; j < 3; ++j) EXPECT_EQ(rig.drives->cia402State(j), DriveState::OperationEnabled);
  // The motion happened (the law moves every joint by up to its amplitude) ...
  EXPECT_GT(max_excursion, 0.2);  // elbow amplitude 0.3 rad
  // ... and over CAN the controller sees what it sees on the direct simulation: the bus is the plant's
  // one-period command delay. What remains is the per-mille torque resolution (0.085 N·m at the shoulder)
  // and the one period of zero torque while the drives enable: 16 urad measured. The tolerance, 0.1 mrad,
  // is below what one extra period of delay gives (0.46 mrad, checked by making the drives' plant delay too).
  EXPECT_LT(max_dev, tolerance_rad) << "max |q_can - q_direct| = " << max_dev << " rad";
  std::printf("max |q_can - q_direct| = %.3g rad over 2 s, %.3g rad at 1 s\n", max_dev, dev_10);
  EXPECT_EQ(rig.robot->missedCycles(), 0u);
  EXPECT_LT(max_track, 0.02);
}

TEST(CanopenRobot, LockstepSessionMatchesTheDirectSimulation) { compareWithDirect(false, 1e-4); }
TEST(CanopenRobot, LockstepSessionMatchesTheDirectSimulationWithTheDrivesTorqueResolution) {
  compareWithDirect(true, 5e-5);
}

TEST(CanopenRobot, MissingTpdosGiveTimeoutThenCommTimeout) {
  CanopenRobotConfig m;
  m.max_missed_cycles = 2;
  Rig rig(m);
  rig.startUp();
  session::JointState js;
  const auto hold = [](const session::JointState&) { return session::JointCommand{}; };
  for (int k = 0; k < 5; ++k) ASSERT_EQ(rig.cycle(hold, js), BackendStatus::Ok);
  rig.drives->dropTpdos(1, 3);
  (void)rig.cycle(hold, js);  // this read still has the TPDOs of the SYNC before the drop
  EXPECT_EQ(rig.cycle(hold, js), BackendStatus::Timeout);
  EXPECT_FALSE(js.comm_timeout);
  EXPECT_EQ(rig.cycle(hold, js), BackendStatus::Timeout);
  EXPECT_FALSE(js.comm_timeout);
  EXPECT_EQ(rig.cycle(hold, js), BackendStatus::Timeout);
  EXPECT_TRUE(js.comm_timeout) << "three missed cycles exceed max_missed_cycles = 2";
  EXPECT_EQ(rig.cycle(hold, js), BackendStatus::Ok);
  EXPECT_FALSE(js.comm_timeout);
}

TEST(CanopenRobot, DriveFaultIsReportedAndNeedsRecover) {
  Rig rig;
  rig.startUp();
  session::JointState js;
  long k = 0;
  const auto run = [&](const session::JointState& s) { return law(s, k++); };
  for (int i = 0; i < 20; ++i) (void)rig.cycle(run, js);
  rig.drives->raiseFault(0, 0x2310, rig.t_ns);
  for (int i = 0; i < 10; ++i) (void)rig.cycle(run, js);
  EXPECT_TRUE(js.joints[0].drive_fault);
  EXPECT_TRUE(js.joints[0].brake_engaged);
  EXPECT_FALSE(js.joints[1].drive_fault);
  EXPECT_FALSE(js.healthy());
  EXPECT_EQ(rig.robot->lastEmcyCode(0), 0x2310);
  rig.drives->start();
  ASSERT_EQ(rig.robot->deactivate(), BackendStatus::Error);  // the faulted drive cannot be brought to Switched on
  EXPECT_NE(std::string(rig.robot->lastError()).find("Fault"), std::string::npos) << rig.robot->lastError();
  ASSERT_EQ(rig.robot->recover(), BackendStatus::Ok) << rig.robot->lastError();
  EXPECT_EQ(rig.drives->cia402State(0), DriveState::SwitchOnDisabled);
  ASSERT_EQ(rig.robot->activate(), BackendStatus::Ok) << rig.robot->lastError();
  rig.drives->stop();
}

TEST(CanopenRobot, LimitSwitchFaultSetsTheJointsSwitch) {
  Rig rig;
  rig.startUp();
  session::JointState js;
  long k = 0;
  const auto run = [&](const session::JointState& s) { return law(s, k++); };
  for (int i = 0; i < 5; ++i) (void)rig.cycle(run, js);
  rig.drives->forceLimitSwitch(2, false, true);
  for (int i = 0; i < 3; ++i) (void)rig.cycle(run, js);
  EXPECT_TRUE(js.joints[2].limit_switch_low);
  EXPECT_FALSE(js.joints[2].limit_switch_high);
  EXPECT_EQ(rig.robot->lastEmcyCode(2), 0x8A84);
}

TEST(CanopenRobot, DriveHeartbeatLossSetsCommTimeout) {
  Rig rig;
  rig.startUp();
  session::JointState js;
  const auto hold = [](const session::JointState&) { return session::JointCommand{}; };
  for (int k = 0; k < 50; ++k) ASSERT_EQ(rig.cycle(hold, js), BackendStatus::Ok);
  rig.drives->setHeartbeatSilenced(0, true);
  int cycles = 0;
  while (!js.comm_timeout && cycles < 500) {
    (void)rig.cycle(hold, js);
    ++cycles;
  }
  EXPECT_TRUE(js.comm_timeout);
  EXPECT_GE(cycles, 80);   // the master's consumer time (100 ms) less one heartbeat period
  EXPECT_LE(cycles, 125);  // ... plus one
}

TEST(CanopenRobot, DrivesOnTheSyncClockAdvanceOnePeriodPerSyncEvenWhenSyncsQueueUp) {
  // A loaded host: the drives' thread runs late and finds several SYNCs waiting. On the SYNC clock each is one
  // period of the drives' time, so they keep producing a heartbeat per 20 SYNCs (0x1017 = 20 ms) and the master's
  // heartbeat consumer, which counts cycles, does not expire however the SYNCs bunch up.
  SimulatedDrivesConfig dc;
  dc.sync_clock = true;
  Rig rig({}, dc);
  rig.startUp();
  const std::int64_t t0_ns = rig.drives->now();
  const canopen_sim::DriveCounters before = rig.drives->counters();
  constexpr int kRounds = 40, kQueued = 5, kSyncs = kRounds * kQueued;
  for (int r = 0; r < kRounds; ++r) {
    for (int i = 0; i < kQueued; ++i) ASSERT_EQ(rig.robot->write(session::JointCommand{}), BackendStatus::Ok);
    (void)rig.drives->pollBlocking(0);
  }
  const canopen_sim::DriveCounters after = rig.drives->counters();
  EXPECT_EQ(after.syncs - before.syncs, static_cast<std::uint64_t>(kSyncs));
  const std::int64_t advanced_ns = rig.drives->now() - t0_ns;
  EXPECT_GE(advanced_ns, (kSyncs - 1) * 1'000'000LL);
  EXPECT_LE(advanced_ns, (kSyncs + 1) * 1'000'000LL);
  const std::uint64_t heartbeats = after.heartbeats_sent - before.heartbeats_sent;
  const std::uint64_t per_drive = heartbeats / static_cast<std::uint64_t>(kJoints);
  EXPECT_GE(per_drive, static_cast<std::uint64_t>(kSyncs / 20 - 1)) << heartbeats << " heartbeats";
  EXPECT_LE(per_drive, static_cast<std::uint64_t>(kSyncs / 20 + 1)) << heartbeats << " heartbeats";
  EXPECT_EQ(after.master_heartbeat_timeouts, before.master_heartbeat_timeouts);
}

TEST(CanopenRobot, DeactivateEngagesBrakesThenDisables) {
  Rig rig;
  rig.startUp();
  session::JointState js;
  long k = 0;
  const auto run = [&](const session::JointState& s) { return law(s, k++); };
  for (int i = 0; i < 50; ++i) (void)rig.cycle(run, js);
  ASSERT_EQ(rig.drives->cia402State(1), DriveState::OperationEnabled);
  rig.drives->start();
  ASSERT_EQ(rig.robot->deactivate(), BackendStatus::Ok) << rig.robot->lastError();
  rig.drives->stop();
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(rig.drives->cia402State(j), DriveState::SwitchOnDisabled);
    EXPECT_TRUE(rig.drives->brakeEngaged(j));
  }
  EXPECT_EQ(rig.robot->state(), BackendState::Inactive);
  EXPECT_EQ(rig.robot->read(js), BackendStatus::NotActive);
}

}  // namespace
}  // namespace ulel::hardware
