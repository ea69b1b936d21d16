#include "report/csv_export.hpp"

#include <QLocale>
#include <QString>
#include <QStringList>
#include <cmath>

#include "report/report_text.hpp"
#include "text/joint_text.hpp"

namespace ulel::app::report {
namespace {

QString textField(QString v) {
  if (!v.isEmpty() && QStringLiteral("=+-@").contains(v.front())) v.prepend(QLatin1Char('\''));
  if (v.contains(QLatin1Char(',')) || v.contains(QLatin1Char('"')) || v.contains(QLatin1Char('\n')) ||
      v.contains(QLatin1Char('\r')))
    return QLatin1Char('"') + v.replace(QLatin1Char('"'), QStringLiteral("\"\"")) + QLatin1Char('"');
  return v;
}

QString number(double v) {
  if (!std::isfinite(v)) return {};
  return QLocale::c().toString(v, 'g', QLocale::FloatingPointShortest);
}
QString number(const std::optional<double>& v) { return v ? number(*v) : QString(); }

void appendRow(QByteArray& out, const QStringList& fields) {
  out += fields.join(QLatin1Char(',')).toUtf8();
  out += "\r\n";
}

}  // namespace

QByteArray sessionsCsv(const database::ProgressReport& progress) {
  QStringList header{QStringLiteral("session_id"),    QStringLiteral("started_at"), QStringLiteral("protocol_id"),
                     QStringLiteral("protocol_name"), QStringLiteral("therapist"),  QStringLiteral("status"),
                     QStringLiteral("duration_s"),    QStringLiteral("samples")};
  const std::array<const char*, kTrendMetrics.size()> columns{
      "rte_percent", "mcv_Nm", "tau_h_rms_Nm", "tau_h_peak_Nm", "stiffness_Nm_per_rad", "viscosity_Nms_per_rad"};
  for (int j = 0; j < kJoints; ++j)
    for (const char* c : columns) header << QStringLiteral("%1_%2").arg(QLatin1String(c), jointKey(j));
  QByteArray out;
  appendRow(out, header);
  for (const auto& s : progress.sessions) {
    QStringList row{QString::number(s.session_id),
                    QString::fromStdString(s.date),
                    textField(QString::fromStdString(s.protocol_id)),
                    textField(QString::fromStdString(s.protocol_name)),
                    s.therapist ? textField(QString::fromStdString(*s.therapist)) : QString(),
                    QString::fromLatin1(session::toString(s.status)),
                    number(s.duration_s),
                    QString::number(s.samples)};
    for (int j = 0; j < kJoints; ++j)
      for (const TrendMetric m : kTrendMetrics) row << number(metricValue(s.joints[static_cast<std::size_t>(j)], m));
    appendRow(out, row);
  }
  return out;
}

QByteArray seriesCsv(const std::vector<database::RecordedSample>& samples) {
  QStringList header{QStringLiteral("t_s"), QStringLiteral("phase"), QStringLiteral("safety_flags")};
  for (int j = 0; j < kJoints; ++j)
    header << QStringLiteral("q_rad_%1").arg(jointKey(j)) << QStringLiteral("qd_rad_%1").arg(jointKey(j))
           << QStringLiteral("u_Nm_%1").arg(jointKey(j)) << QStringLiteral("tau_h_hat_Nm_%1").arg(jointKey(j));
  QByteArray out;
  out.reserve(static_cast<qsizetype>(samples.size()) * 160 + 256);
  appendRow(out, header);
  for (const auto& s : samples) {
    QStringList row{number(s.t_s), QString::fromLatin1(session::toString(s.phase)), QString::number(s.safety_flags)};
    for (std::size_t j = 0; j < kJoints; ++j)
      row << number(s.q_rad[j]) << number(s.qd_rad[j]) << number(s.u_Nm[j]) << number(s.tau_h_hat_Nm[j]);
    appendRow(out, row);
  }
  return out;
}

}  // namespace ulel::app::report
