#pragma once
// Opening the station's database: the one function the command line and the GUI use (a
// server database can be added behind it later). Refusals are StorageError, with a message
// naming the problem and no SQL; the file is left untouched then.
#include <QString>
#include <memory>

#include "storage/storage_error.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"

namespace ulel::app {

/// The database connection the services work on (re-exported: front ends include this header,
/// never ulel/database/).
using Database = database::Database;
using DatabaseError = database::DatabaseError;
using NotFoundError = database::NotFoundError;
using ValidationError = database::ValidationError;

enum class DatabaseAccess {
  /// Reading only (list, show, export, report): the file must exist (nothing is created, not
  /// even its directory). Opened read-only, so a read-only copy can be read; a writable file
  /// with an older schema, or with sessions still marked running, is reopened for writing to
  /// upgrade it and mark dead sessions interrupted; so is a database with login accounts, where
  /// every access is written to the audit trail (a read-only file with accounts is refused).
  Read,
  /// Creating data: the file and its directory are created if missing; a read-only file is refused.
  Write,
};

/// The per-user default: <AppDataLocation>/ulel.db, e.g. ~/.local/share/ulel/ulel.db.
[[nodiscard]] QString defaultDatabasePath();

/// Opens the station's file database at `path`. Throws StorageError: no database there (Read),
/// not a ULEL database, a newer schema, not an SQLite file, damaged, read-only (Write), locked.
/// The sessions it marked interrupted are in Database::interruptedOnOpen().
[[nodiscard]] std::unique_ptr<Database> openStationDatabase(const QString& path, DatabaseAccess access);

/// Throws StorageError for a database that fails PRAGMA quick_check: a session never starts
/// writing into a damaged file.
void checkSoundDatabase(const Database& db);

/// A second connection to the file of `db` (a worker thread's own): the file must exist, and
/// running sessions are left as they are (the first connection marked the dead ones).
[[nodiscard]] std::unique_ptr<Database> openWorkerConnection(const std::string& path);

}  // namespace ulel::app
