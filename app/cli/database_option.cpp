#include "cli/database_option.hpp"

#include "cli/cli_support.hpp"

namespace ulel::app {
namespace {

constexpr const char* kCreatingCommands = "patient add, protocol add or import, session run, demo";

}  // namespace

void addDatabaseOption(QCommandLineParser& parser) {
  parser.addOption({"db", Cli::tr("Database file (default: %1).").arg(defaultDatabasePath()), "FILE"});
}

std::unique_ptr<Database> openDatabase(const QCommandLineParser& parser, DatabaseAccess access) {
  const QString path = parser.isSet("db") ? parser.value("db") : defaultDatabasePath();
  std::unique_ptr<Database> db;
  try {
    db = openStationDatabase(path, access);
  } catch (const StorageError& e) {
    if (e.code() == "storage.missing")
      throw UsageError(QT_TRANSLATE_NOOP(
                           "ulel::cli", "there is no database at '%1' (it is created by a command that adds data: %2)"),
                       {UiText(path), QString::fromLatin1(kCreatingCommands)});
    throw UsageError(e.message());
  } catch (const DatabaseError& e) {  // a newer schema, a foreign file: its coded error
    throw UsageError(e);
  }
  for (const auto id : db->interruptedOnOpen())
    printErr(Cli::tr("ulel: session %1 was cut short and is now marked interrupted\n").arg(id));
  return db;
}

std::unique_ptr<StationServices> openServices(const QCommandLineParser& parser, DatabaseAccess access) {
  return std::make_unique<StationServices>(openDatabase(parser, access));
}

void requireSoundDatabase(const Database& db) {
  try {
    checkSoundDatabase(db);
  } catch (const StorageError& e) {
    throw UsageError(e.message());
  }
}

}  // namespace ulel::app
