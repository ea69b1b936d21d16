#include "cli/login_option.hpp"

#include <termios.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

#include "cli/cli_support.hpp"
#include "cli/database_option.hpp"

namespace ulel::app {
namespace {

// One login per process (see the header): the actor, once authenticated.
std::optional<Actor>& processActor() {
  static std::optional<Actor> actor;
  return actor;
}

/// Next line of standard input without the line end; nullopt at end of input.
std::optional<std::string> stdinLine() {
  std::string line;
  if (!std::getline(std::cin, line)) return std::nullopt;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

/// Asks on the terminal with echo off. nullopt if standard input is not a terminal.
std::optional<std::string> terminalLine(const QString& prompt) {
  if (isatty(STDIN_FILENO) == 0) return std::nullopt;
  printErr(prompt);
  termios saved{};
  const bool have_termios = tcgetattr(STDIN_FILENO, &saved) == 0;
  if (have_termios) {
    termios quiet = saved;
    quiet.c_lflag &= ~static_cast<tcflag_t>(ECHO);
    quiet.c_lflag |= ECHONL;
    tcsetattr(STDIN_FILENO, TCSAFLUSH, &quiet);
  }
  std::optional<std::string> line = stdinLine();
  if (have_termios) tcsetattr(STDIN_FILENO, TCSAFLUSH, &saved);
  return line;
}

std::string loginPassword(const QCommandLineParser& p, const QString& user) {
  if (p.isSet("password-stdin")) {
    auto line = stdinLine();
    if (!line) throw AccessError(QT_TRANSLATE_NOOP("AccessControl", "--password-stdin: no password on standard input"));
    return *line;
  }
  if (const char* env = std::getenv("ULEL_PASSWORD"); env != nullptr) return env;
  auto line = terminalLine(QCoreApplication::translate("ulel::cli", "Password for %1: ").arg(user));
  if (!line)
    throw AccessError(QT_TRANSLATE_NOOP("AccessControl",
                                        "no password: run in a terminal, or give --password-stdin or ULEL_PASSWORD"));
  return *line;
}

Actor authenticateWith(const QCommandLineParser& p, AccessControl& access) {
  if (!processActor()) {
    const bool required = access.loginRequired();
    if (!required && p.isSet("user")) {
      throw AccessError(QT_TRANSLATE_NOOP("AccessControl",
                                          "this database has no accounts yet: create the first admin with 'ulel "
                                          "therapist add --username NAME --role admin'"));
    }
    if (required && !p.isSet("user"))
      throw AccessError(QT_TRANSLATE_NOOP("AccessControl", "this database has accounts: --user NAME is required"));
    processActor() =
        required ? access.login(p.value("user").toStdString(), loginPassword(p, p.value("user"))) : Actor::setupMode();
  }
  return *processActor();
}

}  // namespace

void addLoginOptions(QCommandLineParser& parser) {
  parser.addOption({"user", Cli::tr("Log in as this account (required once the database has accounts)."), "NAME"});
  parser.addOption({"password-stdin", Cli::tr("Read the password from standard input (first line).")});
}

void addClinicalCommandOptions(QCommandLineParser& parser, const QString& description) {
  parser.setApplicationDescription(description);
  parser.addHelpOption();
  addDatabaseOption(parser);
  addLoginOptions(parser);
}

void parseClinicalCommand(QCommandLineParser& parser, const char* command, const QStringList& args,
                          const QString& description, std::initializer_list<QCommandLineOption> options) {
  addClinicalCommandOptions(parser, description);
  for (const QCommandLineOption& o : options) parser.addOption(o);
  parseArguments(parser, QStringList{QString::fromLatin1(command)} + args);
}

void setProcessActor(const Actor& actor) { processActor() = actor; }

Actor authenticate(const QCommandLineParser& p, database::Database& db) {
  AccessControl access(db);
  return authenticateWith(p, access);
}

Actor authenticate(const QCommandLineParser& p, StationServices& services) {
  return authenticateWith(p, services.access());
}

std::string readNewPassword(const QCommandLineParser& p, const QString& prompt) {
  if (p.isSet("password-stdin")) {
    auto line = stdinLine();
    if (!line)
      throw AccessError(QT_TRANSLATE_NOOP("AccessControl", "--password-stdin: no new password on standard input"));
    return *line;
  }
  if (const char* env = std::getenv("ULEL_NEW_PASSWORD"); env != nullptr) return env;
  auto first = terminalLine(prompt);
  if (!first)
    throw AccessError(QT_TRANSLATE_NOOP(
        "AccessControl", "no new password: run in a terminal, or give --password-stdin or ULEL_NEW_PASSWORD"));
  auto again = terminalLine(QCoreApplication::translate("ulel::cli", "Repeat it: "));
  if (!again || *again != *first)
    throw AccessError(QT_TRANSLATE_NOOP("AccessControl", "the two passwords differ; nothing was changed"));
  return *first;
}

}  // namespace ulel::app
