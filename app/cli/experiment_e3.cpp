// E3 of `ulel experiments thesis`: thesis §5.6, the interaction-torque observers.
#include <QDir>
#include <QJsonArray>
#include <QStringList>
#include <cmath>
#include <initializer_list>
#include <utility>

#include "cli/cli_support.hpp"
#include "cli/experiments_command.hpp"
#include "plots/line_chart.hpp"
#include "text/joint_text.hpp"
#include "ulel/experiments/thesis_e3.hpp"

namespace ulel::app {
namespace {

/// JSON key for each estimator of the run. "smo" is the product's SMO (thesis gains and
/// implicit discretization, boundary layer + measured velocity, see ulel/observe/observer_factory.hpp);
/// "smo_thesis" is the observer exactly as ch. 5 specifies it.
QString keyFor(const std::string& label) {
  if (label == "smo-bl-mv") return QStringLiteral("smo");
  if (label == "smo") return QStringLiteral("smo_thesis");
  QString k = QString::fromStdString(label);
  return k.replace(QLatin1Char('-'), QLatin1Char('_'));
}

/// `v` (N·m per joint) in percent of the run's interaction-torque amplitude.
Vec3 percentOfAmplitude(const experiments::ThesisE3Result& r, const Vec3& v) {
  return 100.0 * v.cwiseQuotient(r.tau_ext_amplitude_Nm);
}

/// A table's title, then its column headings, each padded to its width (negative: left-aligned).
QString tableHead(const QString& title, std::initializer_list<std::pair<QString, int>> columns) {
  QStringList headings;
  for (const auto& [heading, width] : columns) headings << QStringLiteral("%1").arg(heading, width);
  return title + QLatin1Char('\n') + headings.join(QLatin1Char(' ')) + QLatin1Char('\n');
}

QJsonObject scores(const experiments::ThesisE3Result& r) {
  QJsonObject o;
  for (const auto& s : r.observers) {
    QJsonObject e;
    e["tau_rms_error_Nm"] = toJson(s.tau_rms_error_Nm);
    e["tau_peak_error_Nm"] = toJson(s.tau_peak_error_Nm);
    e["dq_rms_error_radps"] = toJson(s.dq_rms_error_radps);
    e["tau_increment_rms_Nm"] = toJson(s.tau_increment_rms_Nm);
    e["tau_rms_error_percent_of_amplitude"] = toJson(percentOfAmplitude(r, s.tau_rms_error_Nm));
    e["onset_peak_error_Nm"] = toJson(s.onset_peak_error_Nm);
    e["onset_peak_error_percent_of_amplitude"] = toJson(percentOfAmplitude(r, s.onset_peak_error_Nm));
    e["settle_time_1_percent_s"] = toJson(s.settle_time_s);  // null: never back under 1 %
    o[keyFor(s.label)] = e;
  }
  return o;
}

QString table(const experiments::ThesisE3Result& r, const QString& title) {
  QString t = tableHead(title, {{QStringLiteral("estimator"), -12},
                                {QStringLiteral("RMS error N·m (j1 j2 j3)"), 30},
                                {QStringLiteral("peak error N·m (j1 j2 j3)"), 30},
                                {QStringLiteral("RMS % of amplitude j1 j2"), 26}});
  for (const auto& s : r.observers) {
    const Vec3 pct = percentOfAmplitude(r, s.tau_rms_error_Nm);
    t += QStringLiteral("%1 %2 %3 %4   %5 %6 %7   %8 %9\n")
             .arg(keyFor(s.label), -12)
             .arg(s.tau_rms_error_Nm[0], 9, 'f', 4)
             .arg(s.tau_rms_error_Nm[1], 9, 'f', 4)
             .arg(s.tau_rms_error_Nm[2], 9, 'f', 4)
             .arg(s.tau_peak_error_Nm[0], 8, 'f', 4)
             .arg(s.tau_peak_error_Nm[1], 8, 'f', 4)
             .arg(s.tau_peak_error_Nm[2], 8, 'f', 4)
             .arg(pct[0], 9, 'f', 2)
             .arg(pct[1], 8, 'f', 2);
  }
  return t;
}

QString settle(double s) { return std::isnan(s) ? QStringLiteral("never") : QString::number(s, 'f', 3); }

QString transientTable(const experiments::ThesisE3Result& r, const QString& title, bool with_settle) {
  QString t = tableHead(title, {{QStringLiteral("estimator"), -12},
                                {QStringLiteral("onset peak % of amplitude (j1 j2)"), 34},
                                {QStringLiteral("back under 1 % after (s, j1 j2)"), 32}});
  for (const auto& s : r.observers) {
    const Vec3 pct = percentOfAmplitude(r, s.onset_peak_error_Nm);
    t += QStringLiteral("%1 %2 %3 %4 %5\n")
             .arg(keyFor(s.label), -12)
             .arg(pct[0], 17, 'f', 2)
             .arg(pct[1], 16, 'f', 2)
             .arg(with_settle ? settle(s.settle_time_s[0]) : QStringLiteral("-"), 16)
             .arg(with_settle ? settle(s.settle_time_s[1]) : QStringLiteral("-"), 15);
  }
  return t;
}

/// Index of each plotted estimator in ObserverScore::label order.
constexpr int kSmoThesis = 0, kSmo = 3, kEkf = 4, kMomentum = 5, kSmMomentum = 6;
}  // namespace

ExperimentOutput runExperimentE3(const QString& plot_dir) {
  ExperimentOutput out;
  experiments::ThesisE3Config noisy;  // 40 dB on positions and velocities
  experiments::ThesisE3Config clean;
  clean.snr_db.reset();
  // Plots: the true tau_h and the estimates of the thesis SMO, the product SMO and the EKF, per joint;
  // the errors of the EKF, the momentum observer and sm_momentum at 40 dB; the onset transient noise-free.
  QVector<QPointF> truth[2], thesis_smo[2], smo[2], ekf[2];
  QVector<QPointF> err40[3][2], err0[3][2];  // ekf, momentum, sm_momentum
  constexpr int kErrorIndex[3] = {kEkf, kMomentum, kSmMomentum};
  if (!plot_dir.isEmpty()) {
    noisy.on_step = [&](double t, const Vec3& tau, const std::array<Vec3, experiments::kE3Estimators>& est) {
      if (static_cast<long>(t * 1000.0 + 0.5) % 10 != 0) return;
      for (int j = 0; j < 2; ++j) {
        truth[j].append(QPointF(t, tau[j]));
        thesis_smo[j].append(QPointF(t, est[kSmoThesis][j]));
        smo[j].append(QPointF(t, est[kSmo][j]));
        ekf[j].append(QPointF(t, est[kEkf][j]));
        for (int k = 0; k < 3; ++k) err40[k][j].append(QPointF(t, est[kErrorIndex[k]][j] - tau[j]));
      }
    };
    clean.on_step = [&](double t, const Vec3& tau, const std::array<Vec3, experiments::kE3Estimators>& est) {
      if (t < 4.5 || t > 8.0) return;
      for (int j = 0; j < 2; ++j) {
        for (int k = 0; k < 3; ++k) err0[k][j].append(QPointF(t, est[kErrorIndex[k]][j] - tau[j]));
      }
    };
  }
  const auto r40 = experiments::runThesisE3(noisy);
  for (int j = 0; j < 2 && !plot_dir.isEmpty(); ++j) {
    const QString name = jointKey(j);
    saveLineChart({QStringLiteral("E3: interaction torque at the %1, 40 dB (eqs. 5.18, 5.19)").arg(name),
                   QStringLiteral("t (s)"),
                   QStringLiteral("τ_h (N·m)"),
                   {{QStringLiteral("smo, thesis as specified"), thesis_smo[j]},
                    {QStringLiteral("ekf"), ekf[j]},
                    {QStringLiteral("smo (product)"), smo[j]},
                    {QStringLiteral("true τ_h"), truth[j]}},
                   1000,
                   420},
                  QDir(plot_dir).filePath(QStringLiteral("e3_tau_h_%1_40dB.png").arg(name)));
    saveLineChart({QStringLiteral("E3: interaction-torque estimation error at the %1, 40 dB").arg(name),
                   QStringLiteral("t (s)"),
                   QStringLiteral("τ̂_h − τ_h (N·m)"),
                   {{QStringLiteral("ekf"), err40[0][j]},
                    {QStringLiteral("momentum"), err40[1][j]},
                    {QStringLiteral("sm_momentum"), err40[2][j]}},
                   1000,
                   420},
                  QDir(plot_dir).filePath(QStringLiteral("e3_tau_h_error_%1_40dB.png").arg(name)));
  }
  const auto r0 = experiments::runThesisE3(clean);
  for (int j = 0; j < 2 && !plot_dir.isEmpty(); ++j) {
    const QString name = jointKey(j);
    saveLineChart({QStringLiteral("E3: error after the τ_ext onset (5 s) at the %1, noise-free").arg(name),
                   QStringLiteral("t (s)"),
                   QStringLiteral("τ̂_h − τ_h (N·m)"),
                   {{QStringLiteral("ekf"), decimate(err0[0][j])},
                    {QStringLiteral("momentum"), decimate(err0[1][j])},
                    {QStringLiteral("sm_momentum"), decimate(err0[2][j])}},
                   1000,
                   420},
                  QDir(plot_dir).filePath(QStringLiteral("e3_onset_error_%1_noise_free.png").arg(name)));
  }
  out.json["E3"] = scores(r40);
  out.json["E3_noise_free"] = scores(r0);
  const QString window = QStringLiteral("window %1–%2 s").arg(noisy.window_from_s).arg(noisy.window_to_s);
  out.table =
      QStringLiteral(
          "E3 — thesis §5.6: interaction-torque estimation, open loop (5.19), tau_ext (5.18) from 5 s.\n"
          "Thesis: figures only (the SMO's error converges to zero, the EKF's does not). Targets here:\n"
          "SMO RMS error on joints 1-2 below 5 % of the amplitude noise-free, below 20 % at 40 dB.\n") +
      table(r0, QStringLiteral("noise-free, ") + window) + QStringLiteral("\n") +
      table(r40, QStringLiteral("40 dB SNR on positions and velocities, ") + window) + QStringLiteral("\n") +
      transientTable(r0, QStringLiteral("after the tau_ext onset at 5 s, noise-free"), true) + QStringLiteral("\n") +
      transientTable(r40,
                     QStringLiteral("after the tau_ext onset at 5 s, 40 dB (under noise no estimator stays under 1 %)"),
                     false);
  return out;
}

}  // namespace ulel::app
