// The RT thread's own check of a command (the phase may have changed since
// request()), and the count of events a full event ring had to drop.
#include <gtest/gtest.h>

#include "session_rig.hpp"

namespace ulel::session::testing {
namespace {

TEST(SessionCommandRefusal, TheRtThreadRefusesACommandThatNoLongerAppliesWithAnEvent) {
  SessionRig rig;
  ASSERT_TRUE(rig.runUntil(2.0));
  ASSERT_EQ(rig.engine->phase(), Phase::Exercise);
  // Both pass request()'s check against Exercise; the second reaches the RT thread when Paused.
  ASSERT_EQ(rig.engine->request(SessionCommand::Pause), CommandRefusal::None);
  ASSERT_EQ(rig.engine->request(SessionCommand::Pause), CommandRefusal::None);
  ASSERT_TRUE(rig.runUntil(2.5));
  EXPECT_EQ(rig.engine->phase(), Phase::Paused);
  const SessionEvent* refused = rig.findEvent(EventKind::Command, "command refused: pause");
  ASSERT_NE(refused, nullptr);
  EXPECT_EQ(refused->code, EventCode::CommandRefused);
  EXPECT_EQ(refused->command, SessionCommand::Pause);
  EXPECT_EQ(refused->refusal, CommandRefusal::AlreadyPaused);
  EXPECT_STREQ(refused->message.data(), "command refused: pause (command.already_paused)");
  int pause_transitions = 0;
  for (const SessionEvent& e : rig.sink.events) pause_transitions += e.to == Phase::Paused ? 1 : 0;
  EXPECT_EQ(pause_transitions, 1);
  // A stale Resume after a Stop: refused while stopping, the session still ends Stopped.
  rig.engine->post(SessionCommand::Stop);
  rig.engine->post(SessionCommand::Resume);
  const SessionSummary summary = rig.runToEnd();
  EXPECT_EQ(summary.status, SessionStatus::Stopped);
  const SessionEvent* resume = rig.findEvent(EventKind::Command, "command refused: resume");
  ASSERT_NE(resume, nullptr);
  EXPECT_EQ(resume->refusal, CommandRefusal::AlreadyStopping);
}

TEST(SessionCommandRefusal, AnEmergencyStopAfterTheEndIsRefusedAndChangesNothing) {
  SessionRig rig;
  rig.engine->post(SessionCommand::EmergencyStop);
  ASSERT_FALSE(rig.runUntil(0.01));
  EXPECT_EQ(rig.engine->phase(), Phase::Stopped);
  EXPECT_EQ(rig.engine->request(SessionCommand::EmergencyStop), CommandRefusal::SessionEnded);
}

TEST(SessionDroppedEvents, AFullEventRingCountsEveryDroppedEventInTheSummary) {
  FakeBackend backend(kStartPose);
  TestPdController controller;
  CosineExercise trajectory{kStartPose, Vec3(0.2, 0.3, 0.2), 4.0, 2};
  SessionEngine engine(backend, controller, nullptr, cosinePlan(trajectory),
                       SafetyConfig::fromDevice(model::defaultDeviceConfig()), EngineConfig{});
  engine.prepare();  // no Start, and nobody drains the event ring
  constexpr int kCycles = 20;
  constexpr int kPerCycle = 16;  // the mailbox's capacity
  for (int i = 0; i < kCycles; ++i) {
    for (int k = 0; k < kPerCycle; ++k) ASSERT_TRUE(engine.post(SessionCommand::Pause));
    ASSERT_TRUE(engine.stepCycle());  // each Pause in Idle: one command.refused event
  }
  engine.post(SessionCommand::Stop);  // two more: command.accepted, idle -> stopped
  EXPECT_FALSE(engine.stepCycle());
  const SessionSummary summary = engine.finish();
  const std::uint64_t emitted = kCycles * kPerCycle + 2;
  EXPECT_EQ(summary.timing.dropped_events, emitted - EventRing::capacity());
  // What the ring kept is the oldest events: the first refusals.
  SessionEvent e;
  std::uint64_t kept = 0;
  while (engine.events().tryPop(e)) {
    EXPECT_EQ(e.code, EventCode::CommandRefused);
    ++kept;
  }
  EXPECT_EQ(kept, EventRing::capacity());
}

}  // namespace
}  // namespace ulel::session::testing
