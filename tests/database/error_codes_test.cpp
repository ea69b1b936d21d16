// Database errors carry stable codes and parameters beside their English message: unknown ids,
// a newer or a foreign file, refused patient data. And migration 6: sessions stored with the
// old backend name "simulation" read back as "sim", the one name of the simulated backend.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>

#include "database_fixtures.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/statement.hpp"

namespace {
/// The parameter `name` of `e` as a T; throws if it has none.
template <typename T>
T paramValue(const ulel::CodedError& e, std::string_view name) {
  const ulel::ErrorValue* v = e.param(name);
  if (v == nullptr) throw std::runtime_error("no parameter " + std::string(name));
  return std::get<T>(*v);
}
using namespace ulel;
using namespace ulel::database;
using namespace ulel::database::testing;

template <typename Error, typename F>
Error caught(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  throw std::runtime_error("nothing thrown");
}

void rawExec(const std::string& path, const std::string& sql) {
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(raw);
  sqlite3_close(raw);
}

TEST(DatabaseErrorCodes, UnknownIdsAreNotFoundWithTheId) {
  Database db(":memory:");
  populate(db);
  const auto by_id = caught<NotFoundError>([&] { (void)PatientRepository(db).get(42); });
  EXPECT_EQ(by_id.code(), "database.not_found.patient");
  EXPECT_EQ(paramValue<std::int64_t>(by_id, "id"), 42);
  const auto by_identifier = caught<NotFoundError>([&] { (void)PatientRepository(db).getByIdentifier("P-404"); });
  EXPECT_EQ(by_identifier.code(), "database.not_found.patient_identifier");
  EXPECT_EQ(paramValue<std::string>(by_identifier, "identifier"), "P-404");
  const auto protocol = caught<NotFoundError>([&] { (void)ProtocolStore(db).get("knee"); });
  EXPECT_EQ(protocol.code(), "database.not_found.protocol");
  EXPECT_EQ(paramValue<std::string>(protocol, "id"), "knee");
  const auto session = caught<NotFoundError>([&] { (void)SessionRepository(db).get(7); });
  EXPECT_EQ(session.code(), "database.not_found.session");
  EXPECT_EQ(paramValue<std::int64_t>(session, "id"), 7);
}

TEST(DatabaseErrorCodes, ANewerDatabaseNamesItsVersionAndOurs) {
  TempDir dir;
  const std::string path = dir.file("future.db");
  rawExec(path, "CREATE TABLE t (x INTEGER); PRAGMA user_version = 99");
  const auto e = caught<SchemaVersionError>([&] { Database db(path); });
  EXPECT_EQ(e.code(), "database.schema.newer");
  EXPECT_EQ(paramValue<std::string>(e, "path"), path);
  EXPECT_EQ(paramValue<std::int64_t>(e, "version"), 99);
  EXPECT_EQ(paramValue<std::int64_t>(e, "supported"), Database::kSchemaVersion);
}

TEST(DatabaseErrorCodes, AForeignDatabaseNamesItsApplicationId) {
  TempDir dir;
  const std::string path = dir.file("other.db");
  rawExec(path, "PRAGMA application_id = 1234");
  const auto e = caught<ForeignDatabaseError>([&] { Database db(path); });
  EXPECT_EQ(e.code(), "database.foreign.application_id");
  EXPECT_EQ(paramValue<std::string>(e, "application_id"), "0x000004D2");
  const std::string tables = dir.file("tables.db");
  rawExec(tables, "CREATE TABLE invoices (id INTEGER)");
  EXPECT_EQ(caught<ForeignDatabaseError>([&] { Database db(tables); }).code(), "database.foreign.tables");
}

TEST(DatabaseErrorCodes, RefusedPatientDataNamesTheFieldAndItsBound) {
  PatientData tall = examplePatient();
  tall.height_m = 3.5;
  const auto height = caught<ValidationError>([&] { PatientRepository::validate(tall); });
  EXPECT_EQ(height.code(), "patient.height.out_of_range");
  EXPECT_DOUBLE_EQ(paramValue<double>(height, "value_m"), 3.5);
  EXPECT_DOUBLE_EQ(paramValue<double>(height, "max_m"), 3.0);
  PatientData reversed = examplePatient();
  reversed.prescribed_range[2] = JointRange{0.5, 0.1};
  const auto range = caught<ValidationError>([&] { PatientRepository::validate(reversed); });
  EXPECT_EQ(range.code(), "patient.range.min_not_below_max");
  EXPECT_EQ(paramValue<std::string>(range, "joint"), "wrist");
  EXPECT_DOUBLE_EQ(paramValue<double>(range, "min_rad"), 0.5);
  PatientData unnamed = examplePatient();
  unnamed.name.clear();
  EXPECT_EQ(caught<ValidationError>([&] { PatientRepository::validate(unnamed); }).code(), "patient.name.empty");
  Database db(":memory:");
  populate(db);
  const auto dup = caught<ConstraintError>([&] { (void)PatientRepository(db).add(examplePatient("p-001")); });
  EXPECT_EQ(dup.code(), "patient.identifier.duplicate");
  EXPECT_EQ(paramValue<std::string>(dup, "existing"), "P-001");
}

TEST(DatabaseErrorCodes, AnSqliteFailureKeepsItsResultCode) {
  Database db(":memory:");
  const auto e = caught<DatabaseError>([&] { db.execute("SELECT * FROM no_such_table"); });
  EXPECT_EQ(e.code(), "database.sqlite");
  EXPECT_EQ(e.sqliteCode() & 0xff, SQLITE_ERROR);
}

TEST(BackendNameMigration, SessionsStoredAsSimulationReadBackAsSim) {
  TempDir dir;
  const std::string path = dir.file("v7.db");
  std::int64_t old_session = 0, other_session = 0;
  {
    Database db(path);
    const std::int64_t patient = populate(db);
    NewSession s = exampleSession(patient);
    s.backend = "simulation";  // as `session run` stored it before version 8
    old_session = SessionRepository(db).create(s);
    s.backend = "canopen";
    other_session = SessionRepository(db).create(s);
  }
  rawExec(path, "PRAGMA user_version = 7");  // the file as version 7 left it (version 8 is data only)
  Database db(path);
  EXPECT_EQ(db.schemaVersion(), Database::kSchemaVersion);
  EXPECT_EQ(SessionRepository(db).get(old_session).backend, "sim");
  EXPECT_EQ(SessionRepository(db).get(other_session).backend, "canopen");
  EXPECT_EQ(NewSession{}.backend, "sim");
}

}  // namespace
