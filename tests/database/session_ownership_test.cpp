// One database, many connections: a running session owns its row through a
// lease, so other connections (readers and writers) never mark it interrupted
// while it records; once its owner is gone the next open does. One station's
// robot runs one session at a time (the device lock).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "database_fixtures.hpp"
#include "ulel/database/device_lock.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/sample_reader.hpp"
#include "ulel/database/session_lease.hpp"
#include "ulel/database/sqlite_session_sink.hpp"

namespace ulel::database {
namespace {

using session::TelemetrySample;
using testing::TempDir;

void writeAndCommit(SqliteSessionSink& sink, std::uint64_t begin, std::uint64_t end) {
  std::vector<TelemetrySample> batch;
  for (std::uint64_t k = begin; k < end; ++k) batch.push_back(testing::signalSample(k));
  sink.writeSamples(batch.data(), batch.size());
  sink.commit();
}

TEST(SessionOwnership, OtherConnectionsNeverInterruptALiveSession) {
  TempDir dir;
  const std::string path = dir.file("station.db");
  Database cli(path);
  const auto patient = testing::populate(cli);
  SessionLease lease = SessionRepository(cli).createOwned(testing::exampleSession(patient, 1000.0));
  ASSERT_TRUE(lease.held());
  const std::int64_t id = lease.sessionId();
  DatabaseOptions recorder_options;
  recorder_options.mark_running_sessions_interrupted = false;
  Database recorder(path, recorder_options);  // the recorder thread's own connection
  SqliteSessionSink sink(recorder, id);
  writeAndCommit(sink, 0, 500);

  // `ulel report`, `ulel protocol list`, a GUI: each opens (and marks what is ownerless).
  for (int i = 0; i < 3; ++i) {
    Database other(path);
    EXPECT_TRUE(other.interruptedOnOpen().empty());
    EXPECT_EQ(SessionRepository(other).get(id).status, session::SessionStatus::Running);
    PatientRepository(other).add(testing::examplePatient("P-10" + std::to_string(i)));  // a writer too
    writeAndCommit(sink, 500 + 500 * static_cast<std::uint64_t>(i), 1000 + 500 * static_cast<std::uint64_t>(i));
  }
  EXPECT_EQ(countSessionSamples(cli, id), 2000);

  lease.release();  // the owner is gone (as when its process dies) without finishing
  Database next(path);
  ASSERT_EQ(next.interruptedOnOpen().size(), 1U);
  EXPECT_EQ(next.interruptedOnOpen()[0], id);
  EXPECT_EQ(SessionRepository(next).get(id).status, session::SessionStatus::Interrupted);
  EXPECT_EQ(SessionRepository(next).get(id).samples_stored, 2000);
  EXPECT_THROW(writeAndCommit(sink, 2000, 2100), ValidationError);  // the row is no longer 'running'
}

TEST(SessionOwnership, OnlyOwnerlessSessionsAreMarked) {
  TempDir dir;
  const std::string path = dir.file("mixed.db");
  Database db(path);
  const auto patient = testing::populate(db);
  SessionRepository sessions(db);
  const SessionLease alive = sessions.createOwned(testing::exampleSession(patient));
  const std::int64_t ownerless = sessions.create(testing::exampleSession(patient));  // no lease at all
  std::int64_t abandoned = 0;
  {
    const SessionLease gone = sessions.createOwned(testing::exampleSession(patient));
    abandoned = gone.sessionId();
  }
  Database other(path);
  std::vector<std::int64_t> marked = other.interruptedOnOpen();
  std::sort(marked.begin(), marked.end());
  EXPECT_EQ(marked, (std::vector<std::int64_t>{ownerless, abandoned}));
  EXPECT_EQ(SessionRepository(other).get(alive.sessionId()).status, session::SessionStatus::Running);
  EXPECT_TRUE(SessionLease::isHeld(path, alive.sessionId()));
  EXPECT_FALSE(SessionLease::isHeld(path, abandoned));
}

TEST(SessionOwnership, ALeaseHasOneOwner) {
  TempDir dir;
  const std::string path = dir.file("lease.db");
  const SessionLease first = SessionLease::acquire(path, 7);
  EXPECT_TRUE(std::filesystem::exists(sessionLockPath(path)));
  EXPECT_THROW((void)SessionLease::acquire(path, 7), DatabaseError);
  const SessionLease other = SessionLease::acquire(path, 8);  // one byte per session
  EXPECT_TRUE(other.held());
  EXPECT_FALSE(SessionLease::isHeld(dir.file("never-used.db"), 7));  // no lock file: nobody
  EXPECT_THROW((void)SessionLease::acquire(path, 0), ValidationError);
  const SessionLease memory = SessionLease::acquire(":memory:", 7);  // private database: nothing to lock
  EXPECT_FALSE(memory.held());
}

TEST(SessionOwnership, LockFileThatCannotBeCreatedIsAClearErrorAndNoRowIsLeft) {
  TempDir dir;
  const std::string path = dir.file("ro.db");
  Database db(path);
  const auto patient = testing::populate(db);
  // A directory where the lock file should be: open() fails like an unwritable directory.
  std::filesystem::create_directory(sessionLockPath(path));
  try {
    (void)SessionRepository(db).createOwned(testing::exampleSession(patient));
    FAIL() << "expected DatabaseError";
  } catch (const DatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find("session lock file"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(SessionRepository(db).listByPatient(patient).empty());
}

TEST(DeviceLock, SecondSessionOnTheSameRobotIsRefusedNamingTheFirst) {
  TempDir dir;
  const std::string path = dir.file("station.db");
  DeviceLock first = DeviceLock::acquire(path, "sim", "sim", "patient P-001, protocol elbow");
  first.describe("patient P-001, protocol elbow, session 12");
  try {
    (void)DeviceLock::acquire(path, "sim", "sim", "patient P-002");
    FAIL() << "expected DeviceBusyError";
  } catch (const DeviceBusyError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("already driven by another session"), std::string::npos) << m;
    EXPECT_NE(m.find("session 12"), std::string::npos) << m;
    EXPECT_NE(m.find("pid " + std::to_string(::getpid())), std::string::npos) << m;
  }
  // Another robot of the station, or another station (database), is free.
  EXPECT_TRUE(DeviceLock::acquire(path, "socketcan", "can0", "x").held());
  EXPECT_TRUE(DeviceLock::acquire(dir.file("other.db"), "sim", "sim", "x").held());
  first.release();
  const DeviceLock again = DeviceLock::acquire(path, "sim", "sim", "patient P-002");
  EXPECT_TRUE(again.held());
  EXPECT_EQ(deviceLockPath(path, "a/b", "c d"), canonicalDatabasePath(path) + "-device-a_b-c_d.lock");
  // Another name for the same file finds the same lock.
  { Database create(path); }
  std::filesystem::create_symlink(path, dir.file("alias.db"));
  EXPECT_THROW((void)DeviceLock::acquire(dir.file("alias.db"), "sim", "sim", "via a symlink"), DeviceBusyError);
}

}  // namespace
}  // namespace ulel::database
