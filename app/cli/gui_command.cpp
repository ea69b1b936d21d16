// `ulel gui`: the therapist's station, a Qt Widgets window on the database (default: the
// per-user file, created on first use).
//
// --demo-clinic (the README's main job): on a database that has neither patients nor login
// accounts (a new one) first add the demo clinic (demo_clinic.hpp) as the system account 'demo',
// as `ulel demo` does, so the first-admin setup stays open; then open the station. Where there
// is no display (no DISPLAY, WAYLAND_DISPLAY or QT_QPA_PLATFORM), it says so and runs the
// headless demo session instead (`ulel demo`: one session, then the report).
#include <QCommandLineParser>
#include <stdexcept>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/database_option.hpp"
#include "cli/gui_entry.hpp"

namespace ulel::app {

namespace {
GuiEntry gui_entry;  // set by main() (the executable links the GUI; this library does not)
}  // namespace

void setGuiEntry(const GuiEntry& entry) { gui_entry = entry; }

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
  if (!QCoreApplication::instance()->inherits("QApplication")) {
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
  if (gui_entry.open_station == nullptr || gui_entry.run_tour == nullptr)
    throw std::logic_error("ulel gui: the executable registered no station (setGuiEntry)");
  if (p.isSet("tour")) {
    if (p.isSet("db"))
      throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--tour uses a scratch database of its own: leave out --db"));
    return gui_entry.run_tour(p.value("tour"));
  }
  return gui_entry.open_station(openDatabase(p, DatabaseAccess::Write), p.isSet("demo-clinic"));
}

}  // namespace ulel::app
