// A whole session through the SessionEngine over CAN: the CanopenRobot master
// against the simulated drives on a socketpair, in lockstep (the test polls the
// drives after every engine cycle), compared with the same session on the
// direct SimulatedRobot.
#include <gtest/gtest.h>
#include <sys/socket.h>

#include <cmath>

#include "sim_session_rig.hpp"
#include "ulel/hardware/canopen_robot.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"

namespace ulel::hardware::testing {
namespace {

struct SessionRun {
  SessionSummary summary;
  std::vector<TelemetrySample> samples;
  std::vector<SessionEvent> events;
};

SessionPlan plan(const CosineExercise& traj) {
  SessionPlan p;
  p.reference = &traj;
  p.ramp_in_end_s = 1.0;
  p.exercise_end_s = 7.0;
  p.rest_pose_rad = kStartPose;
  return p;
}

SessionRun directSession() {
  SimulatedRobot robot(robotConfig());
  control::PdGravityController controller(model::NominalModel::fromDevice(model::defaultDeviceConfig()));
  CosineExercise traj(kStartPose, Vec3(0.2, 0.3, 0.2), 4.0, 2);
  SessionEngine engine(robot, controller, nullptr, plan(traj), SafetyConfig::fromDevice(model::defaultDeviceConfig()),
                       EngineConfig{});
  RecordingSink sink;
  Recorder recorder(engine, sink);
  SessionRun r;
  r.summary = engine.runLockstep(&recorder);
  recorder.finish(r.summary);
  r.samples = sink.samples;
  r.events = sink.events;
  return r;
}

SessionRun canSession() {
  int fds[2];
  EXPECT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0);
  canopen_sim::SimulatedDrivesConfig dc;
  dc.plant = robotConfig().plant;
  dc.q0_rad = kStartPose;
  canopen_sim::SimulatedDrives drives(can::SocketCanTransport::adopt(fds[1]), dc, can::monotonicNowNs());
  CanopenRobotConfig mc;
  mc.tpdo_wait_ns = 50'000'000;  // prepare()'s read, while the drives answer from their thread
  mc.reference_pose_rad = kStartPose;
  CanopenRobot robot(can::SocketCanTransport::adopt(fds[0]), mc);
  control::PdGravityController controller(model::NominalModel::fromDevice(model::defaultDeviceConfig()));
  CosineExercise traj(kStartPose, Vec3(0.2, 0.3, 0.2), 4.0, 2);
  SessionEngine engine(robot, controller, nullptr, plan(traj), SafetyConfig::fromDevice(model::defaultDeviceConfig()),
                       EngineConfig{});
  RecordingSink sink;
  Recorder recorder(engine, sink);
  drives.start();
  // The drives power up unreferenced (incremental encoders): the arm is at the reference pose, confirmed.
  EXPECT_EQ(robot.configure(), BackendStatus::Ok) << robot.lastError();
  EXPECT_EQ(robot.referenceAtConfirmedPose(), BackendStatus::Ok) << robot.lastError();
  engine.prepare();
  drives.stop();
  engine.post(SessionCommand::Start);
  std::int64_t t = drives.now();
  (void)drives.poll(t);
  while (engine.stepCycle()) {
    t += 1'000'000;
    (void)drives.poll(t);
    if ((engine.cycles() & 63u) == 0) recorder.drain();
  }
  drives.start();
  SessionRun r;
  r.summary = engine.finish();
  drives.stop();
  recorder.finish(r.summary);
  r.samples = sink.samples;
  r.events = sink.events;
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_EQ(drives.cia402State(j), session::DriveState::SwitchOnDisabled) << "drives disabled at the end";
    EXPECT_TRUE(drives.brakeEngaged(j));
  }
  EXPECT_EQ(robot.missedCycles(), 0u);
  return r;
}

TEST(SessionOverCanopen, WholeSessionMatchesTheDirectSimulation) {
  const SessionRun direct = directSession();
  const SessionRun can = canSession();
  ASSERT_EQ(direct.summary.status, SessionStatus::Completed);
  ASSERT_EQ(can.summary.status, SessionStatus::Completed);
  ASSERT_GT(can.samples.size(), 8000u);
  const std::size_t n = std::min(can.samples.size(), direct.samples.size());
  double max_dq = 0.0, max_du = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int j = 0; j < kJoints; ++j) {
      max_dq = std::max(max_dq, std::fabs(can.samples[i].q_rad[j] - direct.samples[i].q_rad[j]));
      max_du = std::max(max_du, std::fabs(can.samples[i].u_Nm[j] - direct.samples[i].u_Nm[j]));
    }
  }
  std::printf("samples %zu / %zu, max |dq| %.3g rad, max |du| %.3g N·m\n", can.samples.size(), direct.samples.size(),
              max_dq, max_du);
  for (int j = 0; j < kJoints; ++j) {
    std::printf("joint %d RTE %.4f / %.4f %%, MCV %.4f / %.4f N·m\n", j, can.summary.rte_percent[j],
                direct.summary.rte_percent[j], can.summary.mcv_Nm[j], direct.summary.mcv_Nm[j]);
  }
  EXPECT_EQ(can.samples.size(), direct.samples.size());
  // Measured: 37 urad, RTE within 0.005 percentage points, MCV within 0.3 %. The differences are the drives'
  // per-mille torque resolution and the period of zero torque while each drive enables.
  EXPECT_LT(max_dq, 1e-4);
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_NEAR(can.summary.rte_percent[j], direct.summary.rte_percent[j], 0.02);
    EXPECT_NEAR(can.summary.mcv_Nm[j], direct.summary.mcv_Nm[j], 0.01 * direct.summary.mcv_Nm[j] + 0.005);
  }
}

}  // namespace
}  // namespace ulel::hardware::testing
