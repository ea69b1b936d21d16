// The audit trail: append-only triggers (tried through a plain sqlite3 connection,
// as any other SQLite client would), the hash chain and its verification against
// each kind of tampering made with the triggers dropped, the chaining of rows
// written before migration 6, and the audit rows a recorded session leaves.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <string>

#include "database_fixtures.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/schema.hpp"
#include "ulel/database/sqlite_session_sink.hpp"
#include "ulel/database/therapists.hpp"

namespace ulel::database {
namespace {

/// A plain SQLite connection: no ulel functions registered, like the sqlite3 shell.
class RawConnection {
 public:
  explicit RawConnection(const std::string& path) {
    if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK)
      throw std::runtime_error("cannot open " + path);
  }
  ~RawConnection() { sqlite3_close_v2(db_); }
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;
  /// Empty string on success, SQLite's message otherwise.
  std::string exec(const std::string& sql) {
    char* err = nullptr;
    const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err);
    std::string out = rc == SQLITE_OK ? "" : (err != nullptr ? err : "error");
    sqlite3_free(err);
    return out;
  }
  void dropAuditTriggers() {
    for (const char* t : {"audit_log_no_update", "audit_log_no_delete", "audit_log_chain_only",
                          "audit_log_advance_head", "audit_head_follows_log"})
      ASSERT_EQ(exec(std::string("DROP TRIGGER ") + t), "") << t;
  }

 private:
  sqlite3* db_ = nullptr;
};

/// A file database with six audit rows (ids 1..6).
std::string makeAuditedFile(const testing::TempDir& dir) {
  const std::string path = dir.file("audit.db");
  Database db(path);
  TherapistRepository accounts(db, PasswordCost::Minimum);
  const std::int64_t t = accounts.create("t.audit", "T Audit", "audit-password");  // 1
  AuditLog log(db);
  log.record(t, audit_action::kPatientCreate, "patient:P-001", "Ana");                  // 2
  log.record(t, audit_action::kProtocolCreate, "protocol:p1", "Elbow");                 // 3
  log.record(t, audit_action::kSessionStart, "session:1", "");                          // 4
  log.record(t, audit_action::kSessionCompleted, "session:1", "");                      // 5
  log.record(std::nullopt, audit_action::kLoginFailed, "therapist:x", "unknown user");  // 6
  return path;
}

AuditVerification verifyFile(const std::string& path) {
  Database db(path);
  return AuditLog(db).verify();
}

bool has(const AuditVerification& v, AuditProblemKind kind, std::int64_t row) {
  return std::any_of(v.problems.begin(), v.problems.end(),
                     [&](const AuditProblem& p) { return p.kind == kind && p.row_id == row; });
}

std::string describe(const AuditVerification& v) {
  std::string s;
  for (const auto& p : v.problems)
    s += std::string(toText(p.kind)) + "@" + std::to_string(p.row_id) + ": " + p.description + "\n";
  return s;
}

TEST(AuditChain, IntactChainVerifiesAndLinksEveryRow) {
  testing::TempDir dir;
  const std::string path = makeAuditedFile(dir);
  Database db(path);
  const auto v = AuditLog(db).verify();
  EXPECT_TRUE(v.intact()) << describe(v);
  EXPECT_EQ(v.entries, 6);
  const auto rows = AuditLog(db).list();
  ASSERT_EQ(rows.size(), 6U);
  EXPECT_EQ(rows[0].prev_hash, auditGenesisHash());
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i].prev_hash, rows[i - 1].hash);
  // The stored hash is the documented function of the row (an independent recomputation).
  for (const auto& r : rows)
    EXPECT_EQ(r.hash, auditEntryHash(r.prev_hash, r.at, r.therapist_id, r.action, r.subject, r.details));
  EXPECT_EQ(v.head_hash, rows.back().hash);
  EXPECT_EQ(rows[1].actor, "t.audit");
  EXPECT_FALSE(rows[5].actor.has_value());
}

TEST(AuditChain, UpdateAndDeleteAreRefusedThroughPlainSqlite) {
  testing::TempDir dir;
  const std::string path = makeAuditedFile(dir);
  {
    RawConnection raw(path);
    EXPECT_NE(raw.exec("UPDATE audit_log SET details = 'changed' WHERE id = 2").find("append-only"), std::string::npos);
    EXPECT_NE(raw.exec("DELETE FROM audit_log WHERE id = 6").find("append-only"), std::string::npos);
    EXPECT_NE(raw.exec("DELETE FROM audit_log").find("append-only"), std::string::npos);
    // Another client cannot append either: the chain check needs ulel's hash function.
    EXPECT_NE(raw.exec("INSERT INTO audit_log (id, action, prev_hash, hash) VALUES (7, 'x', '', '')"), "");
    EXPECT_NE(raw.exec("UPDATE audit_head SET entries = 0"), "");
    EXPECT_NE(raw.exec("DELETE FROM audit_head"), "");
  }
  Database db(path);
  const auto rows = AuditLog(db).list();
  ASSERT_EQ(rows.size(), 6U);
  EXPECT_EQ(rows[1].details, "Ana");
  EXPECT_TRUE(AuditLog(db).verify().intact());
  // Inside the application too.
  EXPECT_THROW(db.execute("UPDATE audit_log SET action = 'x' WHERE id = 1"), DatabaseError);
  EXPECT_THROW(db.execute("DELETE FROM audit_log WHERE id = 1"), DatabaseError);
  // A row that does not extend the chain is refused even with the function available.
  EXPECT_THROW(db.execute("INSERT INTO audit_log (id, action, prev_hash, hash) "
                          "SELECT last_id + 1, 'forged', last_hash, last_hash FROM audit_head"),
               DatabaseError);
  EXPECT_EQ(AuditLog(db).list().size(), 6U);
}

TEST(AuditChain, VerifyDetectsAnEditedRow) {
  testing::TempDir dir;
  const std::string path = makeAuditedFile(dir);
  {
    RawConnection raw(path);
    raw.dropAuditTriggers();
    ASSERT_EQ(raw.exec("UPDATE audit_log SET details = 'Someone Else' WHERE id = 2"), "");
  }
  const auto v = verifyFile(path);
  EXPECT_FALSE(v.intact());
  EXPECT_TRUE(has(v, AuditProblemKind::EditedRow, 2)) << describe(v);
  EXPECT_EQ(v.problems.size(), 1U) << describe(v);
}

TEST(AuditChain, VerifyDetectsAnEditOfTheActorOrTime) {
  for (const char* edit : {"UPDATE audit_log SET therapist_id = NULL WHERE id = 3",
                           "UPDATE audit_log SET at = '2020-01-01T00:00:00.000Z' WHERE id = 3",
                           "UPDATE audit_log SET action = 'session.start' WHERE id = 3"}) {
    testing::TempDir dir;
    const std::string path = makeAuditedFile(dir);
    {
      RawConnection raw(path);
      raw.dropAuditTriggers();
      ASSERT_EQ(raw.exec(edit), "");
    }
    EXPECT_TRUE(has(verifyFile(path), AuditProblemKind::EditedRow, 3)) << edit;
  }
}

TEST(AuditChain, VerifyDetectsARewrittenRowWhoseHashWasRecomputed) {
  testing::TempDir dir;
  const std::string path = makeAuditedFile(dir);
  std::string forged_prev;
  {
    Database db(path);
    forged_prev = AuditLog(db).list().at(1).hash;  // row 2's hash: what row 3 follows
  }
  const std::string h =
      auditEntryHash(forged_prev, "2026-01-01T00:00:00.000Z", std::nullopt, "protocol.add", "protocol:p1", "forged");
  {
    RawConnection raw(path);
    raw.dropAuditTriggers();
    ASSERT_EQ(raw.exec("UPDATE audit_log SET at = '2026-01-01T00:00:00.000Z', therapist_id = NULL, details = "
                       "'forged', hash = '" +
                       h + "' WHERE id = 3"),
              "");
  }
  const auto v = verifyFile(path);
  EXPECT_FALSE(has(v, AuditProblemKind::EditedRow, 3));                  // self-consistent ...
  EXPECT_TRUE(has(v, AuditProblemKind::MissingRows, 4)) << describe(v);  // ... but row 4 no longer follows it
}

TEST(AuditChain, VerifyDetectsADeletedRow) {
  testing::TempDir dir;
  const std::string path = makeAuditedFile(dir);
  {
    RawConnection raw(path);
    raw.dropAuditTriggers();
    ASSERT_EQ(raw.exec("DELETE FROM audit_log WHERE id = 3"), "");
  }
  const auto v = verifyFile(path);
  EXPECT_TRUE(has(v, AuditProblemKind::MissingRows, 4)) << describe(v);
  EXPECT_EQ(v.entries, 5);
}

TEST(AuditChain, VerifyDetectsDeletedRowsAtTheEnd) {
  testing::TempDir dir;
  const std::string path = makeAuditedFile(dir);
  {
    RawConnection raw(path);
    raw.dropAuditTriggers();
    ASSERT_EQ(raw.exec("DELETE FROM audit_log WHERE id >= 5"), "");
  }
  const auto v = verifyFile(path);
  EXPECT_TRUE(has(v, AuditProblemKind::TailMismatch, 4)) << describe(v);
  EXPECT_EQ(v.problems.size(), 1U) << describe(v);
}

TEST(AuditChain, VerifyDetectsARowInsertedInTheMiddle) {
  testing::TempDir dir;
  const std::string path = makeAuditedFile(dir);
  std::string prev;
  {
    Database db(path);
    prev = AuditLog(db).list().at(1).hash;
  }
  // The strongest forger: shifts the later ids and gives the new row a correct hash on row 2.
  const std::string at = "2026-12-14T10:00:00.000Z";
  const std::string h = auditEntryHash(prev, at, std::nullopt, "patient.archive", "patient:P-001", "");
  {
    RawConnection raw(path);
    raw.dropAuditTriggers();
    ASSERT_EQ(raw.exec("UPDATE audit_log SET id = id + 1000 WHERE id >= 3"), "");
    ASSERT_EQ(raw.exec("UPDATE audit_log SET id = id - 999 WHERE id >= 1000"), "");
    ASSERT_EQ(raw.exec("INSERT INTO audit_log (id, at, therapist_id, action, subject, details, prev_hash, hash) "
                       "VALUES (3, '" +
                       at + "', NULL, 'patient.archive', 'patient:P-001', '', '" + prev + "', '" + h + "')"),
              "");
  }
  const auto v = verifyFile(path);
  EXPECT_TRUE(has(v, AuditProblemKind::InsertedRows, 4)) << describe(v);
  EXPECT_FALSE(has(v, AuditProblemKind::EditedRow, 3)) << describe(v);
  EXPECT_EQ(v.entries, 7);
}

TEST(AuditChain, VerifyDetectsARowAppendedOutsideTheChain) {
  testing::TempDir dir;
  const std::string path = makeAuditedFile(dir);
  std::string prev;
  {
    Database db(path);
    prev = AuditLog(db).verify().head_hash;
  }
  const std::string h = auditEntryHash(prev, "2026-12-14T10:00:00.000Z", std::nullopt, "x", "", "");
  {
    RawConnection raw(path);
    raw.dropAuditTriggers();  // the head no longer follows
    ASSERT_EQ(raw.exec("INSERT INTO audit_log (id, at, action, prev_hash, hash) VALUES (7, "
                       "'2026-12-14T10:00:00.000Z', 'x', '" +
                       prev + "', '" + h + "')"),
              "");
  }
  const auto v = verifyFile(path);
  EXPECT_TRUE(has(v, AuditProblemKind::TailMismatch, 7)) << describe(v);
  EXPECT_EQ(v.problems.size(), 1U) << describe(v);
}

TEST(AuditChain, RowsWrittenBeforeMigrationSixAreChained) {
  testing::TempDir dir;
  const std::string path = dir.file("old.db");
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    const auto migrations = schemaMigrations();
    std::string sql =
        std::string("BEGIN;") + migrations[0].sql + migrations[1].sql +
        "INSERT INTO audit_log (at, action, subject) VALUES ('2026-01-01T00:00:00.000Z', 'patient.create', "
        "'patient:A'), ('2026-01-02T00:00:00.000Z', 'patient.create', 'patient:B'), "
        "('2026-01-03T00:00:00.000Z', 'login.failed', 'therapist:z');"
        "PRAGMA user_version = 2; COMMIT;";
    ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_close(db);
  }
  Database db(path);
  EXPECT_EQ(db.schemaVersion(), Database::kSchemaVersion);
  AuditLog log(db);
  auto v = log.verify();
  EXPECT_TRUE(v.intact()) << describe(v);
  EXPECT_EQ(v.entries, 3);
  const auto rows = log.list();
  EXPECT_EQ(rows[0].prev_hash, auditGenesisHash());
  EXPECT_EQ(rows[2].hash,
            auditEntryHash(rows[2].prev_hash, rows[2].at, std::nullopt, "login.failed", "therapist:z", ""));
  log.record(std::nullopt, "after.migration");
  v = log.verify();
  EXPECT_TRUE(v.intact()) << describe(v);
  EXPECT_EQ(v.entries, 4);
}

TEST(AuditChain, TwoConnectionsAppendToOneChain) {
  testing::TempDir dir;
  const std::string path = dir.file("two.db");
  Database a(path);
  Database b(path);
  for (int i = 0; i < 20; ++i) AuditLog(i % 2 ? a : b).record(std::nullopt, "test.append", std::to_string(i));
  const auto v = AuditLog(a).verify();
  EXPECT_TRUE(v.intact()) << describe(v);
  EXPECT_EQ(v.entries, 20);
}

TEST(AuditChain, SinceAndActorFilter) {
  Database db(":memory:");
  TherapistRepository accounts(db, PasswordCost::Minimum);
  const std::int64_t a = accounts.create("alice", "Alice", "alice-password");
  const std::int64_t b = accounts.create("bob", "Bob", "bobs-password");
  AuditLog log(db);
  log.record(a, "x.one");
  log.record(b, "x.two");
  log.record(a, "x.three");
  const auto alice = log.list({std::nullopt, "alice"});
  ASSERT_EQ(alice.size(), 2U);
  EXPECT_EQ(alice[0].action, "x.one");
  EXPECT_EQ(alice[1].action, "x.three");
  EXPECT_EQ(log.list({"2000-01-01", std::nullopt}).size(), 5U);  // 2 account creations + 3
  EXPECT_EQ(log.list({"2999-01-01", std::nullopt}).size(), 0U);
  EXPECT_EQ(log.list({"2000-01-01T00:00", "bob"}).size(), 1U);
  EXPECT_THROW((void)log.list({"yesterday", std::nullopt}), ValidationError);
  EXPECT_THROW((void)log.list({"2026-1-1", std::nullopt}), ValidationError);
}

TEST(AuditChain, ARecordedSessionLeavesItsCommandsTripsAndOutcome) {
  Database db(":memory:");
  const std::int64_t t = TherapistRepository(db, PasswordCost::Minimum).create("t.sess", "T", "session-password");
  const std::int64_t patient = testing::populate(db);
  NewSession ns = testing::exampleSession(patient);
  ns.therapist_id = t;
  const std::int64_t id = SessionRepository(db).create(ns);
  {
    SqliteSessionSink sink(db, id);
    auto event = [](double t_s, session::EventKind kind, const char* text) {
      session::SessionEvent e;
      e.t_s = t_s;
      e.kind = kind;
      std::snprintf(e.message.data(), e.message.size(), "%s", text);
      return e;
    };
    // Commands as the engine emits them: the audit action follows the code and the command, not the text.
    auto command = [&](double t_s, session::SessionCommand c, const char* text) {
      session::SessionEvent e = event(t_s, session::EventKind::Command, text);
      e.code = session::EventCode::CommandAccepted;
      e.command = c;
      return e;
    };
    sink.writeEvent(command(0.0, session::SessionCommand::Start, "command: start"));
    sink.writeEvent(command(1.0, session::SessionCommand::Pause, "Pause pressed"));
    sink.writeEvent(event(1.5, session::EventKind::Transition, "exercise -> paused: pause"));
    sink.writeEvent(command(2.0, session::SessionCommand::Resume, "command: resume"));
    session::SessionEvent refused = command(2.5, session::SessionCommand::Pause, "command: pause");
    refused.code = session::EventCode::CommandRefused;  // a refused command changed nothing: no audit row
    sink.writeEvent(refused);
    sink.writeEvent(event(3.0, session::EventKind::SafetyTrip, "torque limit: brake"));
    sink.writeEvent(command(3.1, session::SessionCommand::EmergencyStop, "command: emergency-stop"));
    sink.commit();
    session::SessionSummary summary;
    summary.status = session::SessionStatus::Faulted;
    summary.duration_s = 3.2;
    sink.finish(summary);
  }
  std::vector<std::string> actions;
  for (const auto& e : AuditLog(db).list()) {
    if (e.subject != "session:" + std::to_string(id)) continue;
    actions.push_back(e.action);
    EXPECT_EQ(e.therapist_id, t) << e.action;
  }
  const std::vector<std::string> expected{audit_action::kSessionStart,         audit_action::kSessionPause,
                                          audit_action::kSessionResume,        audit_action::kSafetyTrip,
                                          audit_action::kSessionEmergencyStop, audit_action::kSessionFaulted};
  EXPECT_EQ(actions, expected);
  EXPECT_TRUE(AuditLog(db).verify().intact());
}

}  // namespace
}  // namespace ulel::database
