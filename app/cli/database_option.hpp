#pragma once
// The --db option every storage command shares, and opening the database.
#include <QCommandLineParser>
#include <QString>
#include <memory>

#include "ulel/database/database.hpp"

namespace ulel::app {

/// Adds "--db FILE" (default: the per-user data file).
void addDatabaseOption(QCommandLineParser& parser);
/// The per-user default: <AppDataLocation>/ulel.db, e.g. ~/.local/share/ulel/ulel.db.
[[nodiscard]] QString defaultDatabasePath();
/// Opens (creating and migrating if new) the database named by --db. A database with a newer
/// schema, or a file that is not a database, becomes a UsageError and is left untouched.
[[nodiscard]] std::unique_ptr<database::Database> openDatabase(const QCommandLineParser& parser);

}  // namespace ulel::app
