// `ulel patient add|list|show`.
#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/database_option.hpp"
#include "cli/login_option.hpp"
#include "cli/patient_identifier.hpp"
#include "cli/patient_json.hpp"
#include "cli/terminal_text.hpp"
#include "text/joint_text.hpp"
#include "ulel/angles.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/patients.hpp"

namespace ulel::app {
namespace {

template <typename Enum, size_t N>
Enum parseChoice(const QString& text, const char* option, const std::array<Enum, N>& values) {
  QStringList valid;
  for (const Enum v : values) {
    valid << QString::fromLatin1(database::toText(v));
    if (text == valid.back()) return v;
  }
  throw UsageError(QStringLiteral("--%1 expects one of %2, got '%3'")
                       .arg(QString::fromLatin1(option), valid.join(QStringLiteral(", ")), text)
                       .toStdString());
}

QString describe(const database::Patient& p) {
  const auto& d = p.data;
  QString t = QStringLiteral("%1  %2\n").arg(escapeForTerminal(d.identifier), escapeForTerminal(d.name));
  if (d.birth_date) t += QStringLiteral("  born          %1\n").arg(QString::fromStdString(*d.birth_date));
  t += QStringLiteral("  sex           %1\n").arg(QString::fromLatin1(database::toText(d.sex)));
  if (d.height_m) t += QStringLiteral("  height        %1 m\n").arg(*d.height_m, 0, 'f', 2);
  if (d.mass_kg) t += QStringLiteral("  mass          %1 kg\n").arg(*d.mass_kg, 0, 'f', 1);
  t += QStringLiteral("  affected side %1\n").arg(QString::fromLatin1(database::toText(d.affected_side)));
  for (int j = 0; j < kJoints; ++j) {
    const auto& r = d.prescribed_range[static_cast<size_t>(j)];
    if (r)
      t += QStringLiteral("  %1 range %2° to %3°\n")
               .arg(jointKey(j), -8)
               .arg(r->min_rad * kDegPerRad, 0, 'f', 1)
               .arg(r->max_rad * kDegPerRad, 0, 'f', 1);
  }
  const Vec3 thr = session::spasmThresholds_Nm(d.spasm_sensitivity);
  t += QStringLiteral("  spasm sensitivity %1 (thresholds shoulder/elbow/wrist %2/%3/%4 N·m)\n")
           .arg(QString::fromLatin1(session::toString(d.spasm_sensitivity)))
           .arg(thr[0], 0, 'f', 1)
           .arg(thr[1], 0, 'f', 1)
           .arg(thr[2], 0, 'f', 1);
  if (!d.notes.empty()) t += QStringLiteral("  notes         %1\n").arg(escapeForTerminal(d.notes));
  return t;
}

int add(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Add a patient. Ranges are prescribed per joint in degrees.");
  p.addHelpOption();
  addDatabaseOption(p);
  p.addOption({"id",
               "Patient identifier (unique without regard to case, e.g. hospital number; 1 to 64 characters, "
               "trimmed, no control or invisible characters).",
               "ID"});
  p.addOption({"name", "Full name.", "NAME"});
  p.addOption({"height", "Height, m: (0, 3]. The simulator models 1.0 to 2.5 m.", "M"});
  p.addOption({"mass", "Body mass, kg: (0, 500]. The simulator models 20 to 250 kg.", "KG"});
  p.addOption({"birth-date", "Birth date, YYYY-MM-DD, from 1900-01-01 to today.", "DATE"});
  p.addOption({"sex", "female, male, other or unspecified.", "SEX", "unspecified"});
  p.addOption({"side", "Affected side: left, right, both or none.", "SIDE", "none"});
  for (int j = 0; j < kJoints; ++j)
    p.addOption({QStringLiteral("range-%1").arg(jointKey(j)),
                 QStringLiteral("Prescribed %1 range, degrees: MIN,MAX.").arg(jointKey(j)), "MIN,MAX"});
  p.addOption({"notes", "Free-text notes.", "TEXT"});
  p.addOption({"spasm-sensitivity",
               "How readily a session reacts to a spasm: low, medium or high (thresholds in SAFETY.md).", "LEVEL",
               "medium"});
  addLoginOptions(p);
  parseArguments(p, QStringList{"ulel patient add"} + args);
  if (!p.isSet("id")) throw UsageError("--id is required");
  if (!p.isSet("name")) throw UsageError("--name is required");

  database::PatientData d;
  d.identifier = normalizePatientIdentifier(p.value("id"));
  d.name = p.value("name").toStdString();
  if (p.isSet("height")) d.height_m = parseDouble(p.value("height"), "height");
  if (p.isSet("mass")) d.mass_kg = parseDouble(p.value("mass"), "mass");
  if (p.isSet("birth-date")) d.birth_date = p.value("birth-date").toStdString();
  d.sex = parseChoice(
      p.value("sex"), "sex",
      std::array{database::Sex::Female, database::Sex::Male, database::Sex::Other, database::Sex::Unspecified});
  d.affected_side = parseChoice(p.value("side"), "side",
                                std::array{database::AffectedSide::Left, database::AffectedSide::Right,
                                           database::AffectedSide::Both, database::AffectedSide::None});
  for (int j = 0; j < kJoints; ++j) {
    const QString opt = QStringLiteral("range-%1").arg(jointKey(j));
    if (!p.isSet(opt)) continue;
    const QStringList parts = p.value(opt).split(QLatin1Char(','));
    if (parts.size() != 2) throw UsageError("--" + opt.toStdString() + " expects MIN,MAX in degrees");
    d.prescribed_range[static_cast<size_t>(j)] =
        database::JointRange{parseDouble(parts[0], opt) * kRadPerDeg, parseDouble(parts[1], opt) * kRadPerDeg};
  }
  if (p.isSet("notes")) d.notes = p.value("notes").toStdString();
  const auto sensitivity = session::parseSpasmSensitivity(p.value("spasm-sensitivity").toStdString());
  if (!sensitivity)
    throw UsageError("--spasm-sensitivity must be low, medium or high, not '" +
                     p.value("spasm-sensitivity").toStdString() + "'");
  d.spasm_sensitivity = *sensitivity;

  auto db = openDatabase(p, DatabaseAccess::Write);
  const Actor actor = authorize(p, *db, Permission::ManagePatients);
  database::PatientRepository repo = patientRepository(*db);
  try {
    repo.add(d, actor.therapistId());
  } catch (const database::DatabaseError& e) {  // validation, duplicate id: nothing was written
    throw UsageError(e);
  }
  printOut(QStringLiteral("added patient %1\n").arg(escapeForTerminal(d.identifier)));
  return 0;
}

int list(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("List the patients.");
  p.addHelpOption();
  addDatabaseOption(p);
  p.addOption({"json", "Print JSON (a list of objects with \"id\")."});
  addLoginOptions(p);
  parseArguments(p, QStringList{"ulel patient list"} + args);
  auto db = openDatabase(p, DatabaseAccess::Read);
  (void)authorize(p, *db, Permission::ViewPatients);
  const auto patients = patientRepository(*db).list();
  if (p.isSet("json")) {
    QJsonArray a;
    for (const auto& pt : patients) a.append(toJson(pt));
    printOut(QString::fromUtf8(QJsonDocument(a).toJson(QJsonDocument::Indented)));
  } else {
    if (patients.empty()) printOut(QStringLiteral("no patients\n"));
    for (const auto& pt : patients)
      printOut(QStringLiteral("%1  %2\n")
                   .arg(escapeForTerminal(pt.data.identifier), -12)
                   .arg(escapeForTerminal(pt.data.name)));
  }
  return 0;
}

int show(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Show one patient.");
  p.addHelpOption();
  addDatabaseOption(p);
  p.addOption({"id", "Patient identifier.", "ID"});
  p.addOption({"json", "Print JSON."});
  addLoginOptions(p);
  parseArguments(p, QStringList{"ulel patient show"} + args);
  if (!p.isSet("id")) throw UsageError("--id is required");
  auto db = openDatabase(p, DatabaseAccess::Read);
  (void)authorize(p, *db, Permission::ViewPatients);
  database::Patient pt;
  try {
    pt = patientRepository(*db).getByIdentifier(normalizePatientIdentifier(p.value("id")));
  } catch (const database::NotFoundError& e) {
    throw UsageError(e);
  }
  printOut(p.isSet("json") ? QString::fromUtf8(QJsonDocument(toJson(pt)).toJson(QJsonDocument::Indented))
                           : describe(pt));
  return 0;
}
}  // namespace

int runPatientCommand(const QStringList& args) {
  return dispatchVerb(args,
                      QStringLiteral("usage: ulel patient add|list|show [options] (see 'ulel patient add --help')"),
                      "patient", {{"add", add}, {"list", list}, {"show", show}});
}

}  // namespace ulel::app
