// E1 of `ulel experiments thesis`: thesis Table 3.1 (adaptive control, ch. 3).
#include <QJsonArray>

#include "cli/cli_support.hpp"
#include "cli/experiments_command.hpp"
#include "text/joint_text.hpp"
#include "ulel/experiments/thesis_e1.hpp"

namespace ulel::app {
namespace {
QJsonObject column(const experiments::ThesisE1Column& c) {
  return QJsonObject{{"rel_error_percent", toJson(c.rte_percent)},
                     {"max_tau_Nm", toJson(c.max_tau_Nm)},
                     {"max_abs_error_rad", toJson(c.max_abs_error_rad)}};
}
}  // namespace

ExperimentOutput runExperimentE1(const QString& /*plot_dir*/) {
  const experiments::ThesisE1Result r = experiments::runThesisE1();
  ExperimentOutput out;
  QJsonObject e1{{"with_estimator", column(r.with_estimator)},
                 {"without_estimator", column(r.without_estimator)},
                 {"thesis_with_estimator", column(r.thesis_with_estimator)},
                 {"thesis_without_estimator", column(r.thesis_without_estimator)},
                 {"estimator_better_on_every_joint", r.estimator_better_on_every_joint}};
  out.json["E1"] = e1;
  out.table = QStringLiteral(
                  "E1 — thesis Table 3.1: adaptive control without / with the online estimator (gamma 0 / 20),\n"
                  "shoulder, then elbow, then wrist, subject A, 40 dB noise on positions. ||q - q_d|| / ||q|| and "
                  "max|tau|\n%1 %2 %3 %4 %5\n")
                  .arg(QStringLiteral("joint"), -9)
                  .arg(QStringLiteral("without: ours"), 24)
                  .arg(QStringLiteral("thesis"), 22)
                  .arg(QStringLiteral("with: ours"), 24)
                  .arg(QStringLiteral("thesis"), 22);
  auto cell = [](const experiments::ThesisE1Column& c, int j, int width) {
    return QStringLiteral("%1 %, %2 N·m")
        .arg(c.rte_percent[j], 0, 'f', 2)
        .arg(c.max_tau_Nm[j], 0, 'f', 2)
        .rightJustified(width);
  };
  for (int j = 0; j < kJoints; ++j)
    out.table += QStringLiteral("%1 %2 %3 %4 %5\n")
                     .arg(jointKey(j), -9)
                     .arg(cell(r.without_estimator, j, 24), cell(r.thesis_without_estimator, j, 22),
                          cell(r.with_estimator, j, 24), cell(r.thesis_with_estimator, j, 22));
  out.table += r.estimator_better_on_every_joint ? QStringLiteral("with the estimator better on every joint: yes\n")
                                                 : QStringLiteral("with the estimator better on every joint: NO\n");
  return out;
}

}  // namespace ulel::app
