#include "gui/review/sessions_table_model.hpp"

#include <QApplication>
#include <QStyle>

#include "text/joint_text.hpp"

namespace ulel::app {

using report::kTrendMetrics;
using report::TrendMetric;

void SessionsTableModel::setReport(const ProgressReport& report) {
  beginResetModel();
  report_ = report;
  endResetModel();
}

int SessionsTableModel::metricColumn(TrendMetric metric, int joint) noexcept {
  return FirstMetric + static_cast<int>(metric) * kJoints + joint;
}

int SessionsTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(report_.sessions.size());
}

int SessionsTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : FirstMetric + static_cast<int>(kTrendMetrics.size()) * kJoints;
}

QVariant SessionsTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const auto& s = report_.sessions[static_cast<std::size_t>(index.row())];
  const int c = index.column();
  if (c >= FirstMetric) {
    const auto metric = static_cast<TrendMetric>((c - FirstMetric) / kJoints);
    const int joint = (c - FirstMetric) % kJoints;
    const auto v = report::metricValue(s.joints[static_cast<std::size_t>(joint)], metric);
    if (role == Qt::DisplayRole) return report::formatNumber(v, report::metricPrecision(metric));
    if (role == Qt::UserRole) return v ? QVariant(*v) : QVariant();
    if (role == Qt::TextAlignmentRole) return QVariant(Qt::AlignRight | Qt::AlignVCenter);
    if (role == Qt::ToolTipRole && !v && metric >= TrendMetric::Stiffness &&
        s.joints[static_cast<std::size_t>(joint)].passive_fit_note)
      return tr("Withheld: %1")
          .arg(QString::fromStdString(*s.joints[static_cast<std::size_t>(joint)].passive_fit_note));
    return {};
  }
  switch (role) {
    case Qt::DisplayRole:
      switch (c) {
        case Date:
          return report::formatDateTime(report::parseStoredTime(s.date));
        case Protocol:
          return QString::fromStdString(s.protocol_name);
        case Therapist:
          return s.therapist ? QString::fromStdString(*s.therapist) : QStringLiteral("—");
        case Status:
          return report::statusText(s.status);
        case Duration:
          return report::formatDuration(s.duration_s);
        case Samples:
          return QLocale().toString(static_cast<qlonglong>(s.samples));
        default:
          return {};
      }
    case Qt::UserRole:
      switch (c) {
        case Date:
          return static_cast<qlonglong>(s.session_id);
        case Duration:
          return s.duration_s ? QVariant(*s.duration_s) : QVariant();
        default:
          return {};
      }
    case Qt::DecorationRole:
      if (c != Status) return {};
      // The status also has an icon and a word: colour never carries it alone.
      switch (s.status) {
        case session::SessionStatus::Completed:
          return QApplication::style()->standardIcon(QStyle::SP_DialogApplyButton);
        case session::SessionStatus::Stopped:
          return QApplication::style()->standardIcon(QStyle::SP_MediaStop);
        case session::SessionStatus::Faulted:
        case session::SessionStatus::Interrupted:
          return QApplication::style()->standardIcon(QStyle::SP_MessageBoxWarning);
        case session::SessionStatus::Running:
          return QApplication::style()->standardIcon(QStyle::SP_MediaPlay);
      }
      return {};
    case Qt::ToolTipRole:
      if (c == Protocol) return QString::fromStdString(s.protocol_id);
      return {};
    case Qt::TextAlignmentRole:
      return c == Duration || c == Samples ? QVariant(Qt::AlignRight | Qt::AlignVCenter) : QVariant();
    default:
      return {};
  }
}

QVariant SessionsTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
    return QAbstractTableModel::headerData(section, orientation, role);
  switch (section) {
    case Date:
      return tr("Date");
    case Protocol:
      return tr("Protocol");
    case Therapist:
      return tr("Therapist");
    case Status:
      return tr("Status");
    case Duration:
      return tr("Duration");
    case Samples:
      return tr("Samples");
    default:
      break;
  }
  if (section < FirstMetric || section >= columnCount()) return {};
  const auto metric = static_cast<TrendMetric>((section - FirstMetric) / kJoints);
  const int joint = (section - FirstMetric) % kJoints;
  return tr("%1 %2\n(%3)").arg(report::metricShortName(metric), jointLabel(joint), report::metricUnit(metric));
}

void SessionsTableModel::retranslate() {
  Q_EMIT headerDataChanged(Qt::Horizontal, 0, columnCount() - 1);
  if (rowCount() > 0) Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
}

}  // namespace ulel::app
