#pragma once
// The login options every command on clinical data shares, and reading passwords.
//
//   --user NAME        the account acting (required once the database has accounts)
//   --password-stdin   read the password from the first line of standard input
//   ULEL_PASSWORD      the password, for automation (when --password-stdin is not given)
//   otherwise          asked on the terminal, without echo
// Commands that set a password read the new one from the next line of standard input
// (with --password-stdin), or ULEL_NEW_PASSWORD, or ask twice on the terminal.
// One login per process: `ulel demo` runs several commands under one authorization.
#include <QCommandLineParser>
#include <QString>
#include <QStringList>
#include <initializer_list>
#include <string>

#include "access/access_control.hpp"
#include "storage/station_services.hpp"

namespace ulel::database {
class Database;
}

namespace ulel::app {

void addLoginOptions(QCommandLineParser& parser);

/// The options every command on clinical data shares: its description (UTF-8), --help, --db and
/// the login options.
void addClinicalCommandOptions(QCommandLineParser& parser, const QString& description);
/// A clinical command's parse: addClinicalCommandOptions, then `options`, then parseArguments of
/// `args` as `command` ("ulel protocol list").
void parseClinicalCommand(QCommandLineParser& parser, const char* command, const QStringList& args,
                          const QString& description, std::initializer_list<QCommandLineOption> options);

/// The actor of this command on db (setup mode, or the account logged in with --user), without
/// a permission check. Throws AccessError (exit 2): AuthenticationFailed with the one
/// login-failed message, or "--user is required".
[[nodiscard]] Actor authenticate(const QCommandLineParser& parser, database::Database& db);

/// The actor of this command on the services' database (setup mode, or the account logged in
/// with --user), without a permission check: each service checks its own. Throws like the one above.
[[nodiscard]] Actor authenticate(const QCommandLineParser& parser, StationServices& services);

/// Makes the following authenticate() calls of this process act as `actor` (without asking again).
void setProcessActor(const Actor& actor);

/// A new password as described above. Throws AccessError if none can be read.
[[nodiscard]] std::string readNewPassword(const QCommandLineParser& parser, const QString& prompt);

}  // namespace ulel::app
