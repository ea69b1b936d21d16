// A whole session on the simulated plant: completes, and two lockstep runs are
// bit-for-bit identical (plant noise seeded, no wall clock in the loop).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "sim_session_rig.hpp"

namespace ulel::hardware::testing {
namespace {

std::vector<TelemetrySample> noisySession(SessionSummary& summary) {
  SimulatedRobotConfig rc = robotConfig();
  rc.plant.position_snr_db = 60.0;  // seeded encoder noise
  rc.plant.arm = sim::HumanArmConfig::subjectA();
  SimulatedRobot robot(rc);
  control::PdGravityController controller(model::NominalModel::fromDevice(model::defaultDeviceConfig()));
  CosineExercise traj(kStartPose, Vec3(0.2, 0.3, 0.2), 4.0, 2);
  SessionPlan plan;
  plan.reference = &traj;
  plan.ramp_in_end_s = 1.0;
  plan.exercise_end_s = 7.0;
  plan.rest_pose_rad = kStartPose;
  SessionEngine engine(robot, controller, nullptr, plan, SafetyConfig::fromDevice(model::defaultDeviceConfig()),
                       EngineConfig{});
  RecordingSink sink;
  Recorder recorder(engine, sink);
  summary = engine.runLockstep(&recorder);
  recorder.finish(summary);
  return sink.samples;
}

TEST(SessionOnSimulatedRobot, LockstepRunsAreBitIdenticalAndComplete) {
  SessionSummary a_summary, b_summary;
  const auto a = noisySession(a_summary);
  const auto b = noisySession(b_summary);
  EXPECT_EQ(a_summary.status, SessionStatus::Completed);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 8000u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(std::memcmp(a[i].q_rad.data(), b[i].q_rad.data(), sizeof(a[i].q_rad)), 0) << i;
    ASSERT_EQ(std::memcmp(a[i].u_Nm.data(), b[i].u_Nm.data(), sizeof(a[i].u_Nm)), 0) << i;
    ASSERT_EQ(a[i].phase, b[i].phase) << i;
  }
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_EQ(a_summary.rte_percent[j], b_summary.rte_percent[j]);
    EXPECT_GT(a_summary.mcv_Nm[j], 0.0);
  }
}

// Fault injection of the referencing rule: a simulated robot configured with an unreferenced elbow (an
// incremental encoder not homed) fails the pre-checks with prechecks.not_referenced naming the elbow, and the
// arm never moves; after the reference step (the confirmation of the known pose) the same session runs.
TEST(SessionOnSimulatedRobot, AnUnreferencedJointFailsThePreChecksAndNothingMoves) {
  for (const bool confirm : {false, true}) {
    SimulatedRobotConfig rc = robotConfig();
    rc.referenced = {true, false, true};
    SimulatedRobot robot(rc);
    control::PdGravityController controller(model::NominalModel::fromDevice(model::defaultDeviceConfig()));
    CosineExercise traj(kStartPose, Vec3(0.2, 0.3, 0.2), 4.0, 1);
    SessionPlan plan;
    plan.reference = &traj;
    plan.ramp_in_end_s = 1.0;
    plan.exercise_end_s = 3.0;
    plan.rest_pose_rad = kStartPose;
    SessionEngine engine(robot, controller, nullptr, plan, SafetyConfig::fromDevice(model::defaultDeviceConfig()),
                         EngineConfig{});
    if (confirm) {
      ASSERT_EQ(robot.configure(), BackendStatus::Ok);
      EXPECT_FALSE(robot.positionReferenced(1));
      ASSERT_EQ(robot.referenceAtCurrentPose(), BackendStatus::Ok);
      EXPECT_TRUE(robot.positionReferenced(1));
    }
    RecordingSink sink;
    Recorder recorder(engine, sink);
    const SessionSummary summary = engine.runLockstep(&recorder);
    recorder.finish(summary);
    const auto it = std::find_if(sink.events.begin(), sink.events.end(),
                                 [](const SessionEvent& e) { return e.code == EventCode::PreChecksNotReferenced; });
    if (confirm) {
      EXPECT_EQ(summary.status, SessionStatus::Completed);
      EXPECT_EQ(it, sink.events.end());
      continue;
    }
    EXPECT_EQ(summary.status, SessionStatus::Faulted);
    ASSERT_NE(it, sink.events.end());
    EXPECT_EQ(it->joint, 1);
    EXPECT_EQ(it->kind, EventKind::SafetyTrip);
    EXPECT_LT((robot.plant().state().q_rad - kStartPose).norm(), 1e-3);  // held by the brakes, never driven
    for (const auto& smp : sink.samples)
      for (const double u : smp.u_Nm) ASSERT_EQ(u, 0.0) << smp.t_s;
  }
}

}  // namespace
}  // namespace ulel::hardware::testing
