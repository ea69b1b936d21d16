#include "cli/database_option.hpp"

#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include "cli/cli_support.hpp"
#include "ulel/database/error.hpp"

namespace ulel::app {

void addDatabaseOption(QCommandLineParser& parser) {
  parser.addOption({"db", QStringLiteral("Database file (default: %1).").arg(defaultDatabasePath()), "FILE"});
}

QString defaultDatabasePath() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(QStringLiteral("ulel.db"));
}

std::unique_ptr<database::Database> openDatabase(const QCommandLineParser& parser) {
  const QString path = parser.isSet("db") ? parser.value("db") : defaultDatabasePath();
  const QString dir = QFileInfo(path).absolutePath();
  if (!QDir().mkpath(dir)) throw UsageError("cannot create the directory of the database '" + path.toStdString() + "'");
  try {
    auto db = std::make_unique<database::Database>(path.toStdString());
    for (const auto id : db->interruptedOnOpen())
      printErr(QStringLiteral("ulel: session %1 was cut short and is now marked interrupted\n").arg(id));
    return db;
  } catch (const database::DatabaseError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace ulel::app
