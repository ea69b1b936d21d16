// `ulel gui`: the therapist's station, a Qt Widgets window on the database (default: the
// per-user file, created on first use).
//
// --demo-clinic (the README's main job): on a database that has neither patients nor login
// accounts (a new one) first add the demo clinic (demo_clinic.hpp) as the system account 'demo',
// as `ulel demo` does, so the first-admin setup stays open; then open the station. Where there
// is no display (no DISPLAY, WAYLAND_DISPLAY or QT_QPA_PLATFORM), it says so and runs the
// headless demo session instead (`ulel demo`: one session, then the report).
#include <QApplication>
#include <QCommandLineParser>

#include "access/access_control.hpp"
#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/database_option.hpp"
#include "gui/main_window.hpp"
#include "gui/shell/demo_clinic.hpp"
#include "gui/shell/station_tour.hpp"
#include "gui/station.hpp"
#include "gui/station_window.hpp"

namespace ulel::app {

int runGuiCommand(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(
      Cli::tr("The therapist's station: log in, patients, protocols, sessions with live plots and the emergency stop\n"
              "(F12), progress review and PDF reports. Needs a display (or QT_QPA_PLATFORM=offscreen)."));
  p.addHelpOption();
  addDatabaseOption(p);
  p.addOption({"tour",
               Cli::tr("Offscreen tour for documentation: in a scratch database of its own (demo clinic, accounts "
                       "with\nrandom passwords) shoot every screen as DIR/<screen>.png, run one session, write the PDF "
                       "report."),
               "DIR"});
  p.addOption(
      {"demo-clinic", Cli::tr("On a new database, add the demo clinic first (patients, the example protocols, past "
                              "sessions).\nWithout a display, run the headless demo session instead (ulel demo).")});
  parseArguments(p, QStringList{"ulel gui"} + args);
  if (qobject_cast<QApplication*>(QCoreApplication::instance()) == nullptr) {
    // main() makes a QApplication for `gui` only where there is a display (guiHasDisplay()).
    if (!p.isSet("demo-clinic"))
      throw UsageError(
          QT_TRANSLATE_NOOP("ulel::cli", "no display: set DISPLAY (or WAYLAND_DISPLAY), or QT_QPA_PLATFORM=offscreen"));
    printErr(Cli::tr("ulel gui: no display; running the demo session headless instead (ulel demo)") +
             QStringLiteral("\n"));
    QStringList demo_args;
    if (p.isSet("db")) demo_args << QStringLiteral("--db") << p.value("db");
    return runDemoCommand(demo_args);
  }
  if (p.isSet("tour")) {
    if (p.isSet("db"))
      throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--tour uses a scratch database of its own: leave out --db"));
    try {
      return runStationTour(p.value("tour"), [](const QString& line) { printOut(line); });
    } catch (const StationTourError& e) {
      throw UsageError(e.message());
    }
  }
  Station station(openDatabase(p, DatabaseAccess::Write));
  station.applyLanguage();
  StationServices& services = station.services();
  if (p.isSet("demo-clinic") && !services.accounts().loginRequired() &&
      services.patients().list(Actor::setupMode(), PatientFilter::All).empty()) {
    const DemoClinicSummary seeded =
        seedDemoClinic(services, services.accounts().systemActor("demo", "Demo therapist (system account, no login)"));
    printErr(Cli::tr("ulel gui: added the demo clinic (%1 patients, %2 protocols, %3 sessions)")
                 .arg(seeded.patients_added)
                 .arg(seeded.protocols_added)
                 .arg(seeded.sessions_run) +
             QStringLiteral("\n"));
  }
  auto window = buildStationWindow(station);
  window->show();
  return QApplication::exec();
}

}  // namespace ulel::app
