// `ulel therapist add|list|disable|enable|passwd|policy`: accounts. The rules (first admin,
// admins only, own password) are AccessControl's; this file only parses and prints.
#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>

#include "access/access_control.hpp"
#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/database_option.hpp"
#include "cli/login_option.hpp"
#include "text/enum_text.hpp"
#include "text/local_format.hpp"

namespace ulel::app {
namespace {

QString requiredValue(const QCommandLineParser& p, const char* option) {
  if (!p.isSet(QString::fromLatin1(option)))
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--%1 is required"), {QString::fromLatin1(option)});
  return p.value(QString::fromLatin1(option));
}

/// Storage refusals (bad username or password, duplicate, unknown account) are the user's input.
template <typename F>
void asUsage(F&& f) {
  try {
    f();
  } catch (const database::ValidationError& e) {
    throw UsageError(e);
  } catch (const database::ConstraintError& e) {
    throw UsageError(e);
  } catch (const database::NotFoundError& e) {
    throw UsageError(e);
  }
}

QString status(const database::Therapist& t) {
  if (!t.can_login) return QStringLiteral("system (no login)");
  if (!t.active) return QStringLiteral("disabled");
  if (t.locked_until) return QStringLiteral("locked until %1").arg(QString::fromStdString(*t.locked_until));
  return QStringLiteral("active");
}

/// The status in the user's language, for the table (JSON keeps status()'s stable words).
QString statusText(const database::Therapist& t) {
  if (!t.can_login) return Cli::tr("system (no login)");
  if (!t.active) return Cli::tr("disabled", "account status");
  if (t.locked_until) return Cli::tr("locked until %1").arg(localDateTime(*t.locked_until));
  return Cli::tr("active", "account status");
}

int add(const QStringList& args) {
  QCommandLineParser p;
  addClinicalCommandOptions(
      p, Cli::tr("Create an account. The first account of a database must be an admin and needs no login;\n"
                 "afterwards only an admin (--user) creates accounts. The new password (at least 10 characters,\n"
                 "not the username) is asked twice on the terminal, or read from the next line of standard input\n"
                 "with --password-stdin (after the admin's own password), or from ULEL_NEW_PASSWORD."));
  p.addOption({"username", Cli::tr("Login name: 1..64 of a-z 0-9 . _ -"), "NAME"});
  p.addOption({"name", Cli::tr("Display name (default: the username)."), "TEXT"});
  p.addOption({"role", Cli::tr("therapist or admin."), "ROLE", "therapist"});
  parseArguments(p, QStringList{"ulel therapist add"} + args);
  const QString username = requiredValue(p, "username");
  const auto role = roleFromText(p.value("role").toStdString());
  if (!role)
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--role expects therapist or admin, got '%1'"), {p.value("role")});
  auto services = openServices(p, DatabaseAccess::Write);
  AccountService& accounts = services->accounts();
  const Actor by = authenticate(p, *services);
  accounts.requireMayAdd(by, username.toStdString(), *role);  // before asking for a password
  NewAccount a{username.toStdString(), (p.isSet("name") ? p.value("name") : username).toStdString(),
               readNewPassword(p, Cli::tr("New password for %1: ").arg(username)), *role};
  asUsage([&] { accounts.add(by, a); });
  printOut((*role == Role::Admin ? Cli::tr("added admin %1\n") : Cli::tr("added therapist %1\n")).arg(username));
  return 0;
}

int list(const QStringList& args) {
  QCommandLineParser p;
  parseClinicalCommand(
      p, "ulel therapist list", args, Cli::tr("List the accounts (admins only)."),
      {{"json", Cli::tr("Print JSON: a list of objects with \"username\", \"role\", \"status\", ...")}});
  auto services = openServices(p, DatabaseAccess::Read);
  const Actor by = authenticate(p, *services);
  const auto accounts = services->accounts().list(by);
  printRows(
      p.isSet("json"), accounts, Cli::tr("no accounts\n"),
      [](const auto& t) {
        return QJsonObject{
            {"username", QString::fromStdString(t.username)},
            {"name", QString::fromStdString(t.display_name)},
            {"role", QString::fromLatin1(database::toText(t.role))},
            {"active", t.active},
            {"can_login", t.can_login},
            {"locked_until", t.locked_until ? QJsonValue(QString::fromStdString(*t.locked_until)) : QJsonValue()},
            {"status", status(t)},
            {"created_at", QString::fromStdString(t.created_at)}};
      },
      [](const auto& t) {
        return QStringLiteral("%1  %2  %3  %4\n")
            .arg(QString::fromStdString(t.username), -16)
            .arg(roleText(t.role), -9)
            .arg(statusText(t), -20)
            .arg(QString::fromStdString(t.display_name));
      });
  return 0;
}

int setActive(const QStringList& args, bool active) {
  QCommandLineParser p;
  addClinicalCommandOptions(p, active ? Cli::tr("Re-enable an account and clear its lock (admins only).")
                                      : Cli::tr("Disable an account (admins only)."));
  p.addOption({"username", Cli::tr("The account."), "NAME"});
  parseArguments(p, QStringList{active ? "ulel therapist enable" : "ulel therapist disable"} + args);
  const QString username = requiredValue(p, "username");
  auto services = openServices(p, DatabaseAccess::Write);
  const Actor by = authenticate(p, *services);
  asUsage([&] { services->accounts().setActive(by, username.toStdString(), active); });
  printOut((active ? Cli::tr("enabled %1\n") : Cli::tr("disabled %1\n")).arg(username));
  return 0;
}

int passwd(const QStringList& args) {
  QCommandLineParser p;
  addClinicalCommandOptions(
      p, Cli::tr("Change your own password, or (admins) set another account's with --username. The new password\n"
                 "is read like for 'therapist add'."));
  p.addOption({"username", Cli::tr("The account (default: --user)."), "NAME"});
  parseArguments(p, QStringList{"ulel therapist passwd"} + args);
  auto services = openServices(p, DatabaseAccess::Write);
  AccountService& accounts = services->accounts();
  if (!accounts.loginRequired()) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "this database has no accounts yet"));
  const Actor by = authenticate(p, *services);
  const QString username = p.isSet("username") ? p.value("username") : p.value("user");
  accounts.requireMaySetPassword(by, username.toStdString());  // before asking for it
  const std::string password = readNewPassword(p, Cli::tr("New password for %1: ").arg(username));
  asUsage([&] { accounts.setPassword(by, username.toStdString(), password); });
  printOut(Cli::tr("password of %1 changed\n").arg(username));
  return 0;
}

int policy(const QStringList& args) {
  QCommandLineParser p;
  addClinicalCommandOptions(
      p, Cli::tr("Show or (admins) set the lockout rule: lock an account after N wrong passwords for M minutes."));
  p.addOption({"max-failures", Cli::tr("Wrong passwords in a row that lock the account (1..100)."), "N"});
  p.addOption({"lockout-minutes", Cli::tr("How long the lock lasts (1..1440)."), "M"});
  parseArguments(p, QStringList{"ulel therapist policy"} + args);
  auto services = openServices(p, DatabaseAccess::Write);
  const Actor by = authenticate(p, *services);
  AccountService& accounts = services->accounts();
  AccountPolicy pol = accounts.policy(by);
  if (p.isSet("max-failures") || p.isSet("lockout-minutes")) {
    if (p.isSet("max-failures"))
      pol.max_failed_logins = static_cast<int>(parseInteger(p.value("max-failures"), "max-failures"));
    if (p.isSet("lockout-minutes"))
      pol.lockout = std::chrono::minutes(parseInteger(p.value("lockout-minutes"), "lockout-minutes"));
    asUsage([&] { accounts.setPolicy(by, pol); });
  }
  printOut(Cli::tr("lock after %n wrong passwords for %1 min\n", nullptr, pol.max_failed_logins)
               .arg(QLocale().toString(static_cast<double>(pol.lockout.count()) / 60.0)));
  return 0;
}

}  // namespace

int runTherapistCommand(const QStringList& args) {
  return dispatchVerb(
      args, QT_TRANSLATE_NOOP("ulel::cli", "usage: ulel therapist add|list|disable|enable|passwd|policy [options]"),
      "therapist",
      {{"add", add},
       {"list", list},
       {"disable", [](const QStringList& rest) { return setActive(rest, false); }},
       {"enable", [](const QStringList& rest) { return setActive(rest, true); }},
       {"passwd", passwd},
       {"policy", policy}});
}

}  // namespace ulel::app
