// E3 of `ulel experiments thesis`: thesis §5.6, the interaction-torque observers.
#include <QDir>
#include <QJsonArray>

#include "cli/cli_support.hpp"
#include "cli/experiments_command.hpp"
#include "plots/line_chart.hpp"
#include "ulel/experiments/thesis_e3.hpp"

namespace ulel::app {
namespace {

/// JSON key for each estimator of the run. "smo" is the product's SMO (thesis gains and
/// implicit discretization, boundary layer + measured velocity, see controller_factory.hpp);
/// "smo_thesis" is the observer exactly as ch. 5 specifies it.
QString keyFor(const std::string& label) {
  if (label == "smo-bl-mv") return QStringLiteral("smo");
  if (label == "smo") return QStringLiteral("smo_thesis");
  QString k = QString::fromStdString(label);
  return k.replace(QLatin1Char('-'), QLatin1Char('_'));
}

QJsonObject scores(const experiments::ThesisE3Result& r) {
  QJsonObject o;
  for (const auto& s : r.observers) {
    QJsonObject e;
    e["tau_rms_error_Nm"] = toJson(s.tau_rms_error_Nm);
    e["tau_peak_error_Nm"] = toJson(s.tau_peak_error_Nm);
    e["dq_rms_error_radps"] = toJson(s.dq_rms_error_radps);
    e["tau_increment_rms_Nm"] = toJson(s.tau_increment_rms_Nm);
    e["tau_rms_error_percent_of_amplitude"] =
        toJson(Vec3(100.0 * s.tau_rms_error_Nm.cwiseQuotient(r.tau_ext_amplitude_Nm)));
    o[keyFor(s.label)] = e;
  }
  return o;
}

QString table(const experiments::ThesisE3Result& r, const QString& title) {
  QString t = title + QStringLiteral("\n%1 %2 %3 %4\n")
                          .arg(QStringLiteral("estimator"), -12)
                          .arg(QStringLiteral("RMS error N·m (j1 j2 j3)"), 30)
                          .arg(QStringLiteral("peak error N·m (j1 j2 j3)"), 30)
                          .arg(QStringLiteral("RMS % of amplitude j1 j2"), 26);
  for (const auto& s : r.observers) {
    const Vec3 pct = 100.0 * s.tau_rms_error_Nm.cwiseQuotient(r.tau_ext_amplitude_Nm);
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
}  // namespace

ExperimentOutput runExperimentE3(const QString& plot_dir) {
  ExperimentOutput out;
  experiments::ThesisE3Config noisy;  // 40 dB on positions and velocities
  experiments::ThesisE3Config clean;
  clean.snr_db.reset();
  // Plots: the true tau_h and the estimates of the thesis SMO, the product SMO and the EKF, per joint.
  const char* joint_names[] = {"shoulder", "elbow"};
  QVector<QPointF> truth[2], thesis_smo[2], smo[2], ekf[2];
  if (!plot_dir.isEmpty()) {
    noisy.on_step = [&](double t, const Vec3& tau, const std::array<Vec3, 6>& est) {
      if (static_cast<long>(t * 1000.0 + 0.5) % 10 != 0) return;
      for (int j = 0; j < 2; ++j) {
        truth[j].append(QPointF(t, tau[j]));
        thesis_smo[j].append(QPointF(t, est[0][j]));
        smo[j].append(QPointF(t, est[3][j]));
        ekf[j].append(QPointF(t, est[4][j]));
      }
    };
  }
  const auto r40 = experiments::runThesisE3(noisy);
  for (int j = 0; j < 2 && !plot_dir.isEmpty(); ++j) {
    const QString name = QString::fromLatin1(joint_names[j]);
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
  }
  const auto r0 = experiments::runThesisE3(clean);
  out.json["E3"] = scores(r40);
  out.json["E3_noise_free"] = scores(r0);
  const QString window = QStringLiteral("window %1–%2 s").arg(noisy.window_from_s).arg(noisy.window_to_s);
  out.table = QStringLiteral(
                  "E3 — thesis §5.6: interaction-torque estimation, open loop (5.19), tau_ext (5.18) from 5 s.\n"
                  "Thesis: figures only (the SMO's error converges to zero, the EKF's does not). Targets here:\n"
                  "SMO RMS error on joints 1-2 below 5 % of the amplitude noise-free, below 20 % at 40 dB.\n") +
              table(r0, QStringLiteral("noise-free, ") + window) + QStringLiteral("\n") +
              table(r40, QStringLiteral("40 dB SNR on positions and velocities, ") + window);
  return out;
}

}  // namespace ulel::app
