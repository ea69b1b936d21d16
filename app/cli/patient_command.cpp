// `ulel patient add|edit|archive|restore|list|show`.
#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <cmath>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/database_option.hpp"
#include "cli/login_option.hpp"
#include "cli/patient_changes_command.hpp"
#include "cli/patient_json.hpp"
#include "cli/patient_options.hpp"
#include "cli/terminal_text.hpp"
#include "text/enum_text.hpp"
#include "text/joint_text.hpp"
#include "text/local_format.hpp"
#include "ulel/angles.hpp"

namespace ulel::app {
namespace {

QString describe(const PatientRecord& p) {
  const auto& d = p.data;
  const QLocale locale;
  QString t = QStringLiteral("%1  %2\n").arg(escapeForTerminal(d.identifier), escapeForTerminal(d.name));
  if (d.birth_date) t += Cli::tr("  born          %1\n").arg(localDate(*d.birth_date));
  t += Cli::tr("  sex           %1\n").arg(sexText(d.sex));
  if (d.height_m) t += Cli::tr("  height        %1 m\n").arg(locale.toString(*d.height_m, 'f', 2));
  if (d.mass_kg) t += Cli::tr("  mass          %1 kg\n").arg(locale.toString(*d.mass_kg, 'f', 1));
  t += Cli::tr("  affected side %1\n").arg(affectedSideText(d.affected_side));
  for (int j = 0; j < kJoints; ++j) {
    const auto& r = d.prescribed_range[static_cast<size_t>(j)];
    if (r)
      t += Cli::tr("  %1 range %2° to %3°\n")
               .arg(jointLabel(j), -8)
               .arg(locale.toString(r->min_rad * kDegPerRad, 'f', 1), locale.toString(r->max_rad * kDegPerRad, 'f', 1));
  }
  const Vec3 thr = session::spasmThresholds_Nm(d.spasm_sensitivity);
  t += Cli::tr("  spasm sensitivity %1 (thresholds shoulder/elbow/wrist %2/%3/%4 N·m)\n")
           .arg(spasmSensitivityText(d.spasm_sensitivity), locale.toString(thr[0], 'f', 1),
                locale.toString(thr[1], 'f', 1), locale.toString(thr[2], 'f', 1));
  if (!d.notes.empty()) t += Cli::tr("  notes         %1\n").arg(escapeForTerminal(d.notes));
  if (p.archived())
    t += Cli::tr("  archived      since %1 (no new session; its sessions stay in the reports)\n")
             .arg(localDateTime(*p.archived_at));
  return t;
}

int add(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(Cli::tr("Add a patient. Ranges are prescribed per joint in degrees."));
  p.addHelpOption();
  addDatabaseOption(p);
  addPatientFieldOptions(p, PatientOptionsFor::Add);
  addLoginOptions(p);
  parseArguments(p, QStringList{"ulel patient add"} + args);
  if (!p.isSet("id")) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--id is required"));
  if (!p.isSet("name")) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--name is required"));

  PatientData d;
  applyPatientFieldOptions(p, d);

  auto services = openServices(p, DatabaseAccess::Write);
  const Actor actor = authenticate(p, *services);
  try {
    services->patients().add(actor, d);
  } catch (const DatabaseError& e) {  // validation, duplicate id: nothing was written
    throw UsageError(e);
  }
  printOut(Cli::tr("added patient %1\n").arg(escapeForTerminal(d.identifier)));
  return 0;
}

/// The arrow of a trend: the direction the RTE went.
QString arrow(RteTrend t) {
  switch (t) {
    case RteTrend::Down:
      return QStringLiteral("↓");
    case RteTrend::Up:
      return QStringLiteral("↑");
    case RteTrend::Steady:
      return QStringLiteral("→");
    case RteTrend::Unknown:
      break;
  }
  return QStringLiteral("–");
}

QString listLine(const PatientOverview& o) {
  QString trend;
  for (int j = 0; j < kJoints; ++j)
    trend += QStringLiteral(" %1 %2").arg(jointKey(j), arrow(o.rte[static_cast<size_t>(j)].trend()));
  return Cli::tr("%1  %2  last session %3, %4 completed, RTE%5%6\n")
      .arg(escapeForTerminal(o.patient.data.identifier), -12)
      .arg(escapeForTerminal(o.patient.data.name))
      .arg(o.last_session_at ? localDate(o.last_session_at->substr(0, 10)) : Cli::tr("never", "no session yet"))
      .arg(QLocale().toString(o.sessions_completed))
      .arg(trend, o.patient.archived() ? Cli::tr("  (archived)") : QString());
}

int list(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(Cli::tr(
      "List the patients (archived ones only with --archived or --all): identifier, name, the date of the last\n"
      "session, the sessions completed, and per joint the trend of the RTE over the last two completed\n"
      "sessions: ↓ lower (the arm followed the prescribed motion more closely), ↑ higher, → within 5 %,\n"
      "– not known."));
  p.addHelpOption();
  addDatabaseOption(p);
  p.addOption(
      {"json", Cli::tr("Print JSON: a list of patient records (\"id\", ...) with \"archived\", \"last_session_at\", "
                       "\"sessions_completed\" and \"rte_trend\" (per joint: \"last_percent\", \"previous_percent\", "
                       "\"trend\": down, steady, up or unknown).")});
  p.addOption({"archived", Cli::tr("List the archived patients only.")});
  p.addOption({"all", Cli::tr("List active and archived patients.")});
  addLoginOptions(p);
  parseArguments(p, QStringList{"ulel patient list"} + args);
  if (p.isSet("archived") && p.isSet("all"))
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--archived and --all exclude each other"));
  const PatientFilter filter = p.isSet("all")        ? PatientFilter::All
                               : p.isSet("archived") ? PatientFilter::Archived
                                                     : PatientFilter::Active;
  auto services = openServices(p, DatabaseAccess::Read);
  const auto patients = services->patients().overview(authenticate(p, *services), filter);
  printRows(
      p.isSet("json"), patients,
      filter == PatientFilter::Archived ? Cli::tr("no archived patients\n") : Cli::tr("no patients\n"),
      [](const PatientOverview& o) { return toJson(o); }, [](const PatientOverview& o) { return listLine(o); });
  return 0;
}

int show(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(Cli::tr("Show one patient."));
  p.addHelpOption();
  addDatabaseOption(p);
  p.addOption({"id", Cli::tr("Patient identifier."), "ID"});
  p.addOption({"json", Cli::tr("Print JSON.")});
  addLoginOptions(p);
  parseArguments(p, QStringList{"ulel patient show"} + args);
  if (!p.isSet("id")) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--id is required"));
  auto services = openServices(p, DatabaseAccess::Read);
  const Actor actor = authenticate(p, *services);
  PatientRecord pt;
  try {
    pt = services->patients().byIdentifier(actor, p.value("id"));
  } catch (const NotFoundError& e) {
    throw UsageError(e);
  }
  printOut(p.isSet("json") ? QString::fromUtf8(QJsonDocument(toJson(pt)).toJson(QJsonDocument::Indented))
                           : describe(pt));
  return 0;
}
}  // namespace

int runPatientCommand(const QStringList& args) {
  return dispatchVerb(
      args,
      QT_TRANSLATE_NOOP(
          "ulel::cli",
          "usage: ulel patient add|edit|archive|restore|list|show [options] (see 'ulel patient add --help')"),
      "patient",
      {{"add", add},
       {"edit", runPatientEdit},
       {"archive", runPatientArchive},
       {"restore", runPatientRestore},
       {"list", list},
       {"show", show}});
}

}  // namespace ulel::app
