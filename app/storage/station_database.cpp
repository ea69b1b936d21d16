#include "storage/station_database.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <string>

#include "ulel/database/error.hpp"
#include "ulel/database/statement.hpp"

namespace ulel::app {
namespace {

/// Writable by this process and not marked read-only: root may write a 0444 file, but a
/// file its owner made read-only is treated as read-only all the same.
bool writableFile(const QString& path) {
  const QByteArray native = QFile::encodeName(path);
  struct stat st {};
  if (::stat(native.constData(), &st) != 0) return false;
  return (st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) != 0 && ::access(native.constData(), W_OK) == 0;
}

/// A message for the user: what is wrong with the file, no SQL.
StorageError describe(const QString& path, const database::DatabaseError& e) {
  const QString& p = path;
  switch (database::failureOf(e)) {
    case database::Failure::NotADatabase:
      return StorageError(
          "storage.not_a_database",
          QT_TRANSLATE_NOOP("ulel::storage",
                            "'%1' is not a ULEL database (it is not a database file at all); it was not modified"),
          {p});
    case database::Failure::Damaged:
      return StorageError("storage.damaged",
                          QT_TRANSLATE_NOOP("ulel::storage", "database '%1' is damaged; restore it from a backup"),
                          {p});
    case database::Failure::ReadOnly:
      return StorageError("storage.read_only",
                          QT_TRANSLATE_NOOP("ulel::storage", "database '%1' is read-only; this command writes to it"),
                          {p});
    case database::Failure::CannotOpen:
      return StorageError(
          "storage.cannot_open",
          QT_TRANSLATE_NOOP("ulel::storage", "cannot open database '%1' (check the path and its permissions)"), {p});
    case database::Failure::Locked:
      return StorageError("storage.locked",
                          QT_TRANSLATE_NOOP("ulel::storage", "database '%1' is locked by another process; try again"),
                          {p});
    case database::Failure::DiskFull:
      return StorageError("storage.disk_full", QT_TRANSLATE_NOOP("ulel::storage", "database '%1': the disk is full"),
                          {p});
    case database::Failure::IoError:
      return StorageError("storage.io_error", QT_TRANSLATE_NOOP("ulel::storage", "database '%1': input/output error"),
                          {p});
    default:
      return StorageError("storage.unusable", QT_TRANSLATE_NOOP("ulel::storage", "database '%1' cannot be used: %2"),
                          {p, QString::fromStdString(database::resultCodeText(e.sqliteCode()))});
  }
}

bool hasRunningSessions(database::Database& db) {
  database::Statement tables(db, "SELECT 1 FROM sqlite_schema WHERE type = 'table' AND name = 'sessions'");
  if (!tables.step()) return false;
  database::Statement q(db, "SELECT 1 FROM sessions WHERE status = 'running' LIMIT 1");
  return q.step();
}

/// Once login accounts exist every access to clinical data is audited, so even reading commands write
/// (the login and, for some, the access itself) to the audit trail.
bool hasLoginAccounts(database::Database& db) {
  database::Statement q(db, "SELECT 1 FROM therapists WHERE can_login = 1 LIMIT 1");
  return q.step();
}

std::unique_ptr<database::Database> openForWriting(const QString& path, bool create) {
  database::DatabaseOptions o;
  o.create_if_missing = create;
  return std::make_unique<database::Database>(path.toStdString(), o);
}

}  // namespace

QString defaultDatabasePath() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(QStringLiteral("ulel.db"));
}

std::unique_ptr<Database> openStationDatabase(const QString& path, DatabaseAccess access) {
  const std::string p = path.toStdString();
  const QFileInfo info(path);
  const UiText shown(path);
  if (info.exists() && !info.isFile())
    throw StorageError("storage.not_a_file",
                       QT_TRANSLATE_NOOP("ulel::storage", "'%1' is not a database file (it is not a regular file)"),
                       {shown});
  try {
    if (access == DatabaseAccess::Read) {
      if (!info.exists())
        throw StorageError("storage.missing", QT_TRANSLATE_NOOP("ulel::storage", "there is no database at '%1'"),
                           {shown});
      database::DatabaseOptions o;
      o.read_only = true;
      o.create_if_missing = false;
      auto db = std::make_unique<database::Database>(p, o);
      const bool stale = db->schemaVersion() < database::Database::kSchemaVersion;
      const bool audited = !stale && hasLoginAccounts(*db);
      if (!stale && !audited && !hasRunningSessions(*db)) return db;
      if (writableFile(path)) {
        db.reset();
        return openForWriting(path, false);
      }
      if (stale)
        throw StorageError(
            "storage.stale_read_only",
            QT_TRANSLATE_NOOP("ulel::storage",
                              "database '%1' has schema version %2, older than version %3 of this build, "
                              "and is read-only: it cannot be upgraded"),
            {shown, QString::number(db->schemaVersion()), QString::number(database::Database::kSchemaVersion)});
      if (audited)
        throw StorageError("storage.audited_read_only",
                           QT_TRANSLATE_NOOP("ulel::storage",
                                             "database '%1' is read-only, but it has accounts and every access to its "
                                             "clinical data is recorded in its audit trail; use a writable copy"),
                           {shown});
      return db;  // read-only, with a session row still 'running': shown as it is
    }
    if (info.exists() && !writableFile(path))
      throw StorageError(
          "storage.read_only",
          QT_TRANSLATE_NOOP("ulel::storage",
                            "database '%1' is read-only; this command writes to it (nothing was changed)"),
          {shown});
    if (!info.exists() && !QDir().mkpath(info.absolutePath()))
      throw StorageError("storage.no_directory",
                         QT_TRANSLATE_NOOP("ulel::storage", "cannot create the directory of the database '%1'"),
                         {shown});
    auto db = openForWriting(path, true);
    if (db->readOnly())
      throw StorageError(
          "storage.read_only",
          QT_TRANSLATE_NOOP("ulel::storage",
                            "database '%1' is read-only; this command writes to it (nothing was changed)"),
          {shown});
    return db;
  } catch (const database::DatabaseError& e) {
    // A newer schema or a foreign file: the database's own coded error says it best.
    if (dynamic_cast<const database::SchemaVersionError*>(&e) != nullptr ||
        dynamic_cast<const database::ForeignDatabaseError*>(&e) != nullptr)
      throw;
    throw describe(path, e);
  }
}

void checkSoundDatabase(const Database& db) {
  try {
    if (const auto problem = db.quickCheck())
      throw StorageError(
          "storage.damaged",
          QT_TRANSLATE_NOOP("ulel::storage",
                            "database '%1' is damaged (integrity check: %2); no session is started on it. "
                            "Restore it from a backup"),
          {QString::fromStdString(db.path()), QString::fromStdString(problem->substr(0, 200))});
  } catch (const database::DatabaseError& e) {
    throw StorageError(
        "storage.damaged",
        QT_TRANSLATE_NOOP("ulel::storage",
                          "database '%1' is damaged (%2); no session is started on it. Restore it from a backup"),
        {QString::fromStdString(db.path()), QString::fromStdString(database::resultCodeText(e.sqliteCode()))});
  }
}

}  // namespace ulel::app

namespace ulel::app {

std::unique_ptr<Database> openWorkerConnection(const std::string& path) {
  database::DatabaseOptions o;
  o.create_if_missing = false;
  o.mark_running_sessions_interrupted = false;  // the station's own connection did that
  return std::make_unique<database::Database>(path, o);
}

}  // namespace ulel::app
