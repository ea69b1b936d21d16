#include "cli/patient_options.hpp"

#include <QStringList>
#include <array>

#include "cli/cli_support.hpp"
#include "patients/patient_identifier.hpp"
#include "text/joint_text.hpp"
#include "ulel/angles.hpp"

namespace ulel::app {
namespace {

template <typename Enum, size_t N>
Enum parseChoice(const QString& text, const char* option, const std::array<Enum, N>& values) {
  QStringList valid;
  for (const Enum v : values) {
    valid << QString::fromLatin1(database::toText(v));
    if (text == valid.back()) return v;
  }
  throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--%1 expects one of %2, got '%3'"),
                   {QString::fromLatin1(option), valid.join(QStringLiteral(", ")), text});
}

QString rangeOption(int joint) { return QStringLiteral("range-%1").arg(jointKey(joint)); }

QStringList fieldOptionNames() {
  QStringList names{"id", "name", "height", "mass", "birth-date", "sex", "side"};
  for (int j = 0; j < kJoints; ++j) names << rangeOption(j);
  names << "notes"
        << "spasm-sensitivity";
  return names;
}

}  // namespace

void addPatientFieldOptions(QCommandLineParser& p, PatientOptionsFor use) {
  const bool add = use == PatientOptionsFor::Add;
  const QString rules = Cli::tr(
      "unique without regard to case, e.g. hospital number; 1 to 64 characters, trimmed, no control or invisible "
      "characters");
  p.addOption(
      {"id", add ? Cli::tr("Patient identifier (%1).").arg(rules) : Cli::tr("New patient identifier (%1).").arg(rules),
       "ID"});
  p.addOption({"name", Cli::tr("Full name."), "NAME"});
  p.addOption({"height", Cli::tr("Height, m: (0, 3]. The simulator models 1.0 to 2.5 m."), "M"});
  p.addOption({"mass", Cli::tr("Body mass, kg: (0, 500]. The simulator models 20 to 250 kg."), "KG"});
  p.addOption({"birth-date", Cli::tr("Birth date, YYYY-MM-DD, from 1900-01-01 to today."), "DATE"});
  // add names the value a new record gets when the option is not given (PatientData's defaults,
  // database::toText of them); edit keeps what is stored.
  const auto withDefault = [&](const QString& text, const char* default_value) {
    QString t = text;
    if (add) t += Cli::tr(" Default: %1.").arg(QString::fromLatin1(default_value));
    return t;
  };
  const database::PatientData fresh;
  p.addOption({"sex", withDefault(Cli::tr("female, male, other or unspecified."), database::toText(fresh.sex)), "SEX"});
  p.addOption({"side",
               withDefault(Cli::tr("Affected side: left, right, both or none."), database::toText(fresh.affected_side)),
               "SIDE"});
  for (int j = 0; j < kJoints; ++j)
    p.addOption({rangeOption(j), Cli::tr("Prescribed %1 range, degrees: MIN,MAX.").arg(jointLabel(j)), "MIN,MAX"});
  p.addOption({"notes", Cli::tr("Free-text notes."), "TEXT"});
  p.addOption(
      {"spasm-sensitivity",
       withDefault(Cli::tr("How readily a session reacts to a spasm: low, medium or high (thresholds in SAFETY.md)."),
                   session::toString(fresh.spasm_sensitivity)),
       "LEVEL"});
}

bool anyPatientFieldOption(const QCommandLineParser& p) {
  for (const QString& name : fieldOptionNames())
    if (p.isSet(name)) return true;
  return false;
}

void applyPatientFieldOptions(const QCommandLineParser& p, database::PatientData& d) {
  if (p.isSet("id")) d.identifier = normalizePatientIdentifier(p.value("id"));
  if (p.isSet("name")) d.name = p.value("name").toStdString();
  if (p.isSet("height")) d.height_m = parseDouble(p.value("height"), "height");
  if (p.isSet("mass")) d.mass_kg = parseDouble(p.value("mass"), "mass");
  if (p.isSet("birth-date")) d.birth_date = p.value("birth-date").toStdString();
  if (p.isSet("sex"))
    d.sex = parseChoice(
        p.value("sex"), "sex",
        std::array{database::Sex::Female, database::Sex::Male, database::Sex::Other, database::Sex::Unspecified});
  if (p.isSet("side"))
    d.affected_side = parseChoice(p.value("side"), "side",
                                  std::array{database::AffectedSide::Left, database::AffectedSide::Right,
                                             database::AffectedSide::Both, database::AffectedSide::None});
  for (int j = 0; j < kJoints; ++j) {
    const QString opt = rangeOption(j);
    if (!p.isSet(opt)) continue;
    const QStringList parts = p.value(opt).split(QLatin1Char(','));
    if (parts.size() != 2) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--%1 expects MIN,MAX in degrees"), {opt});
    d.prescribed_range[static_cast<size_t>(j)] =
        database::JointRange{parseDouble(parts[0], opt) * kRadPerDeg, parseDouble(parts[1], opt) * kRadPerDeg};
  }
  if (p.isSet("notes")) d.notes = p.value("notes").toStdString();
  if (p.isSet("spasm-sensitivity")) {
    const auto sensitivity = session::parseSpasmSensitivity(p.value("spasm-sensitivity").toStdString());
    if (!sensitivity)
      throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--spasm-sensitivity must be low, medium or high, not '%1'"),
                       {p.value("spasm-sensitivity")});
    d.spasm_sensitivity = *sensitivity;
  }
}

}  // namespace ulel::app
