// `ulel experiments thesis`: the thesis's experiments in lockstep simulation,
// each table beside the thesis's numbers.
#include <QCommandLineParser>
#include <QDir>
#include <QJsonDocument>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/experiments_command.hpp"

namespace ulel::app {

int runExperimentsCommand(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(
      Cli::tr("Reproduce the thesis's results in lockstep simulation and print each table beside the\n"
              "thesis's numbers: E1 (Table 3.1, adaptive control), E2 (Table 4.1, AITSMC), E3 (§5.6, observers)."));
  p.addHelpOption();
  p.addPositionalArgument("suite", Cli::tr("Which experiments: thesis."));
  p.addOption({"json", Cli::tr("Print JSON (keys E2, ...) instead of tables.")});
  p.addOption({"plots", Cli::tr("Also draw PNG plots into DIR (created if missing)."), "DIR"});
  p.addOption({"only", Cli::tr("Run only these experiments, comma-separated (E1, E2, E3)."), "LIST", "E1,E2,E3"});
  parseArguments(p, QStringList{"ulel experiments"} + args);
  if (p.positionalArguments() != QStringList{QStringLiteral("thesis")})
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "expected exactly one suite: thesis"));
  const QStringList only = p.value("only").split(QLatin1Char(','), Qt::SkipEmptyParts);
  for (const QString& e : only)
    if (e != QLatin1String("E1") && e != QLatin1String("E2") && e != QLatin1String("E3"))
      throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "unknown experiment '%1' in --only (valid: E1, E2, E3)"), {e});
  QString plot_dir;
  if (p.isSet("plots")) {
    plot_dir = p.value("plots");
    if (!QDir().mkpath(plot_dir))
      throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "cannot create plot directory '%1'"), {plot_dir});
  }

  QJsonObject json;
  QString tables;
  auto add = [&](const ExperimentOutput& o) {
    for (auto it = o.json.begin(); it != o.json.end(); ++it) json.insert(it.key(), it.value());
    tables += o.table + QStringLiteral("\n");
  };
  if (only.contains(QStringLiteral("E1"))) add(runExperimentE1(plot_dir));
  if (only.contains(QStringLiteral("E2"))) add(runExperimentE2(plot_dir));
  if (only.contains(QStringLiteral("E3"))) add(runExperimentE3(plot_dir));
  printOut(p.isSet("json") ? QString::fromUtf8(QJsonDocument(json).toJson(QJsonDocument::Indented)) : tables);
  return 0;
}

}  // namespace ulel::app
