// A protocol trajectory driven through the session engine (lockstep, fake robot):
// SessionPlan::fromProtocol takes the protocol's phase boundaries and rest pose,
// and the engine's phase transitions land on them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "../core/session_test_support.hpp"
#include "ulel/protocols/trajectory.hpp"
#include "ulel/session/recorder.hpp"
#include "ulel/session/session_engine.hpp"

namespace ulel::session::testing {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const SessionEvent* find(const RecordingSink& sink, const char* prefix) {
  for (const auto& e : sink.events) {
    if (e.kind == EventKind::Transition && std::strncmp(e.message.data(), prefix, std::strlen(prefix)) == 0) return &e;
  }
  return nullptr;
}

TEST(SessionProtocolPlan, EnginePhasesFollowTheProtocolBoundaries) {
  protocols::Prescription p;
  p.id = "test";
  p.name = "elbow";
  protocols::JointMotion elbow;
  elbow.min_rad = 50.0 * kDeg;
  elbow.max_rad = 75.0 * kDeg;
  elbow.period_s = 3.0;
  p.joints[1] = elbow;
  p.repetitions = 2;
  p.rest_pose_rad = Vec3(0.3, 1.0, 0.0);
  const Vec3 start(0.3, 1.0, 0.0);
  const protocols::ProtocolTrajectory traj(p, start, model::defaultDeviceConfig());

  FakeBackend backend(start);
  TestPdController controller;
  const SessionPlan plan = SessionPlan::fromProtocol(traj);
  EXPECT_DOUBLE_EQ(plan.ramp_in_end_s, traj.rampInEnd_s());
  EXPECT_DOUBLE_EQ(plan.exercise_end_s, traj.exerciseEnd_s());
  EXPECT_EQ(plan.rest_pose_rad, traj.restPose());
  SessionEngine engine(backend, controller, nullptr, plan, SafetyConfig::fromDevice(model::defaultDeviceConfig()),
                       EngineConfig{});
  RecordingSink sink;
  Recorder recorder(engine, sink);
  const SessionSummary summary = engine.runLockstep(&recorder);
  recorder.finish(summary);

  EXPECT_EQ(summary.status, SessionStatus::Completed);
  const double pre = EngineConfig{}.pre_checks_s;
  const SessionEvent* ex = find(sink, "ramp-in -> exercise");
  const SessionEvent* out = find(sink, "exercise -> ramp-out");
  const SessionEvent* done = find(sink, "ramp-out -> completed");
  ASSERT_NE(ex, nullptr);
  ASSERT_NE(out, nullptr);
  ASSERT_NE(done, nullptr);
  EXPECT_NEAR(ex->t_s, pre + traj.rampInEnd_s(), 1.5e-3);
  EXPECT_NEAR(out->t_s, pre + traj.exerciseEnd_s(), 1.5e-3);
  EXPECT_NEAR(done->t_s, pre + traj.duration(), 1.5e-3);  // the protocol ends at its rest pose: no extra move
  for (int j = 0; j < kJoints; ++j)
    EXPECT_NEAR(backend.trueQ()[j], traj.restPose()[j], TestPdController::restOffsetBound()[j]) << j;
}

}  // namespace
}  // namespace ulel::session::testing
