// One database, many processes, with real `ulel` processes: readers and writers
// during a real-time session do not end its recording, a second session on the
// station's robot is refused clearly, and a write lock another process holds for
// 8 s costs a (lockstep) session nothing.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "run_ulel.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/sessions.hpp"

namespace {
using ulel::test::runUlel;
using namespace std::chrono_literals;
namespace db = ulel::database;

class CliSharedDatabase : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/ulel_shared_XXXXXX";
    dir_ = mkdtemp(tmpl);
    db_ = dir_ + "/clinic.db";
    ASSERT_EQ(ulel({"patient", "add", "--id", "S-1", "--name", "Shared", "--height", "1.7", "--mass", "70"}).exit_code,
              0);
    // Elbow 30°–60°, 4 s cycles, 2 repetitions: about 12 s with ramp-in and ramp-out.
    ASSERT_EQ(
        ulel({"protocol", "add", "--id", "short", "--name", "Short", "--joint", "elbow:30:60:4", "--repetitions", "2"})
            .exit_code,
        0);
  }
  void TearDown() override {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    std::system(("rm -rf " + dir_).c_str());
  }

  ulel::test::ProcessResult ulel(std::vector<std::string> args) {
    args.insert(args.begin() + (args[0] == "report" ? 1 : 2), {"--db", db_});
    return runUlel(args);
  }
  /// Starts a real-time session in the background; returns once its row records samples.
  void startRealtimeSession() { startSession({"--protocol", "short", "--realtime"}); }
  /// Starts `ulel session run --patient S-1 <args>` in the background; returns once its row records samples.
  void startSession(const std::vector<std::string>& args) {
    std::vector<std::string> command{"session", "run", "--db", db_, "--patient", "S-1"};
    command.insert(command.end(), args.begin(), args.end());
    pid_ = ulel::test::spawnUlel(command);
    for (int i = 0; i < 500; ++i) {
      std::this_thread::sleep_for(10ms);
      db::DatabaseOptions o;
      o.mark_running_sessions_interrupted = false;
      db::Database d(db_, o);
      const auto sessions = db::SessionRepository(d).listByPatient(1);
      if (!sessions.empty() && sessions[0].samples_stored > 0) {
        session_id_ = sessions[0].id;
        return;
      }
    }
    FAIL() << "the session did not start recording";
  }
  int waitForSession() {
    int status = 0;
    EXPECT_EQ(waitpid(pid_, &status, 0), pid_);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  db::SessionRecord storedSession() {
    db::Database d(db_);
    return db::SessionRepository(d).get(session_id_);
  }
  bool hasEvent(const std::string& text) {
    db::Database d(db_);
    for (const auto& e : db::SessionRepository(d).events(session_id_))
      if (e.message.find(text) != std::string::npos) return true;
    return false;
  }
  /// The session ran to its own end: completed, or, on a machine too loaded to wake the 1 kHz
  /// thread within 50 ms, faulted by the deadline watchdog (scheduling, not storage; it is
  /// printed so that it shows). Never interrupted, never cut short by storage.
  /// True if it completed; false if the deadline watchdog ended it (then what depends on the
  /// session's length cannot be checked).
  bool expectRanToItsEnd(int exit_code, const db::SessionRecord& r) {
    if (r.status == ulel::session::SessionStatus::Faulted && hasEvent("deadline-watchdog") &&
        !hasEvent("recording fault")) {
      std::printf("note: the machine was too loaded for the real-time thread (deadline watchdog)\n");
      EXPECT_EQ(exit_code, 3);
      return false;
    }
    EXPECT_EQ(r.status, ulel::session::SessionStatus::Completed);
    EXPECT_EQ(exit_code, 0);
    return true;
  }
  /// 100 Hz storage keeps cycles 0, 10, 20, ...: every one of them, to the end.
  void expectEverySampleStored(const db::SessionRecord& r) {
    ASSERT_TRUE(r.samples_produced.has_value());
    EXPECT_EQ(r.samples_stored, (*r.samples_produced + 9) / 10);
    ASSERT_TRUE(r.last_sample_t_s.has_value());
    ASSERT_TRUE(r.duration_s.has_value());
    EXPECT_NEAR(*r.last_sample_t_s, *r.duration_s, 0.011);
  }

  std::string dir_, db_;
  int pid_ = -1;
  std::int64_t session_id_ = 0;
};

/// The same fixture; the suite name labels its tests "slow" (each runs a real-time session to its end).
class SlowCliSharedDatabase : public CliSharedDatabase {};

TEST_F(SlowCliSharedDatabase, ReadersAndWritersDuringARealtimeSessionDoNotEndIt) {
  startRealtimeSession();
  int rounds_while_recording = 0;
  for (int round = 0; round < 3; ++round) {
    std::this_thread::sleep_for(1500ms);
    if (waitpid(pid_, nullptr, WNOHANG) != 0) break;  // ended (see expectRanToItsEnd)
    for (const auto& args : std::vector<std::vector<std::string>>{
             {"report", "--patient", "S-1", "--json"},
             {"protocol", "list"},
             {"patient", "list"},
             {"patient", "add", "--id", "S-" + std::to_string(round + 2), "--name", "Writer"}}) {
      const auto r = ulel(args);
      EXPECT_EQ(r.exit_code, 0) << args[0] << ": " << r.err;
      EXPECT_EQ(r.err.find("interrupted"), std::string::npos) << r.err;
    }
    EXPECT_NE(storedSession().status, ulel::session::SessionStatus::Interrupted);
    ++rounds_while_recording;
  }
  EXPECT_GE(rounds_while_recording, 1);
  const int exit_code = waitForSession();
  const auto r = storedSession();
  expectRanToItsEnd(exit_code, r);
  expectEverySampleStored(r);
}

TEST_F(CliSharedDatabase, SecondSessionOnTheStationsRobotIsRefusedClearly) {
  startRealtimeSession();
  const auto second = ulel({"session", "run", "--patient", "S-1", "--protocol", "short"});
  EXPECT_EQ(second.exit_code, 2) << second.err;
  EXPECT_NE(second.err.find("already driven by another session"), std::string::npos) << second.err;
  EXPECT_NE(second.err.find("pid " + std::to_string(pid_)), std::string::npos) << second.err;
  EXPECT_NE(second.err.find("session " + std::to_string(session_id_)), std::string::npos) << second.err;
  {
    db::Database d(db_);
    EXPECT_EQ(db::SessionRepository(d).listByPatient(1).size(), 1u) << "the refused session stored a row";
  }
  ASSERT_EQ(kill(pid_, SIGTERM), 0);  // the first one stops under control
  EXPECT_EQ(waitForSession(), 3);
  EXPECT_EQ(storedSession().status, ulel::session::SessionStatus::Stopped);
  expectEverySampleStored(storedSession());
  const auto third = ulel({"session", "run", "--patient", "S-1", "--protocol", "short"});
  EXPECT_EQ(third.exit_code, 0) << third.err;  // the robot is free again
}

TEST_F(SlowCliSharedDatabase, WriteLockHeldEightSecondsByAnotherProcessLosesNothing) {
  // Lockstep: the session has no deadline, and its recorder holds it back while storage is locked,
  // so it waits the lock out and then runs to its end (no deadline watchdog, however loaded the machine).
  // Elbow 30°–60°, 40 cycles of 4 s: far longer than the lock is taken after its first commit.
  ASSERT_EQ(
      ulel({"protocol", "add", "--id", "long", "--name", "Long", "--joint", "elbow:30:60:4", "--repetitions", "40"})
          .exit_code,
      0);
  startSession({"--protocol", "long"});
  {
    db::Database locker(db_);
    locker.execute("BEGIN IMMEDIATE");  // as `sqlite3 clinic.db 'BEGIN IMMEDIATE'` would
    ASSERT_EQ(waitpid(pid_, nullptr, WNOHANG), 0) << "the session ended before the lock was taken";
    std::this_thread::sleep_for(8s);
    EXPECT_EQ(waitpid(pid_, nullptr, WNOHANG), 0) << "the session ended while the lock was held";
    locker.execute("COMMIT");
  }
  const int exit_code = waitForSession();
  const auto r = storedSession();
  EXPECT_EQ(r.status, ulel::session::SessionStatus::Completed);
  EXPECT_EQ(exit_code, 0);
  expectEverySampleStored(r);
  EXPECT_TRUE(hasEvent("storage: commit failed, retrying"));
  EXPECT_TRUE(hasEvent("database is locked"));
  EXPECT_TRUE(hasEvent("storage: commits accepted again after"));
}

}  // namespace
