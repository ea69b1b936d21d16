#include "ulel/database/statement.hpp"

#include <sqlite3.h>

#include <limits>

#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"

namespace ulel::database {

Statement::Statement(Database& db, std::string_view sql) : db_(db) {
  if (sql.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw DatabaseError("SQL statement too long");
  }
  const int rc = sqlite3_prepare_v2(db_.handle(), sql.data(), static_cast<int>(sql.size()), &stmt_, nullptr);
  if (rc != SQLITE_OK) checkSqlite(db_.handle(), rc, "preparing '" + std::string(sql) + "'");
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

void Statement::check(int rc, const char* what) const {
  if (rc == SQLITE_OK || rc == SQLITE_ROW || rc == SQLITE_DONE) return;
  const char* sql = sqlite3_sql(stmt_);
  checkSqlite(db_.handle(), rc, std::string(what) + " '" + (sql != nullptr ? sql : "") + "'");
}

Statement& Statement::bindInt64(int index, std::int64_t value) {
  check(sqlite3_bind_int64(stmt_, index, value), "binding");
  return *this;
}
Statement& Statement::bindDouble(int index, double value) {
  check(sqlite3_bind_double(stmt_, index, value), "binding");
  return *this;
}
Statement& Statement::bindText(int index, std::string_view value) {
  // A null data pointer would bind NULL; an empty view is the empty string.
  const char* data = value.data() != nullptr ? value.data() : "";
  check(sqlite3_bind_text64(stmt_, index, data, value.size(), SQLITE_TRANSIENT, SQLITE_UTF8), "binding");
  return *this;
}
Statement& Statement::bindBlob(int index, std::span<const std::byte> value) {
  // A zero-length blob must still be a BLOB, not NULL.
  static constexpr std::byte kEmpty{};
  const void* data = value.empty() ? &kEmpty : static_cast<const void*>(value.data());
  check(sqlite3_bind_blob64(stmt_, index, data, value.size(), SQLITE_TRANSIENT), "binding");
  return *this;
}
Statement& Statement::bindNull(int index) {
  check(sqlite3_bind_null(stmt_, index), "binding");
  return *this;
}
Statement& Statement::bindOptionalDouble(int index, const std::optional<double>& value) {
  return value ? bindDouble(index, *value) : bindNull(index);
}
Statement& Statement::bindOptionalInt64(int index, const std::optional<std::int64_t>& value) {
  return value ? bindInt64(index, *value) : bindNull(index);
}
Statement& Statement::bindOptionalText(int index, const std::optional<std::string>& value) {
  return value ? bindText(index, *value) : bindNull(index);
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  sqlite3_reset(stmt_);
  check(rc, "executing");
  return false;
}

void Statement::run() {
  while (step()) {
  }
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

bool Statement::isNull(int column) const { return sqlite3_column_type(stmt_, column) == SQLITE_NULL; }
std::int64_t Statement::columnInt64(int column) const { return sqlite3_column_int64(stmt_, column); }
double Statement::columnDouble(int column) const { return sqlite3_column_double(stmt_, column); }
std::string Statement::columnText(int column) const {
  const unsigned char* text = sqlite3_column_text(stmt_, column);
  const int n = sqlite3_column_bytes(stmt_, column);
  return text != nullptr ? std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(n))
                         : std::string();
}
std::span<const std::byte> Statement::columnBlob(int column) const {
  const void* data = sqlite3_column_blob(stmt_, column);
  const int n = sqlite3_column_bytes(stmt_, column);
  if (data == nullptr || n <= 0) return {};
  return {static_cast<const std::byte*>(data), static_cast<std::size_t>(n)};
}
std::optional<double> Statement::columnOptionalDouble(int column) const {
  if (isNull(column)) return std::nullopt;
  return columnDouble(column);
}
std::optional<std::int64_t> Statement::columnOptionalInt64(int column) const {
  if (isNull(column)) return std::nullopt;
  return columnInt64(column);
}
std::optional<std::string> Statement::columnOptionalText(int column) const {
  if (isNull(column)) return std::nullopt;
  return columnText(column);
}

}  // namespace ulel::database
