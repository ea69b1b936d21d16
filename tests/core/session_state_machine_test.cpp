// The engine's state machine in lockstep on the fake robot: normal completion,
// pause/resume, stop, emergency stop, pre-check failure, plan validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "session_rig.hpp"

namespace ulel::session::testing {
namespace {

std::vector<Phase> phaseSequence(const std::vector<TelemetrySample>& samples) {
  std::vector<Phase> seq;
  for (const auto& s : samples) {
    if (seq.empty() || seq.back() != s.phase) seq.push_back(s.phase);
  }
  return seq;
}

double maxStep(const std::vector<TelemetrySample>& s, std::size_t from, std::size_t to) {
  double m = 0.0;
  for (std::size_t i = from + 1; i < to && i < s.size(); ++i) {
    for (int j = 0; j < kJoints; ++j) m = std::fmax(m, std::fabs(s[i].qd_rad[j] - s[i - 1].qd_rad[j]));
  }
  return m;
}

TEST(SessionStateMachine, CompletesThroughEveryPhaseAndRecordsEachTransition) {
  SessionRig rig;
  const SessionSummary summary = rig.runToEnd();
  EXPECT_EQ(summary.status, SessionStatus::Completed);
  const std::vector<Phase> expected = {Phase::PreChecks, Phase::RampIn, Phase::Exercise, Phase::RampOut,
                                       Phase::Completed};
  EXPECT_EQ(phaseSequence(rig.sink.samples), expected);
  for (const char* msg : {"idle -> pre-checks: start", "pre-checks -> ramp-in: pre-checks passed",
                          "ramp-in -> exercise: ramp-in complete", "exercise -> ramp-out: exercise complete",
                          "ramp-out -> completed: ramp-out complete, at the rest pose"}) {
    EXPECT_NE(rig.findEvent(EventKind::Transition, msg), nullptr) << msg;
  }
  // Timing of the phases: pre-checks 20 ms, then the 8 s trajectory.
  const SessionEvent* ex = rig.findEvent(EventKind::Transition, "ramp-in -> exercise");
  ASSERT_NE(ex, nullptr);
  EXPECT_NEAR(ex->t_s, 0.02 + 1.0, 1.5e-3);
  EXPECT_NEAR(summary.duration_s, 0.02 + 8.0, 3e-3);
  // Ends at the rest pose with zero torque and brakes.
  EXPECT_TRUE(brakesEngaged(rig.backend.lastCommand()));
  EXPECT_EQ(rig.backend.lastCommand().torque_Nm, Vec3::Zero());
  for (int j = 0; j < kJoints; ++j)
    EXPECT_NEAR(rig.backend.trueQ()[j], kStartPose[j], TestPdController::restOffsetBound()[j]) << j;
  EXPECT_EQ(rig.backend.state(), BackendState::Inactive);  // deactivated at the end
  EXPECT_TRUE(rig.sink.finished);
  EXPECT_EQ(rig.sink.summary.status, SessionStatus::Completed);
}

TEST(SessionStateMachine, SummaryMetricsAgreeWithTheRecordedExercisePhase) {
  SessionRig rig;
  const SessionSummary summary = rig.runToEnd();
  // Independent recomputation of RTE and MCV (Table 4.1) from the telemetry.
  Vec3 se2 = Vec3::Zero(), sq2 = Vec3::Zero(), mcv = Vec3::Zero();
  for (const auto& s : rig.sink.samples) {
    if (s.phase != Phase::Exercise) continue;
    for (int j = 0; j < kJoints; ++j) {
      se2[j] += (s.qd_rad[j] - s.q_rad[j]) * (s.qd_rad[j] - s.q_rad[j]);
      sq2[j] += s.q_rad[j] * s.q_rad[j];
      mcv[j] = std::fmax(mcv[j], std::fabs(s.u_Nm[j]));
    }
  }
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_NEAR(summary.rte_percent[j], 100.0 * std::sqrt(se2[j]) / std::sqrt(sq2[j]), 1e-9) << j;
    EXPECT_DOUBLE_EQ(summary.mcv_Nm[j], mcv[j]) << j;
  }
  EXPECT_TRUE(summary.rte_percent.allFinite());
  EXPECT_GT(summary.rte_percent.minCoeff(), 0.0);
  EXPECT_GT(summary.mcv_Nm[0], 0.0);
  EXPECT_EQ(summary.samples, rig.sink.samples.size());
}

TEST(SessionStateMachine, PauseHoldsSmoothlyAndResumeContinuesTheExercise) {
  SessionRig rig;
  ASSERT_TRUE(rig.runUntil(3.0));
  rig.engine->post(SessionCommand::Pause);
  ASSERT_TRUE(rig.runUntil(4.5));
  EXPECT_EQ(rig.engine->phase(), Phase::Paused);
  const std::size_t pause_at = 3000;
  // After the 0.5 s deceleration the reference holds still and the arm follows it.
  const auto& s = rig.sink.samples;
  EXPECT_LT(maxStep(s, pause_at + 600, s.size()), 1e-12);
  for (int j = 0; j < kJoints; ++j)
    EXPECT_NEAR(s.back().q_rad[j], s.back().qd_rad[j], TestPdController::restOffsetBound()[j]) << j;
  EXPECT_NE(rig.findEvent(EventKind::Transition, "exercise -> paused: pause"), nullptr);
  rig.engine->post(SessionCommand::Resume);
  const SessionSummary summary = rig.runToEnd();
  EXPECT_NE(rig.findEvent(EventKind::Transition, "paused -> exercise: resume"), nullptr);
  EXPECT_EQ(summary.status, SessionStatus::Completed);
  // Pause (1.5 s) and the 1 s blend back onto the reference extend the session.
  EXPECT_NEAR(summary.duration_s, 0.02 + 8.0 + 1.5 + 1.0, 5e-3);
  // No jump in the reference anywhere (max speed ~0.24 rad/s -> < 1 mrad per cycle).
  EXPECT_LT(maxStep(rig.sink.samples, 0, rig.sink.samples.size()), 1e-3);
}

TEST(SessionStateMachine, StopRampsOutToTheRestPoseAndBrakes) {
  SessionRig rig;
  ASSERT_TRUE(rig.runUntil(2.5));
  rig.engine->post(SessionCommand::Stop);
  const SessionSummary summary = rig.runToEnd();
  EXPECT_EQ(summary.status, SessionStatus::Stopped);
  EXPECT_NE(rig.findEvent(EventKind::Transition, "exercise -> stopping: stop"), nullptr);
  EXPECT_NE(rig.findEvent(EventKind::Transition, "stopping -> stopped: stopped at the rest pose"), nullptr);
  for (int j = 0; j < kJoints; ++j)
    EXPECT_NEAR(rig.backend.trueQ()[j], kStartPose[j], TestPdController::restOffsetBound()[j]) << j;
  EXPECT_TRUE(brakesEngaged(rig.backend.lastCommand()));
  EXPECT_LT(maxStep(rig.sink.samples, 0, rig.sink.samples.size()), 1e-3);
  EXPECT_LT(summary.duration_s, 7.0);
}

TEST(SessionStateMachine, EmergencyStopCutsTorqueAndBrakesInTheSameCycle) {
  SessionRig rig;
  ASSERT_TRUE(rig.runUntil(3.0));
  EXPECT_NE(rig.last().u_Nm[0], 0.0);
  rig.engine->post(SessionCommand::EmergencyStop);
  EXPECT_FALSE(rig.engine->stepCycle());  // the session ends with this cycle
  const TelemetrySample& s = rig.last();
  EXPECT_EQ(s.phase, Phase::Stopped);
  for (double u : s.u_Nm) EXPECT_EQ(u, 0.0);
  EXPECT_NE(s.safety_flags & bit(SafetyRule::EmergencyStop), 0u);
  EXPECT_TRUE(brakesEngaged(rig.backend.lastCommand()));
  EXPECT_NE(rig.findEvent(EventKind::Transition, "exercise -> stopped: emergency stop"), nullptr);
  EXPECT_EQ(rig.runToEnd().status, SessionStatus::Stopped);
}

TEST(SessionStateMachine, CommandsThatDoNotApplyAreRefusedWithAReasonAndChangeNothing) {
  SessionRig rig;
  ASSERT_TRUE(rig.runUntil(2.0));
  rig.engine->post(SessionCommand::Resume);  // not paused
  rig.engine->post(SessionCommand::Start);   // already started
  ASSERT_TRUE(rig.runUntil(2.1));
  EXPECT_EQ(rig.engine->phase(), Phase::Exercise);
  const SessionEvent* resume = rig.findEvent(EventKind::Command, "command refused: resume");
  ASSERT_NE(resume, nullptr);
  EXPECT_EQ(resume->refusal, CommandRefusal::NotPaused);
  const SessionEvent* start = rig.findEvent(EventKind::Command, "command refused: start");
  ASSERT_NE(start, nullptr);
  EXPECT_EQ(start->refusal, CommandRefusal::AlreadyStarted);
  int transitions = 0;
  for (const auto& e : rig.sink.events) transitions += e.kind == EventKind::Transition ? 1 : 0;
  EXPECT_EQ(transitions, 3);  // idle->pre-checks->ramp-in->exercise only
}

TEST(SessionStateMachine, PreChecksRejectAnArmAwayFromTheTrajectoryStart) {
  SessionRig rig(false, SafetyConfig::fromDevice(model::defaultDeviceConfig()), EngineConfig{},
                 kStartPose + Vec3(0.0, 0.1, 0.0));
  const SessionSummary summary = rig.runToEnd();
  EXPECT_EQ(summary.status, SessionStatus::Faulted);
  const SessionEvent* e = rig.findEvent(EventKind::SafetyTrip, "pre-checks failed: arm not at the trajectory start");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->joint, 1);
  EXPECT_NEAR(e->value, -0.1, 1e-12);
  EXPECT_TRUE(brakesEngaged(rig.backend.lastCommand()));
  EXPECT_LT((rig.backend.trueQ() - (kStartPose + Vec3(0.0, 0.1, 0.0))).norm(), 1e-12);  // never moved
}

// Incremental encoders: a joint whose position is not referenced fails the pre-checks with its own code,
// before any other check (its position means nothing), and nothing moves.
TEST(SessionStateMachine, PreChecksRejectAnUnreferencedJointAndNothingMoves) {
  SessionRig rig;
  rig.backend.unreferenced_joint = 2;
  const SessionSummary summary = rig.runToEnd();
  EXPECT_EQ(summary.status, SessionStatus::Faulted);
  const auto it = std::find_if(rig.sink.events.begin(), rig.sink.events.end(),
                               [](const SessionEvent& e) { return e.code == EventCode::PreChecksNotReferenced; });
  ASSERT_NE(it, rig.sink.events.end());
  EXPECT_EQ(it->kind, EventKind::SafetyTrip);
  EXPECT_EQ(it->joint, 2);
  EXPECT_STREQ(toString(it->code), "prechecks.not_referenced");
  EXPECT_TRUE(brakesEngaged(rig.backend.lastCommand()));
  EXPECT_LT((rig.backend.trueQ() - kStartPose).norm(), 1e-12);  // never moved
  for (const auto& e : rig.sink.events) EXPECT_NE(e.to, Phase::RampIn) << e.message.data();
}

TEST(SessionStateMachine, PlanOutsideTheRangeOfMotionIsRejectedWithItsJoint) {
  FakeBackend backend;
  TestPdController controller;
  CosineExercise traj(kStartPose, Vec3(0.0, 1.2, 0.0), 4.0, 1);  // elbow to 2.2 rad > 1.90
  SessionPlan plan = cosinePlan(traj);
  plan.exercise_end_s = 3.0;
  try {
    SessionEngine engine(backend, controller, nullptr, plan, SafetyConfig::fromDevice(model::defaultDeviceConfig()),
                         EngineConfig{});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joint 1"), std::string::npos) << e.what();
  }
  plan = cosinePlan(traj);
  plan.exercise_end_s = 0.5;  // before ramp-in end
  EXPECT_THROW(SessionEngine(backend, controller, nullptr, plan, SafetyConfig::fromDevice(model::defaultDeviceConfig()),
                             EngineConfig{}),
               std::invalid_argument);
}

// A latched backend fault is never cleared by the engine on its own: prepare() refuses, naming
// it, and only the operator's acknowledgement (recover()) lets a session start.
TEST(SessionStateMachine, ALatchedBackendFaultNeedsTheOperatorsAcknowledgementBeforeASession) {
  FakeBackend backend(kStartPose);
  ASSERT_EQ(backend.configure(), BackendStatus::Ok);
  backend.latchFault();
  TestPdController controller;
  CosineExercise trajectory{kStartPose, Vec3(0.2, 0.3, 0.2), 4.0, 2};
  SessionEngine engine(backend, controller, nullptr, cosinePlan(trajectory),
                       SafetyConfig::fromDevice(model::defaultDeviceConfig()), EngineConfig{});
  EXPECT_THROW(engine.prepare(), LatchedBackendFault);
  EXPECT_EQ(backend.state(), BackendState::Error);  // still latched
  EXPECT_EQ(backend.recovers, 0);
  EXPECT_EQ(backend.writes(), 0);  // and nothing was commanded

  EXPECT_EQ(engine.acknowledgeBackendFault(), BackendStatus::Ok);
  EXPECT_EQ(backend.recovers, 1);
  EXPECT_EQ(backend.state(), BackendState::Inactive);
  const SessionSummary summary = engine.runLockstep();
  EXPECT_EQ(summary.status, SessionStatus::Completed);
  EXPECT_THROW((void)engine.acknowledgeBackendFault(), std::logic_error);  // not once the session ran
}

}  // namespace
}  // namespace ulel::session::testing
