// `ulel clinic show|set`: the clinic's identity that the header of every progress report shows
// (the GUI's PDF and `ulel report --pdf` alike). Anyone logged in reads it; only an admin sets it
// (report/clinic_identity.hpp: the rule, the validation and the audit row 'clinic.set').
#include <QCommandLineParser>

#include "access/access_control.hpp"
#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/database_option.hpp"
#include "cli/login_option.hpp"
#include "cli/terminal_text.hpp"
#include "report/clinic_identity.hpp"

namespace ulel::app {
namespace {

void printClinic(const std::optional<StoredClinicIdentity>& c) {
  if (!c) {
    printOut(
        Cli::tr("no clinic set: reports are headed \"ULEL therapy station\" (an admin sets it with 'ulel clinic "
                "set --name NAME')\n"));
    return;
  }
  printOut(Cli::tr("clinic: %1\n").arg(escapeForTerminal(c->identity.name)));
  if (!c->identity.contact.empty()) printOut(Cli::tr("contact: %1\n").arg(escapeForTerminal(c->identity.contact)));
}

int show(const QStringList& args) {
  QCommandLineParser p;
  addClinicalCommandOptions(p, Cli::tr("Show the clinic's name and contact line, as the reports' header shows them."));
  parseArguments(p, QStringList{"ulel clinic show"} + args);
  auto services = openServices(p, DatabaseAccess::Read);
  printClinic(services->reports().clinic(authenticate(p, *services)));
  return 0;
}

int set(const QStringList& args) {
  QCommandLineParser p;
  addClinicalCommandOptions(
      p, Cli::tr("Set (admins) the clinic's name and contact line (address, phone) that head every progress report.\n"
                 "An option left out keeps its stored value; --contact \"\" removes the contact line."));
  p.addOption({"name", Cli::tr("The clinic's name (one line, 1 to 120 characters)."), "NAME"});
  p.addOption({"contact", Cli::tr("Address and phone (one line, up to 200 characters)."), "LINE"});
  parseArguments(p, QStringList{"ulel clinic set"} + args);
  if (!p.isSet("name") && !p.isSet("contact"))
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--name or --contact is required"));
  auto services = openServices(p, DatabaseAccess::Write);
  const Actor by = authenticate(p, *services);
  ReportService& reports = services->reports();
  try {
    // ManageClinic is checked before anything else is said about the clinic.
    reports.setClinic(by, [&](ClinicIdentity& identity) {
      if (p.isSet("name")) identity.name = p.value("name").toStdString();
      if (p.isSet("contact")) identity.contact = p.value("contact").toStdString();
    });
  } catch (const ValidationError& e) {
    throw UsageError(e);
  }
  printClinic(reports.clinic(by));
  return 0;
}

}  // namespace

int runClinicCommand(const QStringList& args) {
  return dispatchVerb(args, QT_TRANSLATE_NOOP("ulel::cli", "usage: ulel clinic show|set [options]"), "clinic",
                      {{"show", show}, {"set", set}});
}

}  // namespace ulel::app
