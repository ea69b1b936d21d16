#pragma once
// Pieces of `ulel experiments thesis`: each experiment prints its table beside
// the thesis's numbers, fills its JSON section and optionally draws its plots.
#include <QJsonObject>
#include <QString>

namespace ulel::app {

struct ExperimentOutput {
  QString table;     ///< human-readable, ours beside the thesis's
  QJsonObject json;  ///< keys as the acceptance checks name them
};

/// E1, Table 3.1: the ch. 3 adaptive controller with and without its online estimator.
[[nodiscard]] ExperimentOutput runExperimentE1(const QString& plot_dir);
/// E2, Table 4.1: AITSMC with no subject, subject A and subject B. plot_dir empty: no plots.
[[nodiscard]] ExperimentOutput runExperimentE2(const QString& plot_dir);
/// E3, §5.6: SMO against the EKF and the momentum observer, 40 dB and noise-free.
[[nodiscard]] ExperimentOutput runExperimentE3(const QString& plot_dir);

}  // namespace ulel::app
