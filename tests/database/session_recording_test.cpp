// The SQLite session sink: decimation, lossless mode, exact round trip, events,
// the summary, and interrupted sessions on reopen.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <optional>

#include "database_fixtures.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/sample_reader.hpp"
#include "ulel/database/sqlite_session_sink.hpp"
#include "ulel/database/statement.hpp"

namespace ulel::database {
namespace {

using session::TelemetrySample;
using testing::TempDir;

/// Writes cycles [begin, end) in batches of `batch`, committing every `commit_every` cycles.
void record(SqliteSessionSink& sink, std::uint64_t begin, std::uint64_t end, std::size_t batch = 37,
            std::uint64_t commit_every = 200) {
  std::vector<TelemetrySample> buf;
  std::uint64_t since_commit = 0;
  for (std::uint64_t k = begin; k < end;) {
    buf.clear();
    for (std::size_t i = 0; i < batch && k < end; ++i, ++k) buf.push_back(testing::signalSample(k));
    sink.writeSamples(buf.data(), buf.size());
    since_commit += buf.size();
    if (since_commit >= commit_every) {
      sink.commit();
      since_commit = 0;
    }
  }
  sink.commit();
}

double asFloat(double v) { return static_cast<double>(static_cast<float>(v)); }

void expectSampleEquals(const RecordedSample& got, const TelemetrySample& want, bool exact) {
  EXPECT_EQ(got.cycle, want.cycle);
  EXPECT_NEAR(got.t_s, want.t_s, 1e-12);
  EXPECT_EQ(got.phase, want.phase);
  EXPECT_EQ(got.safety_flags, want.safety_flags);
  for (std::size_t j = 0; j < 3; ++j) {
    // Bitwise equal to the stored representation (float64 itself, or the float32 rounding of it).
    EXPECT_EQ(got.q_rad[j], exact ? want.q_rad[j] : asFloat(want.q_rad[j])) << "cycle " << want.cycle;
    EXPECT_EQ(got.qd_rad[j], exact ? want.qd_rad[j] : asFloat(want.qd_rad[j]));
    EXPECT_EQ(got.u_Nm[j], exact ? want.u_Nm[j] : asFloat(want.u_Nm[j]));
    EXPECT_EQ(got.tau_h_hat_Nm[j], exact ? want.tau_h_hat_Nm[j] : asFloat(want.tau_h_hat_Nm[j]));
  }
}

TEST(SessionRecording, DecimationAt100HzKeepsEveryTenthSample) {
  Database db(":memory:");
  const auto patient = testing::populate(db);
  const auto id = SessionRepository(db).create(testing::exampleSession(patient, 100.0));
  SqliteSessionSink sink(db, id);
  EXPECT_EQ(sink.cycleStride(), 10U);
  record(sink, 0, 2005);
  const auto samples = readSessionSamples(db, id);
  ASSERT_EQ(samples.size(), 201U);  // cycles 0, 10, ..., 2000
  for (std::size_t i = 0; i < samples.size(); ++i) {
    expectSampleEquals(samples[i], testing::signalSample(10 * i), false);
  }
  EXPECT_EQ(countSessionSamples(db, id), 201);
  EXPECT_EQ(SessionRepository(db).get(id).samples_stored, 201);
  EXPECT_EQ(sink.committedSamples(), 201U);
}

TEST(SessionRecording, LosslessFloat64KeepsAllSamplesBitExact) {
  Database db(":memory:");
  const auto patient = testing::populate(db);
  const auto id = SessionRepository(db).create(testing::exampleSession(patient, 1000.0, SampleEncoding::Float64));
  SqliteSessionSink sink(db, id, 250);
  record(sink, 0, 3000, 64, 200);
  const auto samples = readSessionSamples(db, id);
  ASSERT_EQ(samples.size(), 3000U);
  for (std::size_t i = 0; i < samples.size(); ++i) expectSampleEquals(samples[i], testing::signalSample(i), true);
  // No chunk longer than the requested maximum.
  Statement q(db, "SELECT MAX(sample_count) FROM session_samples WHERE session_id = ?1");
  ASSERT_TRUE(q.bindInt64(1, id).step());
  EXPECT_LE(q.columnInt64(0), 250);
}

TEST(SessionRecording, LosslessFloat32UsesFortyEightBytesPerSample) {
  Database db(":memory:");
  const auto patient = testing::populate(db);
  const auto id = SessionRepository(db).create(testing::exampleSession(patient, 1000.0, SampleEncoding::Float32));
  SqliteSessionSink sink(db, id);
  record(sink, 0, 1000);
  Statement q(db, "SELECT SUM(length(channels)), SUM(sample_count) FROM session_samples WHERE session_id = ?1");
  ASSERT_TRUE(q.bindInt64(1, id).step());
  EXPECT_EQ(q.columnInt64(0), 48 * 1000);
  EXPECT_EQ(q.columnInt64(1), 1000);
  const auto samples = readSessionSamples(db, id);
  ASSERT_EQ(samples.size(), 1000U);
  for (std::size_t i = 0; i < samples.size(); ++i) expectSampleEquals(samples[i], testing::signalSample(i), false);
}

TEST(SessionRecording, GapInCyclesStartsANewChunkAndReadsBackInOrder) {
  Database db(":memory:");
  const auto patient = testing::populate(db);
  const auto id = SessionRepository(db).create(testing::exampleSession(patient, 1000.0, SampleEncoding::Float64));
  SqliteSessionSink sink(db, id);
  std::vector<TelemetrySample> batch;
  for (std::uint64_t k = 0; k < 100; ++k) batch.push_back(testing::signalSample(k));
  for (std::uint64_t k = 150; k < 200; ++k) batch.push_back(testing::signalSample(k));  // 50 dropped cycles
  sink.writeSamples(batch.data(), batch.size());
  sink.commit();
  const auto samples = readSessionSamples(db, id);
  ASSERT_EQ(samples.size(), 150U);
  EXPECT_EQ(samples[99].cycle, 99U);
  EXPECT_EQ(samples[100].cycle, 150U);
  expectSampleEquals(samples[100], testing::signalSample(150), true);
  Statement q(db, "SELECT COUNT(*) FROM session_samples WHERE session_id = ?1");
  ASSERT_TRUE(q.bindInt64(1, id).step());
  EXPECT_EQ(q.columnInt64(0), 2);
  // Time window read.
  const auto window = readSessionSamples(db, id, 0.0505, 0.1595);
  ASSERT_EQ(window.size(), 49U + 10U);  // cycles 51..99 and 150..159
  EXPECT_EQ(window.front().cycle, 51U);
  EXPECT_EQ(window.back().cycle, 159U);
  // Cycles must increase.
  const TelemetrySample back = testing::signalSample(120);
  EXPECT_THROW(sink.writeSamples(&back, 1), ValidationError);
}

TEST(SessionRecording, NothingIsStoredBeforeCommit) {
  TempDir dir;
  const std::string path = dir.file("s.db");
  Database db(path);
  const auto patient = testing::populate(db);
  const auto id = SessionRepository(db).create(testing::exampleSession(patient, 1000.0));
  SqliteSessionSink sink(db, id);
  record(sink, 0, 400);
  const TelemetrySample extra = testing::signalSample(400);
  sink.writeSamples(&extra, 1);
  DatabaseOptions reader_options;
  reader_options.mark_running_sessions_interrupted = false;
  Database reader(path, reader_options);
  EXPECT_EQ(countSessionSamples(reader, id), 400);
  EXPECT_EQ(sink.pendingSamples(), 1U);
}

TEST(SessionRecording, EventsAndSummaryAreStored) {
  Database db(":memory:");
  const auto patient = testing::populate(db);
  SessionRepository sessions(db);
  const auto id = sessions.create(testing::exampleSession(patient));
  SqliteSessionSink sink(db, id);
  session::SessionEvent trip;
  trip.t_s = 1.25;
  trip.kind = session::EventKind::SafetyTrip;
  trip.joint = 1;
  trip.value = 2.31;
  trip.limit = 2.27;
  const char* text = "elbow position 2.31 rad beyond limit 2.27 rad";
  std::memcpy(trip.message.data(), text, std::strlen(text) + 1);
  session::SessionEvent transition;
  transition.t_s = 0.5;
  transition.kind = session::EventKind::Transition;
  std::memcpy(transition.message.data(), "ramp-in -> exercise", 20);
  sink.writeEvent(trip);
  sink.writeEvent(transition);
  record(sink, 0, 1500);

  session::SessionSummary summary;
  summary.status = session::SessionStatus::Faulted;
  summary.duration_s = 1.5;
  summary.rte_percent = Vec3(12.5, 8.25, 30.0);
  summary.mcv_Nm = Vec3(0.4, 0.3, 0.05);
  summary.tau_h_rms_Nm = Vec3(1.1, 0.9, 0.2);
  summary.tau_h_peak_Nm = Vec3(3.0, 2.5, 0.6);
  summary.samples = 1500;
  summary.timing.latency_p99_us = 42.0;
  summary.timing.cycles = 1500;
  summary.timing.overruns = 3;
  summary.timing.dropped_samples = 0;
  summary.timing.memory_locked = true;
  sessions.setPassiveProperties(id, 2, 0.75, 0.02);  // identification may run before the summary
  sink.finish(summary);
  EXPECT_THROW(sink.writeEvent(trip), ValidationError);

  const SessionRecord r = sessions.get(id);
  EXPECT_EQ(r.status, session::SessionStatus::Faulted);
  EXPECT_EQ(r.duration_s, 1.5);
  EXPECT_TRUE(r.ended_at.has_value());
  EXPECT_EQ(r.samples_produced, 1500);
  EXPECT_EQ(r.samples_stored, 150);
  EXPECT_EQ(r.protocol_name, "Elbow flexion");
  EXPECT_EQ(r.controller, "computed-torque");
  EXPECT_EQ(r.device_config_json, R"({"name":"ulel"})");
  EXPECT_EQ(r.joints[0].rte_percent, 12.5);
  EXPECT_EQ(r.joints[1].mcv_Nm, 0.3);
  EXPECT_EQ(r.joints[2].tau_h_peak_Nm, 0.6);
  EXPECT_EQ(r.joints[1].tau_h_rms_Nm, 0.9);
  EXPECT_EQ(r.joints[2].stiffness_Nm_per_rad, 0.75);  // kept by finish()
  EXPECT_EQ(r.joints[2].viscosity_Nms_per_rad, 0.02);
  EXPECT_FALSE(r.joints[0].stiffness_Nm_per_rad.has_value());

  const auto events = sessions.events(id);
  ASSERT_EQ(events.size(), 2U);
  EXPECT_EQ(events[0].kind, session::EventKind::Transition);  // ordered by time
  EXPECT_EQ(events[0].joint, -1);
  EXPECT_EQ(events[0].message, "ramp-in -> exercise");
  EXPECT_EQ(events[1].kind, session::EventKind::SafetyTrip);
  EXPECT_EQ(events[1].joint, 1);
  EXPECT_EQ(events[1].value, 2.31);
  EXPECT_EQ(events[1].limit, 2.27);
  EXPECT_EQ(events[1].message, text);

  const auto timing = sessions.timing(id);
  ASSERT_TRUE(timing.has_value());
  EXPECT_EQ(timing->latency_p99_us, 42.0);
  EXPECT_EQ(timing->overruns, 3U);
  EXPECT_TRUE(timing->memory_locked);
  EXPECT_FALSE(timing->realtime_scheduling);
}

TEST(SessionRecording, BadSessionInputRefused) {
  Database db(":memory:");
  const auto patient = testing::populate(db);
  SessionRepository sessions(db);
  NewSession s = testing::exampleSession(patient, 300.0);  // does not divide 1 kHz
  EXPECT_THROW(sessions.create(s), ValidationError);
  s = testing::exampleSession(patient);
  s.protocol_id = "nope";
  EXPECT_THROW(sessions.create(s), NotFoundError);
  s = testing::exampleSession(patient);
  s.sample_rate_hz = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(sessions.create(s), ValidationError);
  s = testing::exampleSession(patient);
  s.device_config_json = "{broken";
  EXPECT_THROW(sessions.create(s), ValidationError);
  EXPECT_TRUE(sessions.listByPatient(patient).empty());
  const auto id = sessions.create(testing::exampleSession(patient));
  JointResult bad;
  bad.rte_percent = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(sessions.saveJointResult(id, 0, bad), ValidationError);
  EXPECT_THROW(sessions.saveJointResult(id, 3, JointResult{}), ValidationError);
  EXPECT_THROW(sessions.saveJointResult(999, 0, JointResult{}), ConstraintError);
  EXPECT_FALSE(sessions.get(id).joints[0].rte_percent.has_value());
  SqliteSessionSink sink(db, id);
  session::SessionSummary running;
  running.status = session::SessionStatus::Running;
  EXPECT_THROW(sink.finish(running), ValidationError);
  EXPECT_THROW(SqliteSessionSink(db, 4242), NotFoundError);
}

TEST(SessionRecording, RunningSessionIsMarkedInterruptedOnReopen) {
  TempDir dir;
  const std::string path = dir.file("interrupted.db");
  std::int64_t id = 0, finished_id = 0;
  {
    Database db(path);
    const auto patient = testing::populate(db);
    NewSession s = testing::exampleSession(patient, 1000.0);
    s.started_at = "2026-03-01T10:00:00.000Z";
    id = SessionRepository(db).create(s);
    finished_id = SessionRepository(db).create(testing::exampleSession(patient));
    SqliteSessionSink done(db, finished_id);
    session::SessionSummary summary;
    summary.status = session::SessionStatus::Completed;
    done.finish(summary);
    SqliteSessionSink sink(db, id);
    record(sink, 0, 300);  // last committed sample: cycle 299, t = 0.299 s
  }                        // the recorder goes away without finish()
  Database db(path);
  ASSERT_EQ(db.interruptedOnOpen().size(), 1U);
  EXPECT_EQ(db.interruptedOnOpen()[0], id);
  SessionRepository sessions(db);
  const SessionRecord r = sessions.get(id);
  EXPECT_EQ(r.status, session::SessionStatus::Interrupted);
  ASSERT_TRUE(r.ended_at.has_value());
  EXPECT_EQ(*r.ended_at, "2026-03-01T10:00:00.299Z");
  ASSERT_TRUE(r.duration_s.has_value());
  EXPECT_NEAR(*r.duration_s, 0.299, 1e-12);
  EXPECT_EQ(r.samples_stored, 300);
  const auto events = sessions.events(id);
  ASSERT_EQ(events.size(), 1U);
  EXPECT_EQ(events[0].kind, session::EventKind::Info);
  EXPECT_NE(events[0].message.find("interrupted"), std::string::npos);
  EXPECT_EQ(sessions.get(finished_id).status, session::SessionStatus::Completed);
  EXPECT_THROW(SqliteSessionSink(db, id), ValidationError);  // no longer running
  Database third(path);
  EXPECT_TRUE(third.interruptedOnOpen().empty());
}

}  // namespace
}  // namespace ulel::database
