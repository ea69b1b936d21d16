// The brakes' feedback at the engine's seam (robot_backend.hpp, EngineConfig): after the pre-checks
// the brakes are released with zero torque and the controller's torque starts only on every joint's
// released feedback (bounded: a brake that never releases is a safe stop without torque); at the end
// the brakes' engaged feedback comes before deactivate() disables the drives (bounded: an alarm).
// Lockstep, the fake backend's brake feedback delayed or stuck.
#include <gtest/gtest.h>

#include <cmath>

#include "session_rig.hpp"

namespace ulel::session::testing {
namespace {

/// The session time of the first transition into `to`, or NaN.
double transitionTime(SessionRig& rig, Phase to) {
  rig.recorder->drain();
  for (const auto& e : rig.sink.events)
    if (e.code == EventCode::Transition && e.to == to) return e.t_s;
  return std::nan("");
}

bool anyTorqueBefore(SessionRig& rig, double t_s) {
  rig.recorder->drain();
  for (const auto& s : rig.sink.samples) {
    if (s.t_s >= t_s - 1e-9) break;
    for (double u : s.u_Nm)
      if (u != 0.0) return true;
  }
  return false;
}

TEST(SessionBrakes, TorqueStartsOnlyOnTheReleasedFeedbackOfEveryBrake) {
  SessionRig rig(false);
  rig.backend.brake_delay_writes = 40;  // slow brakes: 40 ms
  const SessionSummary summary = rig.runToEnd();
  EXPECT_EQ(summary.status, SessionStatus::Completed);
  const double prechecks = transitionTime(rig, Phase::PreChecks);
  const double ramp_in = transitionTime(rig, Phase::RampIn);
  ASSERT_TRUE(std::isfinite(ramp_in));
  // Pre-checks (20 ms) then at least the 40 writes of the brakes' delay.
  EXPECT_GE(ramp_in - prechecks, 0.02 + 0.04 - 1e-9);
  EXPECT_LE(ramp_in - prechecks, 0.02 + 0.04 + 3e-3);
  EXPECT_FALSE(anyTorqueBefore(rig, ramp_in));
}

TEST(SessionBrakes, ABrakeThatNeverReleasesIsASafeStopWithoutTorque) {
  EngineConfig config;
  config.brake_release_timeout_s = 0.1;
  SessionRig rig(false, SafetyConfig::fromDevice(model::defaultDeviceConfig()), config);
  rig.backend.brake_never_releases_joint = 1;
  const SessionSummary summary = rig.runToEnd();
  EXPECT_EQ(summary.status, SessionStatus::Faulted);
  const SessionEvent* e = nullptr;
  for (const auto& ev : rig.sink.events)
    if (ev.code == EventCode::BrakeNotReleased) e = &ev;
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->kind, EventKind::SafetyTrip);
  EXPECT_EQ(e->joint, 1);
  EXPECT_NEAR(e->value, 0.1, 1.5e-3);
  EXPECT_DOUBLE_EQ(e->limit, 0.1);
  EXPECT_FALSE(std::isfinite(transitionTime(rig, Phase::RampIn)));  // the exercise never started
  EXPECT_FALSE(anyTorqueBefore(rig, 1e9));
  EXPECT_TRUE(brakesEngaged(rig.backend.lastCommand()));
}

TEST(SessionBrakes, TheBrakesReportEngagedBeforeTheDrivesAreDisabled) {
  SessionRig rig(false);
  rig.backend.brake_delay_writes = 30;
  EXPECT_EQ(rig.runToEnd().status, SessionStatus::Completed);
  ASSERT_TRUE(rig.backend.feedback_engaged_at_deactivate.has_value());
  EXPECT_TRUE(*rig.backend.feedback_engaged_at_deactivate);
  EXPECT_TRUE(brakesEngaged(rig.backend.lastCommand()));
  EXPECT_EQ(rig.backend.lastCommand().torque_Nm, Vec3::Zero());
  for (const auto& e : rig.sink.events) EXPECT_NE(e.code, EventCode::BrakeNotEngaged);
}

TEST(SessionBrakes, AnInterruptedSessionBrakesWithFeedbackBeforeDisabling) {
  EngineConfig config;
  config.max_cycles = 3000;  // mid-exercise, the brakes released
  SessionRig rig(false, SafetyConfig::fromDevice(model::defaultDeviceConfig()), config);
  rig.backend.brake_delay_writes = 5;
  EXPECT_EQ(rig.runToEnd().status, SessionStatus::Interrupted);
  ASSERT_TRUE(rig.backend.feedback_engaged_at_deactivate.has_value());
  EXPECT_TRUE(*rig.backend.feedback_engaged_at_deactivate);
}

TEST(SessionBrakes, ABrakeThatNeverEngagesRaisesAnAlarmAndTheDrivesAreDisabledAnyway) {
  EngineConfig config;
  config.brake_engage_timeout_s = 0.05;
  SessionRig rig(false, SafetyConfig::fromDevice(model::defaultDeviceConfig()), config);
  rig.backend.brake_never_engages_joint = 2;
  rig.runToEnd();
  const SessionEvent* e = nullptr;
  for (const auto& ev : rig.sink.events)
    if (ev.code == EventCode::BrakeNotEngaged) e = &ev;
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->kind, EventKind::Alarm);
  EXPECT_EQ(e->joint, 2);
  EXPECT_NEAR(e->value, 0.05, 1.5e-3);
  EXPECT_EQ(rig.backend.state(), BackendState::Inactive);  // disabled after the bounded wait
  ASSERT_TRUE(rig.backend.feedback_engaged_at_deactivate.has_value());
  EXPECT_FALSE(*rig.backend.feedback_engaged_at_deactivate);
}

// A lost link cannot bring the engaged feedback: the wait ends at once with the alarm instead of running its
// whole bound (on CAN in lockstep each missing sample costs a TPDO wait, so a bus-off took minutes).
TEST(SessionBrakes, ALostLinkEndsTheEngagedWaitAtOnce) {
  EngineConfig config;
  config.brake_engage_timeout_s = 5.0;
  SessionRig rig(false, SafetyConfig::fromDevice(model::defaultDeviceConfig()), config);
  rig.backend.brake_never_engages_joint = 1;
  ASSERT_TRUE(rig.runUntil(2.0));
  rig.backend.comm_timeout = true;  // the bus is gone: the safe stop, then the end
  const SessionSummary summary = rig.runToEnd();
  EXPECT_EQ(summary.status, SessionStatus::Faulted);
  const SessionEvent* e = nullptr;
  for (const auto& ev : rig.sink.events)
    if (ev.code == EventCode::BrakeNotEngaged) e = &ev;
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->joint, 1);
  EXPECT_LT(e->value, 0.01) << "the wait ran on after the link was lost";
  EXPECT_EQ(rig.backend.state(), BackendState::Inactive);
}

TEST(SessionBrakes, TheWaitsAreValidated) {
  SessionRig rig(false);
  EngineConfig bad;
  bad.brake_release_timeout_s = 0.0;
  EXPECT_THROW(SessionEngine(rig.backend, rig.controller, nullptr, cosinePlan(rig.trajectory),
                             SafetyConfig::fromDevice(model::defaultDeviceConfig()), bad),
               std::invalid_argument);
  bad = EngineConfig{};
  bad.brake_engage_timeout_s = std::nan("");
  EXPECT_THROW(SessionEngine(rig.backend, rig.controller, nullptr, cosinePlan(rig.trajectory),
                             SafetyConfig::fromDevice(model::defaultDeviceConfig()), bad),
               std::invalid_argument);
}

}  // namespace
}  // namespace ulel::session::testing
