// Stable event codes and their parameters are stored with each session event and
// read back; rows stored before (no code) read back with empty codes and their
// message; the dropped-event count is stored with the timing.
#include <gtest/gtest.h>

#include <cstring>

#include "database_fixtures.hpp"
#include "ulel/database/sqlite_session_sink.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/session/event_ring.hpp"

namespace ulel::database {
namespace {

using session::EventCode;
using session::EventKind;

TEST(EventCodes, ASpasmTripATransitionAndARefusalRoundTripWithTheirParameters) {
  Database db(":memory:");
  const auto patient = testing::populate(db);
  SessionRepository sessions(db);
  const auto id = sessions.create(testing::exampleSession(patient));
  SqliteSessionSink sink(db, id);

  session::SessionEvent spasm = session::makeEvent(2.5, EventKind::SafetyTrip, EventCode::SpasmTrip, "spasm 1 of 3");
  spasm.joint = 1;
  spasm.value = 4.25;  // filtered residual, N·m
  spasm.limit = 3.0;   // threshold, N·m
  session::SessionEvent tr =
      session::makeEvent(2.5, EventKind::Transition, EventCode::Transition, "exercise -> paused: spasm");
  tr.from = session::Phase::Exercise;
  tr.to = session::Phase::Paused;
  session::SessionEvent refused =
      session::makeEvent(3.0, EventKind::Command, EventCode::CommandRefused, "command refused: resume");
  refused.command = session::SessionCommand::Resume;
  refused.refusal = session::CommandRefusal::AlreadyStopping;
  sink.writeEvent(spasm);
  sink.writeEvent(tr);
  sink.writeEvent(refused);
  sink.commit();
  session::SessionSummary summary;
  summary.status = session::SessionStatus::Stopped;
  summary.timing.dropped_events = 7;
  sink.finish(summary);

  const auto events = sessions.events(id);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].code, "spasm.trip");
  EXPECT_EQ(events[0].joint, 1);
  EXPECT_EQ(events[0].value, 4.25);
  EXPECT_EQ(events[0].limit, 3.0);
  EXPECT_EQ(events[0].from_phase, "");  // unused parameters are not stored
  EXPECT_EQ(events[0].command, "");
  EXPECT_EQ(events[1].code, "transition");
  EXPECT_EQ(events[1].from_phase, "exercise");
  EXPECT_EQ(events[1].to_phase, "paused");
  EXPECT_EQ(events[2].code, "command.refused");
  EXPECT_EQ(events[2].command, "resume");
  EXPECT_EQ(events[2].refusal, "command.already_stopping");
  EXPECT_EQ(events[2].message, "command refused: resume");
  const auto timing = sessions.timing(id);
  ASSERT_TRUE(timing.has_value());
  EXPECT_EQ(timing->dropped_events, 7u);
}

TEST(EventCodes, RowsStoredWithoutACodeReadBackWithTheirMessageOnly) {
  Database db(":memory:");
  const auto patient = testing::populate(db);
  SessionRepository sessions(db);
  const auto id = sessions.create(testing::exampleSession(patient));
  {
    Statement q(db,
                "INSERT INTO session_events (session_id, t_s, kind, joint, value, limit_value, message) "
                "VALUES (?1, 1.0, 'safety_trip', 2, 1.5, 1.2, 'range-of-motion: safe-stop')");
    q.bindInt64(1, id).run();
  }
  const auto events = sessions.events(id);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].code, "");
  EXPECT_EQ(events[0].message, "range-of-motion: safe-stop");
  EXPECT_EQ(events[0].joint, 2);
}

}  // namespace
}  // namespace ulel::database
