// Which files `--db` accepts and what each command may do to them: only commands that add
// data create a database; a foreign or damaged file is refused untouched; read-only
// commands read a read-only copy.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>

#include "cli_fixture.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/sessions.hpp"
#include "ulel/database/statement.hpp"

namespace ulel::test {
namespace {
using ::testing::HasSubstr;
namespace fs = std::filesystem;

using CliDatabaseFile = CliFixture;

TEST_F(CliDatabaseFile, ReadingCommandsDoNotCreateAMissingDatabaseNorItsDirectory) {
  const std::string missing = dir_ + "/nested/dir/clinic.db";
  const std::vector<std::vector<std::string>> readers = {
      {"patient", "list", "--db", missing},
      {"patient", "show", "--db", missing, "--id", "P-1"},
      {"protocol", "list", "--db", missing},
      {"protocol", "show", "--db", missing, "--id", "x"},
      {"protocol", "export", "--db", missing, "--id", "x"},
      {"report", "--db", missing, "--patient", "P-1"},
  };
  for (const auto& args : readers) {
    const auto r = runUlel(args);
    EXPECT_EQ(r.exit_code, 2) << args[0] << " " << args[1] << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("there is no database at '" + missing + "'"));
  }
  EXPECT_FALSE(fs::exists(dir_ + "/nested"));
  const auto add = runUlel({"patient", "add", "--db", missing, "--id", "P-1", "--name", "First"});
  EXPECT_EQ(add.exit_code, 0) << add.err;  // a command that adds data creates it
  EXPECT_TRUE(fs::exists(missing));
  EXPECT_EQ(runUlel({"patient", "list", "--db", missing}).exit_code, 0);
}

TEST_F(CliDatabaseFile, AForeignSqliteFileIsRefusedAndLeftUntouched) {
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(db_.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, "CREATE TABLE recipes (name TEXT); INSERT INTO recipes VALUES ('soup')", nullptr, nullptr,
                         nullptr),
            SQLITE_OK);
  sqlite3_close(raw);
  const std::string before = read(db_);
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"patient", "list"}, {"patient", "add", "--id", "P-1", "--name", "First"}, {"protocol", "list"}}) {
    const auto r = ulel(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr("is not a ULEL database"));
    EXPECT_FALSE(looksRaw(r.err)) << r.err;
  }
  EXPECT_EQ(read(db_), before);
  EXPECT_FALSE(fs::exists(db_ + "-wal"));
}

TEST_F(CliDatabaseFile, AFileThatIsNotSqliteIsRefusedAndLeftUntouched) {
  write(db_, std::string(8192, 'x'));
  const auto r = ulel({"patient", "add", "--id", "P-1", "--name", "First"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("is not a ULEL database"));
  EXPECT_FALSE(looksRaw(r.err)) << r.err;
  EXPECT_EQ(read(db_), std::string(8192, 'x'));
}

TEST_F(CliDatabaseFile, ASessionNeverStartsOnADamagedFile) {
  importExample("elbow-gentle-cpm.json");
  addPatient("P-1");
  {  // enough pages that random bytes in the middle land in table data, not in the schema
    database::Database db(db_);
    db.execute(
        "CREATE TABLE filler (subject TEXT, details TEXT); "  // the audit log only takes chained rows
        "WITH RECURSIVE n(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM n WHERE i < 3000) "
        "INSERT INTO filler (subject, details) SELECT 'row ' || i, hex(randomblob(40)) FROM n");
    db.execute("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  const auto size = fs::file_size(db_);
  ASSERT_GT(size, 40u * 4096u);
  {
    std::fstream f(db_, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size / 2 / 4096 * 4096));
    std::mt19937 rng(3);
    for (int i = 0; i < 3 * 4096; ++i) f.put(static_cast<char>(rng()));
  }
  const auto r = ulel({"session", "run", "--patient", "P-1", "--protocol", "elbow-gentle-cpm"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("is damaged"));
  EXPECT_FALSE(looksRaw(r.err)) << r.err;
  database::DatabaseOptions ro;
  ro.read_only = true;
  database::Database db(db_, ro);
  database::Statement q(db, "SELECT count(*) FROM sessions");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.columnInt64(0), 0);  // no session row was written into the damaged file
}

TEST_F(CliDatabaseFile, AReadOnlyCopyWithARunningSessionCanBeListedAndReported) {
  importExample("elbow-gentle-cpm.json");
  addPatient("P-1");
  {
    database::Database db(db_);
    database::NewSession ns;
    ns.patient_id = database::PatientRepository(db).getByIdentifier("P-1").id;
    ns.protocol_id = "elbow-gentle-cpm";
    ns.backend = "sim";
    (void)database::SessionRepository(db).create(ns);  // a copy taken while a session ran
    db.execute("PRAGMA wal_checkpoint(TRUNCATE)");
  }
  fs::remove(db_ + "-wal");
  fs::remove(db_ + "-shm");
  ASSERT_EQ(chmod(db_.c_str(), 0444), 0);
  const std::string before = read(db_);
  const auto list = ulel({"patient", "list"});
  EXPECT_EQ(list.exit_code, 0) << list.err;
  const auto rep = ulel({"report", "--patient", "P-1", "--json"});
  ASSERT_EQ(rep.exit_code, 0) << rep.err;
  const auto j = nlohmann::json::parse(rep.out);
  ASSERT_EQ(j["sessions"].size(), 1u);
  EXPECT_EQ(j["sessions"][0]["status"], "running");  // shown as it is: nothing can be marked on a read-only file
  EXPECT_EQ(read(db_), before);
}

}  // namespace
}  // namespace ulel::test
