#include "report/report_text.hpp"

#include <QCoreApplication>
#include <cmath>

namespace ulel::app::report {

QString metricKey(TrendMetric m) {
  switch (m) {
    case TrendMetric::Rte:
      return QStringLiteral("rte");
    case TrendMetric::Mcv:
      return QStringLiteral("mcv");
    case TrendMetric::TauHRms:
      return QStringLiteral("tau-h-rms");
    case TrendMetric::TauHPeak:
      return QStringLiteral("tau-h-peak");
    case TrendMetric::Stiffness:
      return QStringLiteral("stiffness");
    case TrendMetric::Viscosity:
      return QStringLiteral("viscosity");
  }
  return QStringLiteral("unknown");
}

QString metricTitle(TrendMetric m) {
  switch (m) {
    case TrendMetric::Rte:
      return QCoreApplication::translate("ReportText", "Relative tracking error (RTE)");
    case TrendMetric::Mcv:
      return QCoreApplication::translate("ReportText", "Maximal control value (MCV)");
    case TrendMetric::TauHRms:
      return QCoreApplication::translate("ReportText", "Interaction torque τh, RMS");
    case TrendMetric::TauHPeak:
      return QCoreApplication::translate("ReportText", "Interaction torque τh, peak");
    case TrendMetric::Stiffness:
      return QCoreApplication::translate("ReportText", "Passive stiffness k");
    case TrendMetric::Viscosity:
      return QCoreApplication::translate("ReportText", "Passive viscosity b");
  }
  return {};
}

QString metricShortName(TrendMetric m) {
  switch (m) {
    case TrendMetric::Rte:
      return QCoreApplication::translate("ReportText", "RTE");
    case TrendMetric::Mcv:
      return QCoreApplication::translate("ReportText", "MCV");
    case TrendMetric::TauHRms:
      return QCoreApplication::translate("ReportText", "τh RMS");
    case TrendMetric::TauHPeak:
      return QCoreApplication::translate("ReportText", "τh peak");
    case TrendMetric::Stiffness:
      return QCoreApplication::translate("ReportText", "k");
    case TrendMetric::Viscosity:
      return QCoreApplication::translate("ReportText", "b");
  }
  return {};
}

QString metricUnit(TrendMetric m) {
  switch (m) {
    case TrendMetric::Rte:
      return QStringLiteral("%");
    case TrendMetric::Mcv:
    case TrendMetric::TauHRms:
    case TrendMetric::TauHPeak:
      return QStringLiteral("N·m");
    case TrendMetric::Stiffness:
      return QStringLiteral("N·m/rad");
    case TrendMetric::Viscosity:
      return QStringLiteral("N·m·s/rad");
  }
  return {};
}

int metricPrecision(TrendMetric m) noexcept {
  switch (m) {
    case TrendMetric::Rte:
      return 3;
    case TrendMetric::Mcv:
      return 2;
    case TrendMetric::TauHRms:
    case TrendMetric::TauHPeak:
    case TrendMetric::Stiffness:
      return 3;
    case TrendMetric::Viscosity:
      return 4;
  }
  return 3;
}

std::optional<double> metricValue(const database::JointResult& r, TrendMetric m) noexcept {
  switch (m) {
    case TrendMetric::Rte:
      return r.rte_percent;
    case TrendMetric::Mcv:
      return r.mcv_Nm;
    case TrendMetric::TauHRms:
      return r.tau_h_rms_Nm;
    case TrendMetric::TauHPeak:
      return r.tau_h_peak_Nm;
    case TrendMetric::Stiffness:
      return r.stiffness_Nm_per_rad;
    case TrendMetric::Viscosity:
      return r.viscosity_Nms_per_rad;
  }
  return std::nullopt;
}

QString statusText(session::SessionStatus s) {
  switch (s) {
    case session::SessionStatus::Running:
      return QCoreApplication::translate("ReportText", "running");
    case session::SessionStatus::Completed:
      return QCoreApplication::translate("ReportText", "completed");
    case session::SessionStatus::Stopped:
      return QCoreApplication::translate("ReportText", "stopped");
    case session::SessionStatus::Faulted:
      return QCoreApplication::translate("ReportText", "faulted");
    case session::SessionStatus::Interrupted:
      return QCoreApplication::translate("ReportText", "interrupted");
  }
  return {};
}

QDateTime parseStoredTime(const std::string& iso_utc) {
  const QString text = QString::fromStdString(iso_utc);
  QDateTime t = QDateTime::fromString(text, Qt::ISODateWithMs);
  if (!t.isValid()) t = QDateTime::fromString(text, Qt::ISODate);
  if (!t.isValid()) return {};
  // Stored times are UTC; a text without an offset is read as UTC too.
  if (t.timeSpec() == Qt::LocalTime) t.setTimeSpec(Qt::UTC);
  return t.toUTC();
}

QString formatDateTime(const QDateTime& t, const QLocale& locale) {
  if (!t.isValid()) return QStringLiteral("—");
  return locale.toString(t.toLocalTime(), QLocale::ShortFormat);
}

QString formatNumber(const std::optional<double>& v, int precision, const QLocale& locale) {
  if (!v || !std::isfinite(*v)) return QStringLiteral("—");
  return locale.toString(*v, 'f', precision);
}

QString formatDuration(const std::optional<double>& seconds) {
  if (!seconds || !std::isfinite(*seconds) || *seconds < 0) return QStringLiteral("—");
  const auto total = static_cast<long long>(std::llround(*seconds));
  const long long h = total / 3600, m = (total / 60) % 60, s = total % 60;
  if (h > 0) return QStringLiteral("%1:%2:%3").arg(h).arg(m, 2, 10, QLatin1Char('0')).arg(s, 2, 10, QLatin1Char('0'));
  return QStringLiteral("%1:%2").arg(m).arg(s, 2, 10, QLatin1Char('0'));
}

}  // namespace ulel::app::report
