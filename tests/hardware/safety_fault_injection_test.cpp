// Every safety rule tripped through the simulated robot's fault hooks on the
// real plant model: the trip event, the resulting phase and the command sent.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim_session_rig.hpp"

namespace ulel::hardware::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

SafetyConfig deviceSafety() { return SafetyConfig::fromDevice(model::defaultDeviceConfig()); }

/// SafeStop: the trip cycle already commands zero torque with brakes, the session
/// ends Faulted and the arm stays near where it was.
void expectSafeStop(SimSessionRig& rig, SafetyRule rule, const std::string& event_prefix, double fault_t_s) {
  const SessionSummary summary = rig.runToEnd();
  EXPECT_EQ(summary.status, SessionStatus::Faulted);
  const SessionEvent* trip = rig.findEvent(EventKind::SafetyTrip, event_prefix);
  ASSERT_NE(trip, nullptr) << event_prefix;
  EXPECT_NE(std::string(trip->message.data()).find("safe stop"), std::string::npos) << trip->message.data();
  EXPECT_GE(trip->t_s, fault_t_s - 2e-3);
  const long i = rig.firstFlagged(rule);
  ASSERT_GE(i, 0);
  const TelemetrySample& s = rig.sink.samples[static_cast<std::size_t>(i)];
  EXPECT_EQ(s.phase, Phase::Faulted);
  for (double u : s.u_Nm) EXPECT_EQ(u, 0.0);
  EXPECT_EQ(static_cast<std::size_t>(i) + 1, rig.sink.samples.size());  // the session ends with that cycle
  EXPECT_TRUE(allBrakes(rig.robot.lastCommand()));
  EXPECT_EQ(rig.robot.lastCommand().torque_Nm, Vec3::Zero());
  bool entered_faulted = false;
  for (const auto& e : rig.sink.events) {
    entered_faulted = entered_faulted || (e.kind == EventKind::Transition &&
                                          std::string(e.message.data()).find(" -> faulted: ") != std::string::npos);
  }
  EXPECT_TRUE(entered_faulted);
}

TEST(SafetyFaultInjection, EncoderNaNIsNonFiniteSafeStop) {
  SimSessionRig rig;
  rig.robot.injectFault({FaultKind::EncoderNaN, 1, 2.0, kInf, 0.0});
  expectSafeStop(rig, SafetyRule::NonFinite, "non-finite", 2.0);
}

TEST(SafetyFaultInjection, CommTimeoutIsBackendHealthSafeStop) {
  SimSessionRig rig;
  rig.robot.injectFault({FaultKind::CommTimeout, 0, 2.0, kInf, 0.0});
  expectSafeStop(rig, SafetyRule::BackendHealth, "backend-health", 2.0);
}

TEST(SafetyFaultInjection, DriveFaultIsBackendHealthSafeStopOnItsJoint) {
  SimSessionRig rig;
  rig.robot.injectFault({FaultKind::DriveFault, 2, 2.0, kInf, 0.0});
  expectSafeStop(rig, SafetyRule::BackendHealth, "backend-health", 2.0);
  {
    const SessionEvent* e = rig.findEvent(EventKind::SafetyTrip, "backend-health");
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->joint, 2);
  }
}

TEST(SafetyFaultInjection, PressedLimitSwitchIsSafeStop) {
  SimSessionRig rig;
  rig.robot.injectFault({FaultKind::LimitSwitch, 0, 2.0, kInf, 1.0});
  expectSafeStop(rig, SafetyRule::LimitSwitch, "limit-switch", 2.0);
  {
    const SessionEvent* e = rig.findEvent(EventKind::SafetyTrip, "limit-switch");
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->joint, 0);
  }
}

TEST(SafetyFaultInjection, EncoderJumpIsTrackingErrorSafeStop) {
  SimSessionRig rig;
  rig.robot.injectFault({FaultKind::EncoderJump, 1, 2.0, kInf, 0.25});
  expectSafeStop(rig, SafetyRule::TrackingError, "tracking-error", 2.0);
  const SessionEvent* trip = rig.findEvent(EventKind::SafetyTrip, "tracking-error");
  ASSERT_NE(trip, nullptr);
  EXPECT_EQ(trip->joint, 1);
  EXPECT_NEAR(trip->value, -0.25, 0.02);  // q_ref - q: the jump plus the small tracking error
  // The true arm did not follow the bogus reading.
  EXPECT_LT(std::fabs(rig.robot.plant().state().q_rad[1] - rig.trajectory.sample(1.98).q_rad[1]), 0.03);
}

TEST(SafetyFaultInjection, FrozenEncoderIsCaughtByTheTrackingError) {
  SafetyConfig safety = deviceSafety();
  safety.joints[1].max_tracking_error_rad = 0.1;
  SimSessionRig rig(safety);
  rig.robot.injectFault({FaultKind::EncoderFreeze, 1, 1.0, kInf, 0.0});  // elbow reads 1.15 rad from t = 1 s
  expectSafeStop(rig, SafetyRule::TrackingError, "tracking-error", 1.0);
  {
    const SessionEvent* e = rig.findEvent(EventKind::SafetyTrip, "tracking-error");
    ASSERT_NE(e, nullptr);
    EXPECT_EQ(e->joint, 1);
  }
}

TEST(SafetyFaultInjection, PushOutOfThePatientRangeIsAControlledStop) {
  SafetyConfig safety = deviceSafety();
  safety.joints[2].patient_max_rad = 0.25;  // the exercise peaks at 0.2 rad
  SimSessionRig rig(safety);
  rig.robot.injectFault({FaultKind::ExternalTorque, 2, 1.5, kInf, 3.0});  // ~0.1 rad with Kp = 30
  const SessionSummary summary = rig.runToEnd();
  EXPECT_EQ(summary.status, SessionStatus::Faulted);
  const SessionEvent* trip = rig.findEvent(EventKind::SafetyTrip, "range-of-motion: controlled stop");
  ASSERT_NE(trip, nullptr);
  EXPECT_EQ(trip->joint, 2);
  EXPECT_GT(trip->value, 0.25);
  EXPECT_DOUBLE_EQ(trip->limit, 0.25);
  ASSERT_NE(rig.findEvent(EventKind::Transition, "exercise -> faulted: range-of-motion"), nullptr);
  ASSERT_NE(rig.findEvent(EventKind::Info, "controlled stop: held, brakes engaged"), nullptr);
  // Decelerate and hold actively (torque on, brakes off) for 0.3 + 0.5 s, then brake.
  const long i = rig.firstFlagged(SafetyRule::RangeOfMotion);
  ASSERT_GE(i, 0);
  const auto& samples = rig.sink.samples;
  const std::size_t hold = static_cast<std::size_t>(i) + 400;
  ASSERT_LT(hold, samples.size());
  EXPECT_EQ(samples[hold].phase, Phase::Faulted);
  EXPECT_NE(samples[hold].u_Nm[0], 0.0);  // still controlled (gravity held by the motors)
  EXPECT_NEAR(samples.back().t_s - samples[static_cast<std::size_t>(i)].t_s, 0.8, 2e-3);
  EXPECT_TRUE(allBrakes(rig.robot.lastCommand()));
  // The reference of the hold stays put after the deceleration.
  EXPECT_NEAR(samples[hold].qd_rad[2], samples.back().qd_rad[2], 1e-12);
}

TEST(SafetyFaultInjection, SpasmFasterThanTheVelocityLimitIsAControlledStop) {
  SafetyConfig safety = deviceSafety();
  safety.joints[2].max_speed_radps = 0.5;
  SimSessionRig rig(safety);
  rig.robot.injectFault({FaultKind::ExternalTorque, 2, 1.5, kInf, 4.0});
  const SessionSummary summary = rig.runToEnd();
  EXPECT_EQ(summary.status, SessionStatus::Faulted);
  const SessionEvent* trip = rig.findEvent(EventKind::SafetyTrip, "velocity: controlled stop");
  ASSERT_NE(trip, nullptr);
  EXPECT_EQ(trip->joint, 2);
  EXPECT_GT(std::fabs(trip->value), 0.5);
  EXPECT_NE(rig.findEvent(EventKind::Transition, "exercise -> faulted: velocity"), nullptr);
  EXPECT_NE(rig.findEvent(EventKind::Info, "controlled stop: held, brakes engaged"), nullptr);
  // Decelerated and held by the motors for 0.3 + 0.5 s (no escalation), then braked.
  const long i = rig.firstFlagged(SafetyRule::Velocity);
  ASSERT_GE(i, 0);
  const auto& samples = rig.sink.samples;
  EXPECT_NEAR(samples.back().t_s - samples[static_cast<std::size_t>(i)].t_s, 0.8, 2e-3);
  const TelemetrySample& held = samples[static_cast<std::size_t>(i) + 600];
  EXPECT_EQ(held.phase, Phase::Faulted);
  EXPECT_NE(held.u_Nm[1], 0.0);
  EXPECT_LT(std::fabs(held.dq_radps[2]), 0.5);  // the spasm's speed is taken out
  EXPECT_TRUE(allBrakes(rig.robot.lastCommand()));
}

TEST(SafetyFaultInjection, TorqueLimitSaturatesAndTheSessionGoesOn) {
  SafetyConfig safety = deviceSafety();
  safety.joints[2].max_torque_Nm = 1.5;
  SimSessionRig rig(safety);
  rig.robot.injectFault({FaultKind::ExternalTorque, 2, 3.0, 0.2, -2.0});  // the PD would need > 2 N·m
  const SessionSummary summary = rig.runToEnd();
  EXPECT_EQ(summary.status, SessionStatus::Completed);
  const SessionEvent* alarm = rig.findEvent(EventKind::Alarm, "torque-limit: command saturated");
  ASSERT_NE(alarm, nullptr);
  EXPECT_GE(alarm->t_s, 3.0);
  long saturated = 0;
  for (const auto& s : rig.sink.samples) {
    EXPECT_LE(std::fabs(s.u_Nm[2]), 1.5 + 1e-12);
    if (s.safety_flags & bit(SafetyRule::TorqueLimit)) {
      ++saturated;
      EXPECT_DOUBLE_EQ(std::fabs(s.u_Nm[2]), 1.5);
    }
  }
  EXPECT_GT(saturated, 10);
}

TEST(SafetyFaultInjection, ResistanceSeenByTheObserverHoldsThenResumes) {
  SimSessionRig rig(deviceSafety(), true);
  rig.robot.injectFault({FaultKind::ExternalTorque, 1, 3.0, 1.0, -5.0});  // elbow bound 3 N·m
  ASSERT_TRUE(rig.runUntil(4.5));
  EXPECT_EQ(rig.engine->phase(), Phase::Paused);
  const SessionEvent* trip = rig.findEvent(EventKind::SafetyTrip, "interaction-torque: hold");
  ASSERT_NE(trip, nullptr);
  EXPECT_EQ(trip->joint, 1);
  EXPECT_LT(trip->value, -3.0);
  EXPECT_GE(trip->t_s, 3.0);
  EXPECT_LT(trip->t_s, 3.2);
  EXPECT_NE(rig.findEvent(EventKind::Transition, "exercise -> paused: interaction torque: hold"), nullptr);
  const auto& s = rig.sink.samples;
  const std::size_t trip_i = static_cast<std::size_t>(std::lround(trip->t_s * 1000.0));
  EXPECT_NEAR(s[trip_i + 600].qd_rad[1], s.back().qd_rad[1], 1e-12);  // holding after the 0.5 s deceleration
  EXPECT_FALSE(allBrakes(rig.robot.lastCommand()));                   // held by the motors, not the brakes
  rig.engine->post(SessionCommand::Resume);
  const SessionSummary summary = rig.runToEnd();
  EXPECT_EQ(summary.status, SessionStatus::Completed);
  EXPECT_NE(rig.findEvent(EventKind::Transition, "paused -> exercise: resume"), nullptr);
}

TEST(SafetyFaultInjection, ResistanceWithReverseMovesBackAlongThePath) {
  SafetyConfig safety = deviceSafety();
  safety.interaction_response = InteractionResponse::Reverse;
  safety.reverse_s = 1.0;
  SimSessionRig rig(safety, true);
  rig.robot.injectFault({FaultKind::ExternalTorque, 1, 2.5, 0.5, -5.0});
  ASSERT_TRUE(rig.runUntil(5.0));
  EXPECT_EQ(rig.engine->phase(), Phase::Paused);
  const SessionEvent* trip = rig.findEvent(EventKind::SafetyTrip, "interaction-torque: hold");
  ASSERT_NE(trip, nullptr);
  // The held reference is the path 1 s back from where it stopped (t_ref = t - 20 ms of pre-checks).
  const Vec3 expected = rig.trajectory.sample(trip->t_s - 0.02 - 1.0).q_rad;
  for (int j = 0; j < kJoints; ++j) EXPECT_NEAR(rig.sink.samples.back().qd_rad[j], expected[j], 1e-3) << j;
  EXPECT_NE(rig.findEvent(EventKind::Transition, "exercise -> paused: interaction torque: move back"), nullptr);
}

TEST(SafetyFaultInjection, StalledReadTripsTheDeadlineWatchdog) {
  SafetyConfig safety = deviceSafety();
  safety.max_lateness_s = 0.02;
  safety.max_consecutive_overruns = 100000;
  EngineConfig config;
  config.clock = ClockMode::WallClock;
  SimSessionRig rig(safety, false, config);
  rig.robot.injectFault({FaultKind::Stall, 0, 0.3, kInf, 0.06});  // one read blocks 60 ms
  rig.recorder->start();
  rig.engine->start(false);  // the rig already posted Start
  const SessionSummary summary = rig.engine->join();
  rig.recorder->finish(summary);
  EXPECT_EQ(summary.status, SessionStatus::Faulted);
  const SessionEvent* trip = rig.findEvent(EventKind::SafetyTrip, "deadline-watchdog");
  ASSERT_NE(trip, nullptr);
  EXPECT_GT(trip->value, 0.02);
  EXPECT_EQ(rig.sink.samples.back().phase, Phase::Faulted);
  EXPECT_TRUE(allBrakes(rig.robot.lastCommand()));
  EXPECT_EQ(rig.robot.lastCommand().torque_Nm, Vec3::Zero());
}

}  // namespace
}  // namespace ulel::hardware::testing
