// E2 of `ulel experiments thesis`: thesis Table 4.1 (AITSMC, ch. 4).
#include <QDir>
#include <QJsonArray>

#include "cli/cli_support.hpp"
#include "cli/experiments_command.hpp"
#include "plots/line_chart.hpp"
#include "text/joint_text.hpp"
#include "ulel/angles.hpp"
#include "ulel/experiments/thesis_e2.hpp"

namespace ulel::app {
namespace {

const char* subjectKey(experiments::E2Subject s) {
  switch (s) {
    case experiments::E2Subject::None:
      return "none";
    case experiments::E2Subject::A:
      return "A";
    case experiments::E2Subject::B:
      return "B";
  }
  return "?";
}
}  // namespace

ExperimentOutput runExperimentE2(const QString& plot_dir) {
  ExperimentOutput out;
  QJsonArray rows;
  out.table = QStringLiteral(
                  "E2 — thesis Table 4.1: AITSMC on eq. 4.29, q(0) = [0, 90°, 0], metrics over 10–50 s\n"
                  "%1 %2 %3 %4 %5 %6\n")
                  .arg(QStringLiteral("experiment"), -16)
                  .arg(QStringLiteral("joint"), -9)
                  .arg(QStringLiteral("RTE % (ours)"), 13)
                  .arg(QStringLiteral("RTE % (thesis)"), 15)
                  .arg(QStringLiteral("MCV N·m (ours)"), 15)
                  .arg(QStringLiteral("MCV N·m (thesis)"), 17);
  LineChartSpec error_plot{QStringLiteral("E2: AITSMC tracking error, subject A (eq. 4.29)"),
                           QStringLiteral("t (s)"),
                           QStringLiteral("q_d − q (°)"),
                           {},
                           1000,
                           420};
  for (const auto subject : {experiments::E2Subject::None, experiments::E2Subject::A, experiments::E2Subject::B}) {
    experiments::ThesisE2Options options;
    QVector<QPointF> err[kJoints];
    if (!plot_dir.isEmpty() && subject == experiments::E2Subject::A) {
      options.on_cycle = [&err](double t, const sim::PlantState& st, const trajectory::ReferenceSample& ref,
                                const Vec3&, const observe::ObserverEstimate*) {
        if (static_cast<long>(t * 1000.0 + 0.5) % 10 != 0) return;  // 100 Hz is plenty for a plot
        for (int i = 0; i < kJoints; ++i) err[i].append(QPointF(t, (ref.q_rad[i] - st.q_rad[i]) * kDegPerRad));
      };
    }
    const experiments::ThesisE2Row row = experiments::runThesisE2Trial(subject, options);
    for (int i = 0; i < kJoints; ++i) {
      out.table += QStringLiteral("%1 %2 %3 %4 %5 %6\n")
                       .arg(i == 0 ? QString::fromLatin1(row.label) : QString(), -16)
                       .arg(jointKey(i), -9)
                       .arg(row.rte_percent[i], 13, 'f', 3)
                       .arg(row.thesis_rte_percent[i], 15, 'f', 2)
                       .arg(row.mcv_Nm[i], 15, 'f', 2)
                       .arg(row.thesis_mcv_Nm[i], 17, 'f', 2);
    }
    QJsonObject r;
    r["subject"] = QString::fromLatin1(subjectKey(subject));
    r["rte_percent"] = toJson(row.rte_percent);
    r["mcv_Nm"] = toJson(row.mcv_Nm);
    r["max_abs_error_rad"] = toJson(row.max_abs_error_rad);
    r["thesis_rte_percent"] = toJson(row.thesis_rte_percent);
    r["thesis_mcv_Nm"] = toJson(row.thesis_mcv_Nm);
    rows.append(r);
    if (!err[0].isEmpty())
      for (int i = 0; i < kJoints; ++i) error_plot.series.append({jointKey(i), err[i]});
  }
  out.json["E2"] = rows;
  if (!plot_dir.isEmpty())
    saveLineChart(error_plot, QDir(plot_dir).filePath(QStringLiteral("e2_tracking_error_subject_A.png")));
  return out;
}

}  // namespace ulel::app
