#pragma once
// RAII prepared statement (sqlite3_stmt) with typed bind and column access.
// Bind indices are 1-based, column indices 0-based (SQLite's convention).
// Every failure throws DatabaseError with SQLite's message and the SQL text.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

struct sqlite3_stmt;

namespace ulel::database {

class Database;

class Statement {
 public:
  Statement(Database& db, std::string_view sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bindInt64(int index, std::int64_t value);
  Statement& bindDouble(int index, double value);
  Statement& bindText(int index, std::string_view value);
  Statement& bindBlob(int index, std::span<const std::byte> value);
  Statement& bindNull(int index);
  Statement& bindOptionalDouble(int index, const std::optional<double>& value);
  Statement& bindOptionalInt64(int index, const std::optional<std::int64_t>& value);
  Statement& bindOptionalText(int index, const std::optional<std::string>& value);

  /// Steps once: true if a row is available, false when done.
  bool step();
  /// Steps to completion, expecting no result rows (INSERT/UPDATE/DELETE).
  void run();
  /// Resets the statement and clears its bindings, ready to bind and run again.
  void reset();

  [[nodiscard]] bool isNull(int column) const;
  [[nodiscard]] std::int64_t columnInt64(int column) const;
  [[nodiscard]] double columnDouble(int column) const;
  [[nodiscard]] std::string columnText(int column) const;
  /// Valid until the next step()/reset().
  [[nodiscard]] std::span<const std::byte> columnBlob(int column) const;
  [[nodiscard]] std::optional<double> columnOptionalDouble(int column) const;
  [[nodiscard]] std::optional<std::int64_t> columnOptionalInt64(int column) const;
  [[nodiscard]] std::optional<std::string> columnOptionalText(int column) const;

 private:
  void check(int rc, const char* what) const;

  Database& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace ulel::database
