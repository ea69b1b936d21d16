#include "cli/patient_changes_command.hpp"

#include <QCommandLineParser>
#include <string>
#include <vector>

#include "cli/cli_support.hpp"
#include "cli/database_option.hpp"
#include "cli/login_option.hpp"
#include "cli/patient_options.hpp"
#include "cli/terminal_text.hpp"
#include "patients/patient_identifier.hpp"

namespace ulel::app {
namespace {

/// The patient --patient names. Throws UsageError (exit 2) if it is missing or unknown.
PatientRecord namedPatient(const QCommandLineParser& p, PatientService& patients, const Actor& actor) {
  try {
    return patients.byIdentifier(actor, p.value("patient"));
  } catch (const NotFoundError& e) {
    throw UsageError(e);
  }
}

QString joined(const std::vector<std::string>& names) {
  QStringList list;
  for (const auto& n : names) list << QString::fromStdString(n);
  return list.join(QStringLiteral(", "));
}

/// archive or restore: the same options, the same checks.
int setArchived(const QStringList& args, bool archive) {
  QCommandLineParser p;
  addClinicalCommandOptions(
      p, archive
             ? Cli::tr("Archive a patient: hidden from 'ulel patient list' (see --archived), no new session can be\n"
                       "started, and every recorded session stays in the reports. Nothing is deleted.")
             : Cli::tr("Restore an archived patient: listed again, and sessions can be run."));
  p.addOption({"patient", Cli::tr("Patient identifier."), "ID"});
  parseArguments(p, QStringList{archive ? "ulel patient archive" : "ulel patient restore"} + args);
  if (!p.isSet("patient")) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--patient is required"));
  auto services = openServices(p, DatabaseAccess::Write);
  const Actor actor = authenticate(p, *services);
  PatientService& patients = services->patients();
  const PatientRecord patient = namedPatient(p, patients, actor);
  try {
    patients.setArchived(actor, patient.id, archive);
  } catch (const ConstraintError& e) {  // already archived / not archived: nothing changed
    throw UsageError(e);
  }
  const QString id = escapeForTerminal(patient.data.identifier);
  printOut(archive ? Cli::tr("archived patient %1 (restore with 'ulel patient restore --patient %1')\n").arg(id)
                   : Cli::tr("restored patient %1\n").arg(id));
  return 0;
}

}  // namespace

int runPatientEdit(const QStringList& args) {
  QCommandLineParser p;
  addClinicalCommandOptions(
      p, Cli::tr("Edit a patient: the options given replace the stored values, the others stay. The new\n"
                 "values are checked as 'ulel patient add' checks them; on any error nothing changes.\n"
                 "Ranges are prescribed per joint in degrees."));
  p.addOption({"patient", Cli::tr("Identifier of the patient to edit."), "ID"});
  addPatientFieldOptions(p, PatientOptionsFor::Edit);
  parseArguments(p, QStringList{"ulel patient edit"} + args);
  if (!p.isSet("patient")) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--patient is required"));
  if (!anyPatientFieldOption(p))
    throw UsageError(QT_TRANSLATE_NOOP(
        "ulel::cli", "nothing to change: give at least one field option (see 'ulel patient edit --help')"));
  PatientData scratch;
  applyPatientFieldOptions(p, scratch);  // malformed values are refused before the database is opened

  auto services = openServices(p, DatabaseAccess::Write);
  const Actor actor = authenticate(p, *services);
  PatientService& patients = services->patients();
  const PatientRecord patient = namedPatient(p, patients, actor);
  std::vector<std::string> changed;
  try {
    changed = patients.modify(actor, patient.id, [&](PatientData& d) { applyPatientFieldOptions(p, d); });
  } catch (const ValidationError& e) {  // the add rules; nothing was written
    throw UsageError(e);
  } catch (const ConstraintError& e) {  // identifier taken; nothing was written
    throw UsageError(e);
  } catch (const NotFoundError& e) {  // removed by another process meanwhile
    throw UsageError(e);
  }
  const QString id =
      escapeForTerminal(p.isSet("id") ? normalizePatientIdentifier(p.value("id")) : patient.data.identifier);
  printOut(changed.empty() ? Cli::tr("patient %1: nothing changed\n").arg(id)
                           : Cli::tr("edited patient %1: %2\n").arg(id, joined(changed)));
  return 0;
}

int runPatientArchive(const QStringList& args) { return setArchived(args, true); }
int runPatientRestore(const QStringList& args) { return setArchived(args, false); }

}  // namespace ulel::app
