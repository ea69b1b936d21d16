// Every event a session emits carries a stable code, and every code has a
// distinct, stable key.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "session_rig.hpp"

namespace ulel::session::testing {
namespace {

TEST(SessionEventCodes, EveryCodeHasADistinctDottedKey) {
  std::set<std::string> keys;
  const auto last = static_cast<std::uint16_t>(EventCode::BrakeNotEngaged);
  for (std::uint16_t i = 1; i <= last; ++i) {
    const std::string key = toString(static_cast<EventCode>(i));
    EXPECT_FALSE(key.empty()) << i;
    EXPECT_NE(key, "unknown") << i;
    EXPECT_TRUE(keys.insert(key).second) << key;
  }
  EXPECT_STREQ(toString(EventCode::None), "");
  EXPECT_STREQ(toString(EventCode::SpasmTrip), "spasm.trip");
  EXPECT_STREQ(toString(EventCode::Transition), "transition");
}

TEST(SessionEventCodes, EveryEventKindHasOneStableNameThatParsesBack) {
  // The database stores these words (events.kind); telemetry and the JSON report print them.
  std::set<std::string> names;
  for (const EventKind k :
       {EventKind::Transition, EventKind::SafetyTrip, EventKind::Alarm, EventKind::Command, EventKind::Info}) {
    const std::string name = toString(k);
    EXPECT_TRUE(names.insert(name).second) << name;
    EXPECT_EQ(eventKindFromString(name), k) << name;
  }
  EXPECT_STREQ(toString(EventKind::SafetyTrip), "safety_trip");
  EXPECT_EQ(eventKindFromString("safety-trip"), std::nullopt);
}

TEST(SessionEventCodes, EveryEventOfASessionCarriesItsCodeAndParameters) {
  SessionRig rig;
  ASSERT_TRUE(rig.runUntil(2.0));
  rig.engine->post(SessionCommand::Pause);
  ASSERT_TRUE(rig.runUntil(3.0));
  rig.engine->post(SessionCommand::Resume);
  rig.engine->post(SessionCommand::Start);  // refused: already started
  ASSERT_TRUE(rig.runUntil(4.0));
  rig.engine->post(SessionCommand::Stop);
  rig.runToEnd();
  ASSERT_FALSE(rig.sink.events.empty());
  int transitions = 0;
  for (const SessionEvent& e : rig.sink.events) {
    EXPECT_NE(e.code, EventCode::None) << e.message.data();
    if (e.code == EventCode::Transition) {
      ++transitions;
      const std::string expected = std::string(toString(e.from)) + " -> " + toString(e.to) + ":";
      EXPECT_EQ(std::string(e.message.data()).rfind(expected, 0), 0u) << e.message.data();
    }
    if (e.code == EventCode::CommandAccepted) {
      EXPECT_EQ(std::string(e.message.data()), std::string("command: ") + toString(e.command));
    }
  }
  EXPECT_GE(transitions, 6);  // idle->pre-checks->ramp-in->exercise->paused->exercise->stopping->stopped
  const SessionEvent* refused = rig.findEvent(EventKind::Command, "command refused: start");
  ASSERT_NE(refused, nullptr);
  EXPECT_EQ(refused->refusal, CommandRefusal::AlreadyStarted);
}

}  // namespace
}  // namespace ulel::session::testing
