#include "ulel/database/database.hpp"

#include <sqlite3.h>

#include <cstdio>
#include <utility>

#include "audit_sql.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/schema.hpp"
#include "ulel/database/session_lease.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/database/transaction.hpp"

namespace ulel::database {

void checkSqlite(sqlite3* db, int rc, const std::string& context) {
  if (rc == SQLITE_OK || rc == SQLITE_ROW || rc == SQLITE_DONE) return;
  const int extended = db != nullptr ? sqlite3_extended_errcode(db) : rc;
  const std::string message = context + ": " + (db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc));
  if ((extended & 0xff) == SQLITE_CONSTRAINT) throw ConstraintError(message, extended);
  throw DatabaseError(message, extended);
}

namespace {

/// The first column of the first row of a one-row query (a PRAGMA, a count).
std::int64_t readInteger(sqlite3* db, const char* sql) {
  sqlite3_stmt* stmt = nullptr;
  checkSqlite(db, sqlite3_prepare_v2(db, sql, -1, &stmt, nullptr), std::string("reading ") + sql);
  const int rc = sqlite3_step(stmt);
  const std::int64_t value = rc == SQLITE_ROW ? sqlite3_column_int64(stmt, 0) : -1;
  sqlite3_finalize(stmt);
  if (rc != SQLITE_ROW) checkSqlite(db, rc, std::string("reading ") + sql);
  return value;
}

int readUserVersion(sqlite3* db) { return static_cast<int>(readInteger(db, "PRAGMA user_version")); }

}  // namespace

Database::Database(const std::string& path, const DatabaseOptions& options) : path_(path) {
  int flags = (options.read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE) | SQLITE_OPEN_NOMUTEX;
  if (options.create_if_missing && !options.read_only) flags |= SQLITE_OPEN_CREATE;
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message =
        "cannot open database '" + path + "': " + (db_ != nullptr ? sqlite3_errmsg(db_) : sqlite3_errstr(rc));
    close();
    throw DatabaseError(message, rc);
  }
  try {
    sqlite3_extended_result_codes(db_, 1);
    sqlite3_busy_timeout(db_, static_cast<int>(options.busy_timeout.count()));
    detail::registerAuditFunctions(db_);  // the audit triggers and migration 6 call ulel_audit_hash
    // Read-only check first: a newer schema is refused before anything is written.
    const int version = readUserVersion(db_);
    if (version > kSchemaVersion) {
      throw SchemaVersionError(
          "database.schema.newer",
          {{"path", path}, {"version", std::int64_t{version}}, {"supported", std::int64_t{kSchemaVersion}}},
          "database '" + path + "' has schema version " + std::to_string(version) + ", newer than version " +
              std::to_string(kSchemaVersion) +
              " supported by this build; it was not modified (update the application)");
    }
    if (version < 0)
      throw DatabaseError("database.schema.negative", {{"path", path}, {"version", std::int64_t{version}}},
                          "database '" + path + "' has an invalid negative schema version");
    checkApplicationId(version, options.read_only);
    if (options.read_only) {  // as it is: an older schema is not upgraded (schemaVersion() tells)
      execute("PRAGMA foreign_keys = ON");
      return;
    }
    execute("PRAGMA foreign_keys = ON");
    {
      Statement fk(*this, "PRAGMA foreign_keys");
      if (!fk.step() || fk.columnInt64(0) != 1) throw DatabaseError("SQLite refused to enable foreign keys");
    }
    if (path != ":memory:" && !path.empty()) {
      Statement wal(*this, "PRAGMA journal_mode = WAL");
      if (!wal.step() || wal.columnText(0) != "wal") {
        throw DatabaseError("database '" + path + "': cannot switch to WAL journal mode");
      }
    }
    execute(options.synchronous == Synchronous::Full ? "PRAGMA synchronous = FULL" : "PRAGMA synchronous = NORMAL");
    migrate();
    if (options.mark_running_sessions_interrupted) markInterruptedSessions();
  } catch (...) {
    close();
    throw;
  }
}

Database::~Database() { close(); }

Database::Database(Database&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)),
      path_(std::move(other.path_)),
      interrupted_(std::move(other.interrupted_)) {}

Database& Database::operator=(Database&& other) noexcept {
  if (this != &other) {
    close();
    db_ = std::exchange(other.db_, nullptr);
    path_ = std::move(other.path_);
    interrupted_ = std::move(other.interrupted_);
  }
  return *this;
}

void Database::close() noexcept {
  if (db_ != nullptr) {
    sqlite3_close_v2(db_);
    db_ = nullptr;
  }
}

void Database::execute(const std::string& sql) {
  char* error = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error);
  if (rc != SQLITE_OK) {
    std::string message = "SQL failed: ";
    message += error != nullptr ? error : sqlite3_errstr(rc);
    sqlite3_free(error);
    const int extended = sqlite3_extended_errcode(db_);
    if ((extended & 0xff) == SQLITE_CONSTRAINT) throw ConstraintError(message, extended);
    throw DatabaseError(message, extended);
  }
}

int Database::schemaVersion() const { return readUserVersion(db_); }
bool Database::readOnly() const { return sqlite3_db_readonly(db_, "main") == 1; }

std::optional<std::string> Database::quickCheck() const {
  sqlite3_stmt* stmt = nullptr;
  checkSqlite(db_, sqlite3_prepare_v2(db_, "PRAGMA quick_check(5)", -1, &stmt, nullptr), "PRAGMA quick_check");
  std::string findings;
  int rc = SQLITE_OK;
  while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
    const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
    const std::string line = text != nullptr ? text : "";
    if (line == "ok") continue;
    findings += (findings.empty() ? "" : "; ") + line;
  }
  const int extended = sqlite3_extended_errcode(db_);
  sqlite3_finalize(stmt);
  // A file damaged badly enough makes the check itself fail (SQLITE_CORRUPT, SQLITE_NOTADB).
  if (rc != SQLITE_DONE) {
    if ((extended & 0xff) == SQLITE_CORRUPT || (extended & 0xff) == SQLITE_NOTADB)
      return std::string(sqlite3_errstr(rc));
    checkSqlite(db_, rc, "PRAGMA quick_check");
  }
  if (findings.empty()) return std::nullopt;
  return findings;
}

void Database::checkApplicationId(int user_version, bool read_only) {
  const auto id = static_cast<std::int32_t>(readInteger(db_, "PRAGMA application_id"));
  if (id == kApplicationId) return;
  char hex[16];
  std::snprintf(hex, sizeof hex, "0x%08X", static_cast<unsigned>(id));
  const std::string refused = "database '" + path_ + "' is not a ULEL database";
  const std::string untouched = "; it was not modified";
  if (id != 0)
    throw ForeignDatabaseError("database.foreign.application_id",
                               {{"path", path_}, {"application_id", std::string(hex)}},
                               refused + " (its application_id is " + hex + ")" + untouched);
  const std::int64_t tables = readInteger(db_, "SELECT count(*) FROM sqlite_schema");
  if (tables == 0 && user_version == 0) {  // a new, empty file: ULEL's from now on
    if (!read_only) execute("PRAGMA application_id = " + std::to_string(kApplicationId));
    return;
  }
  // A ULEL database from before application_id was set: schema version >= 1 and the tables
  // of migration 1. Adopted (marked) when opened for writing.
  const std::int64_t ulel_tables = readInteger(db_,
                                               "SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND name IN "
                                               "('therapists', 'patients', 'protocols', 'audit_log')");
  if (user_version >= 1 && ulel_tables == 4) {
    if (!read_only) execute("PRAGMA application_id = " + std::to_string(kApplicationId));
    return;
  }
  throw ForeignDatabaseError("database.foreign.tables", {{"path", path_}},
                             refused + " (it holds tables of another application)" + untouched);
}
std::int64_t Database::lastInsertRowId() const { return sqlite3_last_insert_rowid(db_); }
int Database::changes() const { return sqlite3_changes(db_); }
bool Database::inTransaction() const { return sqlite3_get_autocommit(db_) == 0; }

void Database::migrate() {
  for (const Migration& m : schemaMigrations()) {
    if (m.version <= readUserVersion(db_)) continue;
    Transaction tx(*this);
    // Re-read inside the write lock: another connection may have migrated meanwhile.
    if (m.version <= readUserVersion(db_)) continue;
    try {
      execute(m.sql);
      execute("PRAGMA user_version = " + std::to_string(m.version));
    } catch (const DatabaseError& e) {
      throw DatabaseError(
          "database.migration.failed",
          {{"version", std::int64_t{m.version}}, {"description", std::string(m.description)}, {"message", e.what()}},
          "schema migration " + std::to_string(m.version) + " (" + m.description + ") failed: " + e.what(),
          e.sqliteCode());
    }
    tx.commit();
  }
}

void Database::markInterruptedSessions() {
  interrupted_.clear();
  // Running sessions whose owner is gone: nobody holds their lease (session_lease.hpp).
  auto ownerless = [this] {
    std::vector<std::pair<std::int64_t, double>> found;
    Statement q(*this, "SELECT id, COALESCE(last_sample_t_s, 0) FROM sessions WHERE status = 'running'");
    while (q.step()) {
      if (!SessionLease::isHeld(path_, q.columnInt64(0))) found.emplace_back(q.columnInt64(0), q.columnDouble(1));
    }
    return found;
  };
  // A read first, so that opening the database while sessions record takes no write lock.
  if (ownerless().empty()) return;
  // Again under the write lock: a recorder finishes (or a new session takes its lease) in a
  // transaction of its own, so the rows and their leases cannot change while this one runs.
  Transaction tx(*this);
  const auto running = ownerless();
  Statement update(*this,
                   "UPDATE sessions SET status = 'interrupted', duration_s = ?2, "
                   "ended_at = strftime('%Y-%m-%dT%H:%M:%fZ', started_at, printf('%+.3f seconds', ?2)) "
                   "WHERE id = ?1 AND status = 'running'");
  Statement event(*this,
                  "INSERT INTO session_events (session_id, t_s, kind, message) VALUES (?1, ?2, 'info', "
                  "'session interrupted: the recorder stopped without finishing; kept up to the last commit')");
  for (const auto& [id, last_t_s] : running) {
    update.bindInt64(1, id).bindDouble(2, last_t_s).run();
    update.reset();
    event.bindInt64(1, id).bindDouble(2, last_t_s).run();
    event.reset();
  }
  tx.commit();
  for (const auto& r : running) interrupted_.push_back(r.first);
}

}  // namespace ulel::database
