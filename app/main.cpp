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
#include "text/error_text.hpp"

namespace {

struct Subcommand {
  const char* name;
  const char* summary;
  int (*run)(const QStringList&);
};

constexpr std::array kSubcommands{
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
    Subcommand{"hardware", QT_TRANSLATE_NOOP("ulel", "Check the CANopen drives on a CAN interface."),
               &ulel::app::runHardwareCommand},
    Subcommand{"demo",
               QT_TRANSLATE_NOOP("ulel", "Demo patient and protocol, one real-time simulated session, and the report."),
               &ulel::app::runDemoCommand},
    Subcommand{"therapist", QT_TRANSLATE_NOOP("ulel", "Accounts: add, list, disable, enable, passwd, policy."),
               &ulel::app::runTherapistCommand},
    Subcommand{"audit", QT_TRANSLATE_NOOP("ulel", "The audit trail: list, export (CSV), verify (admins)."),
               &ulel::app::runAuditCommand},
};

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
  bool draws_plots = false;
  for (int i = 1; i < argc; ++i) draws_plots = draws_plots || QLatin1String(argv[i]) == QLatin1String("--plots");
  if (draws_plots && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  std::unique_ptr<QCoreApplication> app =
      draws_plots ? std::make_unique<QApplication>(argc, argv) : std::make_unique<QCoreApplication>(argc, argv);
  QCoreApplication::setApplicationName(QStringLiteral("ulel"));
  QCoreApplication::setApplicationVersion(QStringLiteral("0.1.0"));
  // User-facing text follows the locale (LANG/LC_ALL); translations are embedded at :/i18n.
  QTranslator translator;
  if (translator.load(QLocale(), QStringLiteral("ulel"), QStringLiteral("_"), QStringLiteral(":/i18n")))
    QCoreApplication::installTranslator(&translator);
  QStringList args = QCoreApplication::arguments();
  args.removeFirst();
  if (args.isEmpty() || args.first() == QLatin1String("--help") || args.first() == QLatin1String("-h") ||
      args.first() == QLatin1String("help")) {
    ulel::app::printOut(usage());
    return args.isEmpty() ? 2 : 0;
  }
  const QString name = args.takeFirst();
  for (const auto& c : kSubcommands) {
    if (name != QLatin1String(c.name)) continue;
    try {
      return c.run(args);
    } catch (const ulel::app::AccessError& e) {  // wrong credentials, missing login, refused role
      ulel::app::printErr(QStringLiteral("ulel %1: %2\n").arg(name, QString::fromUtf8(e.what())));
      return 2;
    } catch (const ulel::app::HelpRequested& e) {
      ulel::app::printOut(QString::fromUtf8(e.what()));
      return 0;
    } catch (const ulel::app::UsageError& e) {
      const QString text = e.cause() != nullptr ? ulel::app::errorText(*e.cause()) : QString::fromUtf8(e.what());
      ulel::app::printErr(QStringLiteral("ulel %1: %2\n").arg(name, text));
      return 2;
    } catch (const ulel::CodedError& e) {  // a lower layer's error no command turned into a UsageError
      ulel::app::printErr(QStringLiteral("ulel %1: error: %2\n").arg(name, ulel::app::errorText(e)));
      return 1;
    } catch (const std::exception& e) {
      ulel::app::printErr(QStringLiteral("ulel %1: error: %2\n").arg(name, QString::fromUtf8(e.what())));
      return 1;
    }
  }
  ulel::app::printErr(QCoreApplication::translate("ulel", "ulel: unknown command '%1'").arg(name) +
                      QStringLiteral("\n\n") + usage());
  return 2;
}
