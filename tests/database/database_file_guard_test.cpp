// What the database accepts as its file: only a ULEL database (PRAGMA application_id),
// a foreign SQLite file is left untouched; read-only connections read without writing;
// quick_check finds a damaged file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <random>

#include "database_fixtures.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/schema.hpp"
#include "ulel/database/statement.hpp"

namespace ulel::database {
namespace {
using ::testing::HasSubstr;
using testing::TempDir;

std::string readBytes(const std::string& path) {
  std::string bytes(std::filesystem::file_size(path), '\0');
  FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return {};
  EXPECT_EQ(std::fread(bytes.data(), 1, bytes.size(), f), bytes.size());
  std::fclose(f);
  return bytes;
}

void rawExec(const std::string& path, const std::string& sql) {
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(raw);
  sqlite3_close(raw);
}

std::int64_t applicationId(const std::string& path) {
  sqlite3* raw = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(raw, "PRAGMA application_id", -1, &st, nullptr);
  sqlite3_step(st);
  const std::int64_t id = sqlite3_column_int64(st, 0);
  sqlite3_finalize(st);
  sqlite3_close(raw);
  return id;
}

TEST(DatabaseFile, ANewDatabaseCarriesTheUlelApplicationId) {
  TempDir dir;
  const std::string path = dir.file("new.db");
  { Database db(path); }
  EXPECT_EQ(applicationId(path), 0x554C454C);
  EXPECT_EQ(Database::kApplicationId, 0x554C454C);  // 'ULEL'
}

TEST(DatabaseFile, AForeignSqliteFileIsRefusedAndLeftUntouched) {
  TempDir dir;
  const std::string path = dir.file("other.db");
  rawExec(path, "CREATE TABLE invoices (id INTEGER PRIMARY KEY, amount REAL); INSERT INTO invoices VALUES (1, 9.5)");
  const std::string before = readBytes(path);
  try {
    Database db(path);
    FAIL() << "a foreign database must be refused";
  } catch (const ForeignDatabaseError& e) {
    EXPECT_THAT(e.what(), HasSubstr("is not a ULEL database"));
    EXPECT_THAT(e.what(), HasSubstr("not modified"));
  }
  EXPECT_EQ(readBytes(path), before);  // no ULEL tables, no application id, no journal mode change
  EXPECT_FALSE(std::filesystem::exists(path + "-wal"));
}

TEST(DatabaseFile, AFileWithAnotherApplicationIdIsRefusedEvenIfEmpty) {
  TempDir dir;
  const std::string path = dir.file("other-app.db");
  rawExec(path, "PRAGMA application_id = 1234");
  const std::string before = readBytes(path);
  try {
    Database db(path);
    FAIL();
  } catch (const ForeignDatabaseError& e) {
    EXPECT_THAT(e.what(), HasSubstr("application_id is 0x000004D2"));
  }
  EXPECT_EQ(readBytes(path), before);
  DatabaseOptions ro;
  ro.read_only = true;
  EXPECT_THROW((void)Database(path, ro), ForeignDatabaseError);
}

TEST(DatabaseFile, AnOlderUlelDatabaseWithoutApplicationIdIsAdopted) {
  TempDir dir;
  const std::string path = dir.file("v2.db");
  rawExec(path, std::string(schemaMigrations()[0].sql) + schemaMigrations()[1].sql +
                    "PRAGMA user_version = 2; INSERT INTO patients (identifier, name, sex, affected_side) VALUES "
                    "('OLD-1', 'Old', 'male', 'left');");
  ASSERT_EQ(applicationId(path), 0);
  {
    Database db(path);
    EXPECT_EQ(db.schemaVersion(), Database::kSchemaVersion);
    EXPECT_EQ(PatientRepository(db).getByIdentifier("old-1").data.name, "Old");
  }
  EXPECT_EQ(applicationId(path), Database::kApplicationId);
}

TEST(DatabaseFile, ReadOnlyOpenReadsARunningSessionWithoutWritingAnything) {
  TempDir dir;
  const std::string path = dir.file("copy.db");
  {
    Database db(path);
    const auto patient = testing::populate(db);
    NewSession ns;
    ns.patient_id = patient;
    ns.protocol_id = "elbow-v1";
    ns.backend = "sim";
    (void)SessionRepository(db).create(ns);  // left 'running', as a copy taken mid-session
    db.execute("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  std::filesystem::remove(path + "-wal");
  std::filesystem::remove(path + "-shm");
  ASSERT_EQ(chmod(path.c_str(), 0444), 0);
  const std::string before = readBytes(path);
  {
    DatabaseOptions ro;
    ro.read_only = true;
    Database db(path, ro);
    EXPECT_TRUE(db.readOnly());
    EXPECT_TRUE(db.interruptedOnOpen().empty());
    Statement q(db, "SELECT status FROM sessions");
    ASSERT_TRUE(q.step());
    EXPECT_EQ(q.columnText(0), "running");
    EXPECT_EQ(PatientRepository(db).list().size(), 1u);
    EXPECT_THROW(db.execute("DELETE FROM patients"), DatabaseError);
  }
  EXPECT_EQ(readBytes(path), before);
}

TEST(DatabaseFile, QuickCheckPassesASoundFileAndFindsRandomBytesInTheMiddle) {
  TempDir dir;
  const std::string path = dir.file("damaged.db");
  {
    Database db(path);
    testing::populate(db);
    db.execute(
        "CREATE TABLE filler (subject TEXT, details TEXT); "  // the audit log only takes chained rows
        "WITH RECURSIVE n(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM n WHERE i < 3000) "
        "INSERT INTO filler (subject, details) SELECT 'row ' || i, hex(randomblob(40)) FROM n");
    EXPECT_EQ(db.quickCheck(), std::nullopt);
    db.execute("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  const auto size = std::filesystem::file_size(path);
  ASSERT_GT(size, 40u * 4096u);
  {
    FILE* f = std::fopen(path.c_str(), "r+b");
    ASSERT_NE(f, nullptr);
    std::mt19937 rng(7);
    std::string noise(3 * 4096, '\0');
    for (char& c : noise) c = static_cast<char>(rng());
    std::fseek(f, static_cast<long>(size / 2 / 4096 * 4096), SEEK_SET);
    std::fwrite(noise.data(), 1, noise.size(), f);
    std::fclose(f);
  }
  Database db(path);
  const auto problem = db.quickCheck();
  ASSERT_TRUE(problem.has_value());
  EXPECT_FALSE(problem->empty());
}

}  // namespace
}  // namespace ulel::database
