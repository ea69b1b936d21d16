#pragma once
// Exceptions thrown by ulel::database. Every message names what was wrong
// (field, bound, identifier) and, for SQLite failures, carries SQLite's own
// message and extended result code. Each is a CodedError (ulel/error.hpp): a stable code
// such as "database.not_found.patient" {id} or "database.schema.newer" {path, version,
// supported}, for front ends to translate; "database.failure" {message} where no finer code
// applies (an SQLite failure, "database.sqlite" {message, sqlite_code}).
#include <string>
#include <utility>
#include <vector>

#include "ulel/error.hpp"

namespace ulel::database {

/// Any storage failure. sqliteCode() is SQLite's extended result code (0 if the error is not from SQLite).
class DatabaseError : public CodedError {
 public:
  explicit DatabaseError(const std::string& message, int sqlite_code = 0)
      : CodedError(sqlite_code != 0 ? "database.sqlite" : "database.failure", plainParams(message, sqlite_code),
                   message),
        sqlite_code_(sqlite_code) {}
  DatabaseError(std::string code, std::vector<ErrorParam> params, const std::string& message, int sqlite_code = 0)
      : CodedError(std::move(code), std::move(params), message), sqlite_code_(sqlite_code) {}
  [[nodiscard]] int sqliteCode() const noexcept { return sqlite_code_; }

 private:
  static std::vector<ErrorParam> plainParams(const std::string& message, int sqlite_code) {
    std::vector<ErrorParam> params;
    params.push_back({"message", message});
    if (sqlite_code != 0) params.push_back({"sqlite_code", std::int64_t{sqlite_code}});
    return params;
  }
  int sqlite_code_;
};

/// The file's schema (PRAGMA user_version) is newer than this build knows; the file was not modified.
class SchemaVersionError : public DatabaseError {
 public:
  using DatabaseError::DatabaseError;
};

/// The file is an SQLite database of another application (its application_id is not ULEL's,
/// or it has tables and no ULEL schema); it was not modified.
class ForeignDatabaseError : public DatabaseError {
 public:
  using DatabaseError::DatabaseError;
};

/// A row looked up by id / identifier / username does not exist.
class NotFoundError : public DatabaseError {
 public:
  using DatabaseError::DatabaseError;
};

/// A UNIQUE or FOREIGN KEY constraint refused the write (duplicate identifier, unknown patient, ...).
class ConstraintError : public DatabaseError {
 public:
  using DatabaseError::DatabaseError;
};

/// Input refused before anything was written (negative height, NaN, empty name, ...).
class ValidationError : public DatabaseError {
 public:
  using DatabaseError::DatabaseError;
};

/// What a DatabaseError is about, from its SQLite result code, for a user-facing message.
enum class Failure { NotADatabase, Damaged, ReadOnly, CannotOpen, Locked, DiskFull, IoError, Constraint, Other };
[[nodiscard]] Failure failureOf(const DatabaseError& error) noexcept;
/// SQLite's short English text for a result code ("database disk image is malformed").
[[nodiscard]] std::string resultCodeText(int sqlite_code);

}  // namespace ulel::database
