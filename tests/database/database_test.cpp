// Opening, migrations, schema version guard, transactions, statements, foreign keys.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstdio>

#include "database_fixtures.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/schema.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/database/transaction.hpp"

namespace ulel::database {
namespace {

using testing::TempDir;

std::int64_t count(Database& db, const std::string& table) {
  Statement q(db, "SELECT COUNT(*) FROM " + table);
  q.step();
  return q.columnInt64(0);
}

std::string readBytes(const std::string& path) {
  std::string bytes(std::filesystem::file_size(path), '\0');
  FILE* f = std::fopen(path.c_str(), "rb");
  EXPECT_NE(f, nullptr);
  if (f == nullptr) return {};
  EXPECT_EQ(std::fread(bytes.data(), 1, bytes.size(), f), bytes.size());
  std::fclose(f);
  return bytes;
}

void rawExec(sqlite3* db, const char* sql) {
  ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
}

TEST(Database, MigratesEmptyDatabaseToCurrentSchema) {
  Database db(":memory:");
  EXPECT_EQ(db.schemaVersion(), Database::kSchemaVersion);
  EXPECT_EQ(schemaMigrations().back().version, Database::kSchemaVersion);
  for (const char* table : {"therapists", "patients", "protocols", "audit_log", "sessions", "session_joint_results",
                            "session_timing", "session_events", "session_samples"}) {
    Statement q(db, "SELECT 1 FROM sqlite_schema WHERE type = 'table' AND name = ?1");
    EXPECT_TRUE(q.bindText(1, table).step()) << table;
  }
  Statement fk(db, "PRAGMA foreign_keys");
  ASSERT_TRUE(fk.step());
  EXPECT_EQ(fk.columnInt64(0), 1);
}

TEST(Database, FileDatabaseUsesWalAndReopenKeepsData) {
  TempDir dir;
  const std::string path = dir.file("ulel.db");
  {
    Database db(path);
    testing::populate(db);
    Statement mode(db, "PRAGMA journal_mode");
    ASSERT_TRUE(mode.step());
    EXPECT_EQ(mode.columnText(0), "wal");
  }
  Database again(path);
  EXPECT_EQ(again.schemaVersion(), Database::kSchemaVersion);
  const Patient p = PatientRepository(again).getByIdentifier("P-001");
  EXPECT_EQ(p.data.name, "Ana Example");
  EXPECT_EQ(ProtocolStore(again).exportJson("elbow-v1"), testing::kProtocolJson);
}

TEST(Database, MigratesVersion1FileKeepingItsRows) {
  TempDir dir;
  const std::string path = dir.file("v1.db");
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  rawExec(raw, schemaMigrations()[0].sql);
  rawExec(raw, "PRAGMA user_version = 1");
  rawExec(raw,
          "INSERT INTO patients (identifier, name, sex, affected_side) VALUES ('OLD-1', 'Old Patient', 'male', "
          "'left')");
  sqlite3_close(raw);

  Database db(path);
  EXPECT_EQ(db.schemaVersion(), Database::kSchemaVersion);
  const Patient p = PatientRepository(db).getByIdentifier("OLD-1");
  EXPECT_EQ(p.data.sex, Sex::Male);
  EXPECT_EQ(count(db, "sessions"), 0);  // table of migration 2 exists
  // Migration 5: a patient recorded before spasm protection gets the default sensitivity.
  EXPECT_EQ(p.data.spasm_sensitivity, session::SpasmSensitivity::Medium);
}

TEST(Database, MigratesVersion2FileToSpasmSensitivityAndPassiveFitNotes) {
  TempDir dir;
  const std::string path = dir.file("v2.db");
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  rawExec(raw, schemaMigrations()[0].sql);
  rawExec(raw, schemaMigrations()[1].sql);
  rawExec(raw, "PRAGMA user_version = 2");
  rawExec(raw, "INSERT INTO patients (identifier, name, sex, affected_side) VALUES ('V2-1', 'Two', 'female', 'none')");
  sqlite3_close(raw);

  Database db(path);
  EXPECT_EQ(db.schemaVersion(), Database::kSchemaVersion);
  EXPECT_EQ(PatientRepository(db).getByIdentifier("V2-1").data.spasm_sensitivity, session::SpasmSensitivity::Medium);
  Statement col(db, "SELECT 1 FROM pragma_table_info('session_joint_results') WHERE name = 'passive_fit_note'");
  EXPECT_TRUE(col.step());
}

TEST(Database, MigratesVersion5FileWithEveryPatientActive) {
  TempDir dir;
  const std::string path = dir.file("v5.db");
  {
    Database db(path);  // today's schema, then taken back to version 5 by hand (versions 6 and 7 undone)
    PatientRepository(db).add(testing::examplePatient("V5-1"));
  }
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  rawExec(raw,
          "DROP TRIGGER sessions_not_for_archived_patients; ALTER TABLE patients DROP COLUMN archived_at; "
          // version 7's event codes
          "ALTER TABLE session_events DROP COLUMN code; ALTER TABLE session_events DROP COLUMN from_phase; "
          "ALTER TABLE session_events DROP COLUMN to_phase; ALTER TABLE session_events DROP COLUMN command; "
          "ALTER TABLE session_events DROP COLUMN refusal; ALTER TABLE session_timing DROP COLUMN dropped_events; "
          "PRAGMA user_version = 5");
  sqlite3_close(raw);

  Database db(path);
  EXPECT_EQ(db.schemaVersion(), Database::kSchemaVersion);
  PatientRepository repo(db);
  ASSERT_EQ(repo.list().size(), 1U);
  EXPECT_FALSE(repo.list()[0].archived());
  repo.archive(repo.list()[0].id);
  EXPECT_TRUE(repo.list().empty());
}

TEST(Database, RefusesNewerSchemaAndLeavesFileUntouched) {
  TempDir dir;
  const std::string path = dir.file("future.db");
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  const int newer = Database::kSchemaVersion + 1;  // one version this build does not know
  rawExec(raw, ("CREATE TABLE future_thing (x INTEGER); INSERT INTO future_thing VALUES (42); PRAGMA user_version = " +
                std::to_string(newer))
                   .c_str());
  sqlite3_close(raw);
  const std::string before = readBytes(path);
  ASSERT_FALSE(before.empty());

  try {
    Database db(path);
    FAIL() << "a newer schema must be refused";
  } catch (const SchemaVersionError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("schema version " + std::to_string(newer)), std::string::npos) << msg;
    EXPECT_NE(msg.find("not modified"), std::string::npos) << msg;
  }
  EXPECT_EQ(readBytes(path), before);
  EXPECT_FALSE(std::filesystem::exists(path + "-wal"));
}

TEST(Database, UnopenableFileGivesClearError) {
  DatabaseOptions options;
  options.create_if_missing = false;
  try {
    Database db("/nonexistent-dir/ulel.db", options);
    FAIL();
  } catch (const DatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/ulel.db"), std::string::npos);
  }
}

TEST(Database, ForeignKeysAreEnforced) {
  Database db(":memory:");
  testing::populate(db);
  const auto sessions_before = count(db, "sessions");
  EXPECT_THROW(db.execute("INSERT INTO sessions (patient_id, protocol_id, backend, started_at, sample_rate_hz, "
                          "stored_rate_hz, sample_encoding) VALUES (999, 'elbow-v1', 'sim', 'x', 1000, 100, 1)"),
               ConstraintError);
  NewSession s = testing::exampleSession(999);
  try {
    SessionRepository(db).create(s);
    FAIL();
  } catch (const NotFoundError& e) {
    EXPECT_NE(std::string(e.what()).find("no patient with id 999"), std::string::npos) << e.what();
  }
  EXPECT_EQ(count(db, "sessions"), sessions_before);
}

TEST(Database, TransactionRollsBackUnlessCommitted) {
  Database db(":memory:");
  {
    Transaction tx(db);
    AuditLog(db).record(std::nullopt, "test.rolled_back");
  }
  EXPECT_EQ(count(db, "audit_log"), 0);
  {
    Transaction outer(db);
    AuditLog(db).record(std::nullopt, "test.kept");
    {
      Transaction inner(db);
      AuditLog(db).record(std::nullopt, "test.inner_rolled_back");
    }
    outer.commit();
  }
  const auto entries = AuditLog(db).recent();
  ASSERT_EQ(entries.size(), 1U);
  EXPECT_EQ(entries[0].action, "test.kept");
  EXPECT_FALSE(db.inTransaction());
}

TEST(Database, StatementErrorsCarrySqliteMessage) {
  Database db(":memory:");
  try {
    Statement q(db, "SELECT * FROM no_such_table");
    FAIL();
  } catch (const DatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find("no such table: no_such_table"), std::string::npos) << e.what();
    EXPECT_EQ(e.sqliteCode() & 0xff, SQLITE_ERROR);
  }
  Statement q(db, "SELECT ?1, ?2, ?3, ?4");
  const std::byte blob[] = {std::byte{1}, std::byte{0}, std::byte{255}};
  q.bindInt64(1, -(std::int64_t{1} << 40)).bindDouble(2, 0.1).bindText(3, "t\xC3\xA9xt").bindBlob(4, blob);
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.columnInt64(0), -(std::int64_t{1} << 40));
  EXPECT_EQ(q.columnDouble(1), 0.1);
  EXPECT_EQ(q.columnText(2), "t\xC3\xA9xt");
  ASSERT_EQ(q.columnBlob(3).size(), 3U);
  EXPECT_EQ(q.columnBlob(3)[2], std::byte{255});
}

}  // namespace
}  // namespace ulel::database
