#pragma once
// The --db option every storage command shares, and opening the database through the storage
// service (storage/station_database.hpp), its refusals as UsageError.
#include <QCommandLineParser>
#include <QString>
#include <memory>

#include "storage/station_database.hpp"
#include "storage/station_services.hpp"

namespace ulel::app {

/// Adds "--db FILE" (default: the per-user data file, defaultDatabasePath()).
void addDatabaseOption(QCommandLineParser& parser);

/// Opens the database named by --db (openStationDatabase). Every refusal is a UsageError with a
/// message naming the problem, no SQL; the file is left untouched then. Prints the sessions the
/// opening marked interrupted.
[[nodiscard]] std::unique_ptr<Database> openDatabase(const QCommandLineParser& parser, DatabaseAccess access);
/// The services on the database named by --db (openDatabase()).
[[nodiscard]] std::unique_ptr<StationServices> openServices(const QCommandLineParser& parser, DatabaseAccess access);
/// Refuses (UsageError) a database that fails PRAGMA quick_check: a session never starts
/// writing into a damaged file.
void requireSoundDatabase(const Database& db);

}  // namespace ulel::app
