// `ulel audit list|export|verify`: the audit trail, for admins.
#include <QCommandLineParser>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QSaveFile>

#include "access/access_control.hpp"
#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/database_option.hpp"
#include "cli/login_option.hpp"
#include "text/enum_text.hpp"

namespace ulel::app {
namespace {

QString actorText(const database::AuditEntry& e) { return e.actor ? QString::fromStdString(*e.actor) : QString(); }

QJsonObject toJson(const database::AuditEntry& e) {
  return QJsonObject{{"id", static_cast<double>(e.id)},
                     {"at", QString::fromStdString(e.at)},
                     {"actor", e.actor ? QJsonValue(actorText(e)) : QJsonValue()},
                     {"action", QString::fromStdString(e.action)},
                     {"subject", QString::fromStdString(e.subject)},
                     {"details", QString::fromStdString(e.details)},
                     {"hash", QString::fromStdString(e.hash)}};
}

/// RFC 4180 field: quoted when it holds a comma, quote or line break.
QString csvField(const QString& s) {
  if (!s.contains(QLatin1Char(',')) && !s.contains(QLatin1Char('"')) && !s.contains(QLatin1Char('\n')) &&
      !s.contains(QLatin1Char('\r')))
    return s;
  QString q = s;
  q.replace(QStringLiteral("\""), QStringLiteral("\"\""));
  return QStringLiteral("\"%1\"").arg(q);
}

AuditFilter filterOf(const QCommandLineParser& p) {
  AuditFilter f;
  if (p.isSet("since")) f.since = p.value("since").toStdString();
  if (p.isSet("actor")) f.actor = p.value("actor").toStdString();
  return f;
}

std::vector<AuditEntry> entries(AuditService& audit, const Actor& by, const AuditFilter& f) {
  try {
    return audit.list(by, f);
  } catch (const ValidationError& e) {
    throw UsageError(e);
  }
}

int list(const QStringList& args) {
  QCommandLineParser p;
  addClinicalCommandOptions(p, Cli::tr("List the audit trail, oldest first (admins only)."));
  p.addOption({"since", Cli::tr("Only entries at or after this UTC date or time (YYYY-MM-DD[THH:MM...])."), "DATE"});
  p.addOption({"actor", Cli::tr("Only entries by this account."), "NAME"});
  p.addOption(
      {"json", Cli::tr("Print JSON: a list of objects with \"id\", \"at\", \"actor\", \"action\", \"subject\", ...")});
  parseArguments(p, QStringList{"ulel audit list"} + args);
  auto services = openServices(p, DatabaseAccess::Read);
  const auto rows = entries(services->audit(), authenticate(p, *services), filterOf(p));
  printRows(
      p.isSet("json"), rows, Cli::tr("no audit entries\n"), [](const AuditEntry& e) { return toJson(e); },
      [](const AuditEntry& e) {
        return QStringLiteral("%1  %2  %3  %4  %5%6\n")
            .arg(e.id, 6)
            .arg(QString::fromStdString(e.at))
            .arg(e.actor ? actorText(e) : QStringLiteral("-"), -14)
            .arg(QString::fromStdString(e.action), -20)
            .arg(QString::fromStdString(e.subject))
            .arg(e.details.empty() ? QString() : QStringLiteral("  (%1)").arg(QString::fromStdString(e.details)));
      });
  return 0;
}

int exportCsv(const QStringList& args) {
  QCommandLineParser p;
  addClinicalCommandOptions(
      p, Cli::tr("Export the audit trail as CSV (admins only): id, at, actor, therapist_id, action, subject, details,\n"
                 "prev_hash, hash. Prints the chain's head hash: keep it to check the trail later."));
  p.addOption({"out", Cli::tr("The CSV file to write."), "FILE"});
  p.addOption({"since", Cli::tr("Only entries at or after this UTC date or time."), "DATE"});
  p.addOption({"actor", Cli::tr("Only entries by this account."), "NAME"});
  parseArguments(p, QStringList{"ulel audit export"} + args);
  if (!p.isSet("out")) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--out FILE is required"));
  auto services = openServices(p, DatabaseAccess::Read);
  const Actor by = authenticate(p, *services);
  const auto rows = entries(services->audit(), by, filterOf(p));
  QString csv = QStringLiteral("id,at,actor,therapist_id,action,subject,details,prev_hash,hash\r\n");
  for (const auto& e : rows)
    csv += QStringList{QString::number(e.id),
                       QString::fromStdString(e.at),
                       csvField(actorText(e)),
                       e.therapist_id ? QString::number(*e.therapist_id) : QString(),
                       csvField(QString::fromStdString(e.action)),
                       csvField(QString::fromStdString(e.subject)),
                       csvField(QString::fromStdString(e.details)),
                       QString::fromStdString(e.prev_hash),
                       QString::fromStdString(e.hash)}
               .join(QLatin1Char(',')) +
           QStringLiteral("\r\n");
  QSaveFile out(p.value("out"));
  if (!out.open(QIODevice::WriteOnly) || out.write(csv.toUtf8()) < 0 || !out.commit())
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "cannot write '%1': %2"), {p.value("out"), out.errorString()});
  services->audit().recordExport(by, rows.size(), p.value("out").toStdString());
  const auto v = services->audit().verify(by);
  printOut(Cli::tr("exported %n entries to %1; chain head %2 (%3 entries)\n", nullptr, static_cast<int>(rows.size()))
               .arg(p.value("out"), QString::fromStdString(v.head_hash), QLocale().toString(v.entries)));
  return 0;
}

int verify(const QStringList& args) {
  QCommandLineParser p;
  addClinicalCommandOptions(
      p, Cli::tr("Recompute the audit trail's hash chain (admins only). Exit 0 if intact; 3 if rows were edited,\n"
                 "inserted or deleted, each listed."));
  parseArguments(p, QStringList{"ulel audit verify"} + args);
  auto services = openServices(p, DatabaseAccess::Read);
  const auto v = services->audit().verify(authenticate(p, *services));
  if (v.intact()) {
    printOut(Cli::tr("audit trail intact: %n entries, chain head %1\n", nullptr, static_cast<int>(v.entries))
                 .arg(QString::fromStdString(v.head_hash)));
    return 0;
  }
  printOut(Cli::tr("audit trail TAMPERED: %n problem(s) in %1 entries\n", nullptr, static_cast<int>(v.problems.size()))
               .arg(QLocale().toString(v.entries)));
  for (const auto& problem : v.problems)
    printOut(Cli::tr("  %1 at row %2: %3\n")
                 .arg(auditProblemText(problem.kind))
                 .arg(problem.row_id)
                 .arg(QString::fromStdString(problem.description)));
  return 3;
}

}  // namespace

int runAuditCommand(const QStringList& args) {
  return dispatchVerb(args, QT_TRANSLATE_NOOP("ulel::cli", "usage: ulel audit list|export|verify [options]"), "audit",
                      {{"list", list}, {"export", exportCsv}, {"verify", verify}});
}

}  // namespace ulel::app
