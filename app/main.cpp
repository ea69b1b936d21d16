// `ulel`: the ULEL therapy station's command line.
#include <QApplication>
#include <QCoreApplication>
#include <QLocale>
#include <QString>
#include <QTranslator>
#include <array>
#include <exception>
#include <memory>

#include "access/access_control.hpp"
#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/gui_entry.hpp"
#include "gui/main_window.hpp"
#include "gui/shell/demo_clinic.hpp"
#include "gui/shell/station_tour.hpp"
#include "gui/station.hpp"
#include "gui/station_window.hpp"
#include "patients/patient_service.hpp"
#include "session/session_request_error.hpp"
#include "session/session_service.hpp"
#include "storage/station_services.hpp"
#include "text/error_text.hpp"

namespace {

struct Subcommand {
  const char* name;
  const char* summary;
  int (*run)(const QStringList&);
};

constexpr std::array kSubcommands{
    Subcommand{"gui", QT_TRANSLATE_NOOP("ulel", "The therapist's station (Qt Widgets window)."),
               &ulel::app::runGuiCommand},
    Subcommand{"model", QT_TRANSLATE_NOOP("ulel", "Evaluate the dynamic model (tau, M, C, G) at one state, as JSON."),
               &ulel::app::runModelCommand},
    Subcommand{"simulate",
               QT_TRANSLATE_NOOP("ulel", "Run the simulated plant closed-loop in lockstep and print tracking figures."),
               &ulel::app::runSimulateCommand},
    Subcommand{
        "experiments",
        QT_TRANSLATE_NOOP("ulel", "Reproduce the thesis's experiments in simulation, beside the thesis's numbers."),
        &ulel::app::runExperimentsCommand},
    Subcommand{
        "identify",
        QT_TRANSLATE_NOOP("ulel", "Identify the dynamic parameters on the simulated plant (online or least squares)."),
        &ulel::app::runIdentifyCommand},
    Subcommand{"patient", QT_TRANSLATE_NOOP("ulel", "Add, edit, archive, restore, list and show patients."),
               &ulel::app::runPatientCommand},
    Subcommand{"protocol", QT_TRANSLATE_NOOP("ulel", "Prescribe, import, export, list and show exercise protocols."),
               &ulel::app::runProtocolCommand},
    Subcommand{"session", QT_TRANSLATE_NOOP("ulel", "Run a therapy session and record it."),
               &ulel::app::runSessionCommand},
    Subcommand{"report", QT_TRANSLATE_NOOP("ulel", "Print a patient's progress report."), &ulel::app::runReportCommand},
    Subcommand{"drives", QT_TRANSLATE_NOOP("ulel", "Simulate three CANopen EPOS4 drives on a CAN interface."),
               &ulel::app::runDrivesCommand},
    Subcommand{"hardware", QT_TRANSLATE_NOOP("ulel", "Check the CANopen drives on a CAN interface, or reference them."),
               &ulel::app::runHardwareCommand},
    Subcommand{"demo",
               QT_TRANSLATE_NOOP("ulel", "Demo patient and protocol, one real-time simulated session, and the report."),
               &ulel::app::runDemoCommand},
    Subcommand{"therapist", QT_TRANSLATE_NOOP("ulel", "Accounts: add, list, disable, enable, passwd, policy."),
               &ulel::app::runTherapistCommand},
    Subcommand{"audit", QT_TRANSLATE_NOOP("ulel", "The audit trail: list, export (CSV), verify (admins)."),
               &ulel::app::runAuditCommand},
    Subcommand{"clinic",
               QT_TRANSLATE_NOOP("ulel", "The clinic's name and contact line on the reports: show, set (admins)."),
               &ulel::app::runClinicCommand},
};

// `ulel gui` without --tour: the station's window (the CLI parsed the options and opened the database).
int openStation(std::unique_ptr<ulel::app::Database> db, bool add_demo_clinic) {
  using namespace ulel::app;
  Station station(std::move(db));
  station.applyLanguage();
  StationServices& services = station.services();
  if (add_demo_clinic && !services.accounts().loginRequired() &&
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

// `ulel gui --tour DIR`: the screenshot tour, its progress printed to stdout.
int runTour(const QString& dir) {
  using namespace ulel::app;
  try {
    return runStationTour(dir, [](const QString& line) { printOut(line); });
  } catch (const StationTourError& e) {
    throw UsageError(e.message());
  }
}

QString usage() {
  QString text = QCoreApplication::translate("ulel", "Usage: ulel <command> [options]") + QStringLiteral("\n\n") +
                 QCoreApplication::translate("ulel", "The ULEL upper-limb exoskeleton therapy station.") +
                 QStringLiteral("\n\n") + QCoreApplication::translate("ulel", "Commands:") + QStringLiteral("\n");
  for (const auto& c : kSubcommands)
    text += QStringLiteral("  %1  %2\n")
                .arg(QString::fromLatin1(c.name), -12)
                .arg(QCoreApplication::translate("ulel", c.summary));
  text += QStringLiteral("\n") +
          QCoreApplication::translate("ulel", "Run 'ulel <command> --help' for a command's options.") +
          QStringLiteral("\n");
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  // Commands that draw plots need a QApplication (Qt Charts); it renders offscreen, so
  // no display is required. Everything else runs on a QCoreApplication.
  // `ulel gui` opens windows on the display (or wherever QT_QPA_PLATFORM says).
  const bool opens_windows = argc > 1 && QLatin1String(argv[1]) == QLatin1String("gui");
  bool draws_plots = false;
  for (int i = 1; i < argc; ++i)
    draws_plots = draws_plots || QLatin1String(argv[i]) == QLatin1String("--plots") ||
                  QLatin1String(argv[i]) == QLatin1String("--pdf");
  // `ulel gui --tour DIR` shoots the screens offscreen, display or not (and `ulel gui --help` needs none).
  bool tour = false;
  for (int i = 2; opens_windows && i < argc; ++i) {
    const QLatin1String a(argv[i]);
    tour = tour || a == QLatin1String("--tour") || a.startsWith(QLatin1String("--tour=")) ||
           a == QLatin1String("--help") || a == QLatin1String("-h");
  }
  if (((draws_plots && !opens_windows) || tour) && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  // Without a display (and no QT_QPA_PLATFORM) a QApplication would abort: `ulel gui` then gets a
  // QCoreApplication and says so (or, with --demo-clinic, runs the headless demo).
  const bool has_display = !qEnvironmentVariableIsEmpty("DISPLAY") || !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") ||
                           !qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM");
  std::unique_ptr<QCoreApplication> app = draws_plots || (opens_windows && has_display)
                                              ? std::make_unique<QApplication>(argc, argv)
                                              : std::make_unique<QCoreApplication>(argc, argv);
  QCoreApplication::setApplicationName(QStringLiteral("ulel"));
  QCoreApplication::setApplicationVersion(QStringLiteral("0.1.0"));
  // User-facing text follows the locale (LANG/LC_ALL); translations are embedded at :/i18n. A locale
  // without a translation of its own (C, German, ...) gets the English one: the source texts with
  // their plural forms ("1 session", "2 sessions").
  QTranslator translator;
  if (translator.load(QLocale(), QStringLiteral("ulel"), QStringLiteral("_"), QStringLiteral(":/i18n")) ||
      translator.load(QStringLiteral(":/i18n/ulel_en")))
    QCoreApplication::installTranslator(&translator);
  QStringList args = QCoreApplication::arguments();
  args.removeFirst();
  if (args.isEmpty() || args.first() == QLatin1String("--help") || args.first() == QLatin1String("-h") ||
      args.first() == QLatin1String("help")) {
    ulel::app::printOut(usage());
    return args.isEmpty() ? 2 : 0;
  }
  const QString name = args.takeFirst();
  ulel::app::setGuiEntry({&openStation, &runTour});
  for (const auto& c : kSubcommands) {
    if (name != QLatin1String(c.name)) continue;
    try {
      return c.run(args);
    } catch (const ulel::app::AccessError& e) {  // wrong credentials, missing login, refused role
      ulel::app::printErr(QStringLiteral("ulel %1: %2\n").arg(name, e.text()));
      return 2;
    } catch (const ulel::app::HelpRequested& e) {
      ulel::app::printOut(QString::fromUtf8(e.what()));
      return 0;
    } catch (const ulel::app::UsageError& e) {  // translated here, where it is printed
      ulel::app::printErr(QStringLiteral("ulel %1: %2\n").arg(name, e.text()));
      return 2;
    } catch (const ulel::app::SessionRequestError& e) {  // a request the session service refused
      ulel::app::printErr(QStringLiteral("ulel %1: %2\n").arg(name, e.text()));
      return 2;
    } catch (const ulel::CodedError& e) {  // a lower layer's error no command turned into a UsageError
      ulel::app::printErr(
          QCoreApplication::translate("ulel::cli", "ulel %1: error: %2").arg(name, ulel::app::errorText(e)) +
          QStringLiteral("\n"));
      return 1;
    } catch (const ulel::app::SessionBackendError& e) {  // the robot did not start up: in the user's language
      ulel::app::printErr(QCoreApplication::translate("ulel::cli", "ulel %1: error: %2").arg(name, e.text()) +
                          QStringLiteral("\n"));
      return 1;
    } catch (const std::exception& e) {  // an unexpected failure: its English text, for the service log
      ulel::app::printErr(
          QCoreApplication::translate("ulel::cli", "ulel %1: error: %2").arg(name, QString::fromUtf8(e.what())) +
          QStringLiteral("\n"));
      return 1;
    }
  }
  ulel::app::printErr(QCoreApplication::translate("ulel", "ulel: unknown command '%1'").arg(name) +
                      QStringLiteral("\n\n") + usage());
  return 2;
}
