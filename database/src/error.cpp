#include "ulel/database/error.hpp"

#include <sqlite3.h>

namespace ulel::database {

Failure failureOf(const DatabaseError& error) noexcept {
  switch (error.sqliteCode() & 0xff) {
    case SQLITE_NOTADB:
      return Failure::NotADatabase;
    case SQLITE_CORRUPT:
      return Failure::Damaged;
    case SQLITE_READONLY:
      return Failure::ReadOnly;
    case SQLITE_CANTOPEN:
      return Failure::CannotOpen;
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
      return Failure::Locked;
    case SQLITE_FULL:
      return Failure::DiskFull;
    case SQLITE_IOERR:
      return Failure::IoError;
    case SQLITE_CONSTRAINT:
      return Failure::Constraint;
    default:
      return Failure::Other;
  }
}

std::string resultCodeText(int sqlite_code) { return sqlite3_errstr(sqlite_code); }

}  // namespace ulel::database
