// `ulel`: the ULEL therapy station's command line.
#include <QCoreApplication>
#include <QString>
#include <array>
#include <exception>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"

namespace {

struct Subcommand {
  const char* name;
  const char* summary;
  int (*run)(const QStringList&);
};

constexpr std::array kSubcommands{
    Subcommand{"model", "Evaluate the dynamic model (tau, M, C, G) at one state, as JSON.",
               &ulel::app::runModelCommand},
    Subcommand{"simulate", "Run the simulated plant closed-loop in lockstep and print tracking figures.",
               &ulel::app::runSimulateCommand},
};

QString usage() {
  QString text = QStringLiteral(
      "Usage: ulel <command> [options]\n\n"
      "The ULEL upper-limb exoskeleton therapy station.\n\nCommands:\n");
  for (const auto& c : kSubcommands) text += QStringLiteral("  %1  %2\n").arg(QString::fromLatin1(c.name), -10).arg(QString::fromLatin1(c.summary));
  text += QStringLiteral("\nRun 'ulel <command> --help' for a command's options.\n");
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName(QStringLiteral("ulel"));
  QCoreApplication::setApplicationVersion(QStringLiteral("0.1.0"));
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
    } catch (const ulel::app::UsageError& e) {
      ulel::app::printErr(QStringLiteral("ulel %1: %2\n").arg(name, QString::fromUtf8(e.what())));
      return 2;
    } catch (const std::exception& e) {
      ulel::app::printErr(QStringLiteral("ulel %1: error: %2\n").arg(name, QString::fromUtf8(e.what())));
      return 1;
    }
  }
  ulel::app::printErr(QStringLiteral("ulel: unknown command '%1'\n\n").arg(name) + usage());
  return 2;
}
