// Real SQLite storage faults under a running session (engine + recorder +
// SqliteSessionSink on the recorder's own connection): a write lock another
// connection holds for 8 s, and a full disk (SQLITE_FULL through
// PRAGMA max_page_count on the recorder's connection). Within the bound
// nothing is lost; past it the robot stops under control and the session is
// stored as faulted, with the reason, once the database accepts writes again.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <thread>

#include "../core/session_rig.hpp"
#include "database_fixtures.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/sample_reader.hpp"
#include "ulel/database/session_lease.hpp"
#include "ulel/database/sqlite_session_sink.hpp"
#include "ulel/database/statement.hpp"

namespace ulel::database {
namespace {

using session::SessionSummary;
using testing::TempDir;
namespace st = session::testing;

DatabaseOptions recorderOptions() {
  DatabaseOptions o;
  o.busy_timeout = std::chrono::milliseconds(100);  // as the CLI's recorder connection
  o.mark_running_sessions_interrupted = false;
  o.synchronous = Synchronous::Normal;
  return o;
}

/// The core rig's session (cosine exercise) recorded losslessly into a file database.
struct StoredSession {
  explicit StoredSession(const std::string& path, const session::RecorderConfig& rc = {}, session::EngineConfig ec = {})
      : cli(path), trajectory(st::kStartPose, Vec3(0.2, 0.3, 0.2), 4.0, 2) {
    const auto patient = testing::populate(cli);
    lease = SessionRepository(cli).createOwned(testing::exampleSession(patient, 1000.0));
    recorder_db = std::make_unique<Database>(path, recorderOptions());
    sink = std::make_unique<SqliteSessionSink>(*recorder_db, lease.sessionId());
    engine =
        std::make_unique<session::SessionEngine>(backend, controller, nullptr, st::cosinePlan(trajectory),
                                                 session::SafetyConfig::fromDevice(model::defaultDeviceConfig()), ec);
    recorder = std::make_unique<session::Recorder>(*engine, *sink, rc);
  }
  [[nodiscard]] std::int64_t id() const { return lease.sessionId(); }
  bool hasEvent(const std::string& text) {
    for (const auto& e : SessionRepository(cli).events(id()))
      if (e.message.find(text) != std::string::npos) return true;
    return false;
  }

  Database cli;
  SessionLease lease;
  std::unique_ptr<Database> recorder_db;
  std::unique_ptr<SqliteSessionSink> sink;
  st::FakeBackend backend;
  st::TestPdController controller;
  st::CosineExercise trajectory;
  std::unique_ptr<session::SessionEngine> engine;
  std::unique_ptr<session::Recorder> recorder;
};

void expectEverySampleStored(Database& db, std::int64_t id, std::uint64_t cycles) {
  const auto samples = readSessionSamples(db, id);
  ASSERT_EQ(samples.size(), cycles);
  for (std::uint64_t i = 0; i < cycles; ++i) ASSERT_EQ(samples[i].cycle, i);
}

// The engine runs in lockstep on its own thread with the recorder on another, while a
// third connection holds the write lock (BEGIN IMMEDIATE) for 8 s of wall time.
TEST(SlowStorageFault, WriteLockHeldEightSecondsByAnotherConnectionLosesNothing) {
  TempDir dir;
  const std::string path = dir.file("locked.db");
  StoredSession s(path);
  Database locker(path, recorderOptions());
  locker.execute("BEGIN IMMEDIATE");
  const auto locked_at = std::chrono::steady_clock::now();
  s.recorder->start();
  s.engine->start();
  std::this_thread::sleep_for(std::chrono::seconds(8));
  EXPECT_TRUE(s.engine->running()) << "the lockstep engine must wait for storage, not run ahead";
  EXPECT_TRUE(s.recorder->storageFaulted());
  locker.execute("COMMIT");
  const SessionSummary summary = s.engine->join();
  s.recorder->finish(summary);
  EXPECT_GE(std::chrono::steady_clock::now() - locked_at, std::chrono::seconds(8));

  EXPECT_EQ(summary.status, session::SessionStatus::Completed);
  EXPECT_GT(s.recorder->failedCommits(), 5u);
  EXPECT_FALSE(s.recorder->recordingFaulted());
  const SessionRecord r = SessionRepository(s.cli).get(s.id());
  EXPECT_EQ(r.status, session::SessionStatus::Completed);
  EXPECT_EQ(r.samples_stored, static_cast<std::int64_t>(summary.samples));
  EXPECT_EQ(summary.timing.dropped_samples, 0u);
  expectEverySampleStored(s.cli, s.id(), summary.samples);
  EXPECT_TRUE(s.hasEvent("storage: commit failed, retrying"));
  EXPECT_TRUE(s.hasEvent("database is locked"));
  EXPECT_TRUE(s.hasEvent("storage: commits accepted again after"));
}

/// SQLITE_FULL from SQLite itself: the recorder's connection may not grow the file.
void fillDisk(Database& db) {
  Statement q(db, "PRAGMA page_count");
  ASSERT_TRUE(q.step());
  db.execute("PRAGMA max_page_count = " + std::to_string(q.columnInt64(0)));
}
void freeDisk(Database& db) { db.execute("PRAGMA max_page_count = 1073741823"); }

/// Fills the disk when the session reaches t_full_s; frees it after `failures` failed commits.
class DiskFillingSink final : public session::SessionSink {
 public:
  DiskFillingSink(SqliteSessionSink& inner, Database& db, double t_full_s, int failures)
      : inner_(inner), db_(db), t_full_s_(t_full_s), failures_(failures) {}
  void writeSamples(const session::TelemetrySample* s, std::size_t n) override {
    if (!full_ && s[n - 1].t_s >= t_full_s_) {
      fillDisk(db_);
      full_ = true;
    }
    inner_.writeSamples(s, n);
  }
  void writeEvent(const session::SessionEvent& e) override { inner_.writeEvent(e); }
  void commit() override {
    try {
      inner_.commit();
    } catch (const DatabaseError& e) {
      EXPECT_EQ(e.sqliteCode() & 0xff, 13) << "SQLITE_FULL expected: " << e.what();
      if (++failed == failures_) freeDisk(db_);
      throw;
    }
  }
  void finish(const SessionSummary& summary) override { inner_.finish(summary); }
  int failed = 0;

 private:
  SqliteSessionSink& inner_;
  Database& db_;
  double t_full_s_;
  int failures_;
  bool full_ = false;
};

TEST(StorageFault, DiskFullThatClearsWithinTheBoundLosesNothing) {
  TempDir dir;
  const std::string path = dir.file("full.db");
  StoredSession s(path);
  DiskFillingSink filling(*s.sink, *s.recorder_db, 2.0, 5);
  session::Recorder recorder(*s.engine, filling);
  const SessionSummary summary = s.engine->runLockstep(&recorder);
  recorder.finish(summary);
  EXPECT_EQ(filling.failed, 5);
  EXPECT_EQ(summary.status, session::SessionStatus::Completed);
  EXPECT_EQ(SessionRepository(s.cli).get(s.id()).status, session::SessionStatus::Completed);
  expectEverySampleStored(s.cli, s.id(), summary.samples);
  EXPECT_TRUE(s.hasEvent("database or disk is full"));
  EXPECT_TRUE(s.hasEvent("storage: commits accepted again after"));
}

TEST(StorageFault, DiskFullPastTheBoundStopsTheRobotAndIsStoredFaultedOnceThereIsRoom) {
  TempDir dir;
  const std::string path = dir.file("full.db");
  session::RecorderConfig rc;
  rc.fault_stop_after_s = 0.5;
  rc.retry_max_s = 0.05;
  StoredSession s(path, rc);
  DiskFillingSink filling(*s.sink, *s.recorder_db, 2.0, 1000000);  // never frees by itself
  session::Recorder recorder(*s.engine, filling, rc);
  const SessionSummary summary = s.engine->runLockstep(&recorder);
  EXPECT_TRUE(recorder.recordingFaulted());
  EXPECT_EQ(summary.status, session::SessionStatus::Faulted);
  EXPECT_LT((s.backend.trueQ() - st::kStartPose).cwiseAbs().maxCoeff(), 0.02) << "not at the rest pose";
  EXPECT_TRUE(st::brakesEngaged(s.engine->lastCommand()));
  // The row still says running (nothing could be written), and the lease keeps it so.
  EXPECT_EQ(SessionRepository(s.cli).get(s.id()).status, session::SessionStatus::Running);
  EXPECT_TRUE(Database(path).interruptedOnOpen().empty());

  freeDisk(*s.recorder_db);  // the therapist makes room; the recorder stores everything
  recorder.finish(summary);
  const SessionRecord r = SessionRepository(s.cli).get(s.id());
  EXPECT_EQ(r.status, session::SessionStatus::Faulted);
  expectEverySampleStored(s.cli, s.id(), summary.samples);
  EXPECT_TRUE(s.hasEvent("recording fault, controlled stop: storage fault for"));
  EXPECT_TRUE(s.hasEvent("database or disk is full"));
  EXPECT_TRUE(s.hasEvent("-> stopping: recording fault: ramp-out to the rest pose"));
  EXPECT_TRUE(s.hasEvent("stopping -> faulted: recording fault: stopped at the rest pose"));
}

}  // namespace
}  // namespace ulel::database
