#include "gui/patients/patient_table_model.hpp"

#include <QBrush>
#include <QColor>
#include <QDateTime>
#include <QLocale>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>
#include <algorithm>
#include <array>

#include "text/joint_text.hpp"

namespace ulel::app {
namespace {

QString lastSessionText(const std::optional<std::string>& iso) {
  if (!iso) return PatientTableModel::tr("never");
  const QDateTime at = QDateTime::fromString(QString::fromStdString(*iso), Qt::ISODateWithMs);
  if (!at.isValid()) return QString::fromStdString(iso->substr(0, 10));
  return QLocale().toString(at.toLocalTime().date(), QLocale::ShortFormat);
}

/// Lower RTE first: improving patients come first when sorted ascending.
int trendOrder(RteTrend t) {
  switch (t) {
    case RteTrend::Down:
      return 0;
    case RteTrend::Steady:
      return 1;
    case RteTrend::Up:
      return 2;
    case RteTrend::Unknown:
      break;
  }
  return 3;
}

QString trendTooltip(const RecentRte& r, int joint) {
  if (!r.last_percent || !r.previous_percent)
    return PatientTableModel::tr("%1: fewer than two completed sessions with an RTE").arg(jointLabel(joint));
  return PatientTableModel::tr("%1 RTE: %2 % in the last completed session, %3 % in the one before")
      .arg(jointLabel(joint), QLocale().toString(*r.last_percent, 'f', 1),
           QLocale().toString(*r.previous_percent, 'f', 1));
}

QString mcvTooltip(const RecentMcv& m, int joint) {
  if (!m.last_Nm || !m.previous_Nm)
    return PatientTableModel::tr("%1: fewer than two completed sessions with an MCV").arg(jointLabel(joint));
  return PatientTableModel::tr("%1 MCV: %2 N·m in the last completed session, %3 N·m in the one before")
      .arg(jointLabel(joint), QLocale().toString(*m.last_Nm, 'f', 2), QLocale().toString(*m.previous_Nm, 'f', 2));
}

/// An arrow pointing down, up or right, or a dash, in `colour`, drawn at 1x and 2x.
QIcon drawTrendIcon(RteTrend trend, const QColor& colour) {
  QIcon icon;
  for (const int scale : {1, 2}) {
    constexpr int kSide = 16;
    QPixmap pixmap(kSide * scale, kSide * scale);
    pixmap.setDevicePixelRatio(scale);
    pixmap.fill(Qt::transparent);
    QPainter p(&pixmap);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(Qt::NoPen);
    p.setBrush(colour);
    if (trend == RteTrend::Unknown) {
      p.drawRoundedRect(QRectF(3, 7, 10, 2.5), 1, 1);
    } else {
      // An arrow pointing right (shaft and head), turned for down and up.
      QPainterPath arrow;
      arrow.addRect(QRectF(-6, -1.5, 7, 3));
      arrow.moveTo(0, -5.5);
      arrow.lineTo(6.5, 0);
      arrow.lineTo(0, 5.5);
      arrow.closeSubpath();
      p.translate(kSide / 2.0, kSide / 2.0);
      if (trend == RteTrend::Down) p.rotate(90);
      if (trend == RteTrend::Up) p.rotate(-90);
      p.drawPath(arrow.simplified());
    }
    p.end();
    icon.addPixmap(pixmap);
  }
  return icon;
}

QColor trendColour(RteTrend t) {
  switch (t) {
    case RteTrend::Down:
      return {0x2e, 0x7d, 0x32};
    case RteTrend::Up:
      return {0xb2, 0x3c, 0x17};
    default:
      break;
  }
  return {0x61, 0x61, 0x61};
}

}  // namespace

QString trendText(RteTrend trend) {
  switch (trend) {
    case RteTrend::Down:
      return PatientTableModel::tr("better");
    case RteTrend::Up:
      return PatientTableModel::tr("worse");
    case RteTrend::Steady:
      return PatientTableModel::tr("steady");
    case RteTrend::Unknown:
      break;
  }
  return PatientTableModel::tr("n/a", "no trend: fewer than two completed sessions with the value");
}

QIcon trendIcon(RteTrend trend) { return drawTrendIcon(trend, trendColour(trend)); }

PatientTableModel::PatientTableModel(QObject* parent)
    : RowsTableModel(ColumnCount, parent),
      icons_{trendIcon(RteTrend::Unknown), trendIcon(RteTrend::Down), trendIcon(RteTrend::Steady),
             trendIcon(RteTrend::Up)} {}

std::optional<int> PatientTableModel::rowOf(std::int64_t id) const {
  for (std::size_t i = 0; i < rows_.size(); ++i)
    if (rows_[i].patient.id == id) return static_cast<int>(i);
  return std::nullopt;
}

int PatientTableModel::jointOfColumn(int column) noexcept {
  if (column >= ShoulderTrend && column <= WristTrend) return column - ShoulderTrend;
  return -1;
}

RteTrend PatientTableModel::trend(int row, int joint, TrendMetric metric) const {
  const PatientOverview& o = rows_.at(static_cast<std::size_t>(row));
  const auto j = static_cast<std::size_t>(joint);
  return metric == TrendMetric::Rte ? o.rte.at(j).trend() : o.mcv.at(j).trend();
}

QVariant PatientTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() < 0 || index.row() >= rowCount()) return {};
  const PatientOverview& o = rows_[static_cast<std::size_t>(index.row())];
  const int joint = jointOfColumn(index.column());
  if (role == kPatientIdRole) return QVariant::fromValue<qlonglong>(o.patient.id);
  if (role == kArchivedRole) return o.patient.archived();
  if (joint >= 0) {
    const auto j = static_cast<std::size_t>(joint);
    const RteTrend rte = o.rte[j].trend();
    const RteTrend mcv = o.mcv[j].trend();
    switch (role) {
      case Qt::DisplayRole:
        return tr("RTE %1").arg(trendText(rte)) + QLatin1Char('\n') + tr("MCV %1").arg(trendText(mcv));
      case Qt::AccessibleTextRole:
        return tr("%1: RTE %2, MCV %3").arg(jointLabel(joint), trendText(rte), trendText(mcv));
      case kTrendLinesRole: {
        QVariantList lines;
        for (const TrendMetric m : kTrendMetrics) {
          const RteTrend t = m == TrendMetric::Rte ? rte : mcv;
          TrendLine line;
          line.icon = icons_[static_cast<std::size_t>(t)];
          line.text = m == TrendMetric::Rte ? tr("RTE %1").arg(trendText(t)) : tr("MCV %1").arg(trendText(t));
          // Repeats the icon and the word; never the only sign. Archived rows are grey.
          if (o.patient.archived())
            line.colour = QColor(0x75, 0x75, 0x75);
          else if (t == RteTrend::Down || t == RteTrend::Up)
            line.colour = trendColour(t);
          lines.push_back(QVariant::fromValue(line));
        }
        return lines;
      }
      case kSortRole:  // improving first: by the RTE's trend, then by the MCV's
        return trendOrder(rte) * 4 + trendOrder(mcv);
      case Qt::ToolTipRole:
        return trendTooltip(o.rte[j], joint) + QLatin1Char('\n') + mcvTooltip(o.mcv[j], joint);
      case Qt::ForegroundRole:
        if (o.patient.archived()) return QBrush(QColor(0x75, 0x75, 0x75));
        return {};
      default:
        return {};
    }
  }
  if (role == Qt::DisplayRole || role == Qt::AccessibleTextRole) {
    switch (index.column()) {
      case Identifier:
        return o.patient.archived() ? tr("%1 (archived)").arg(QString::fromStdString(o.patient.data.identifier))
                                    : QString::fromStdString(o.patient.data.identifier);
      case Name:
        return QString::fromStdString(o.patient.data.name);
      case LastSession:
        return lastSessionText(o.last_session_at);
      case SessionsDone:
        return QLocale().toString(o.sessions_completed);
      default:
        return {};
    }
  }
  if (role == kSortRole) {
    switch (index.column()) {
      case Identifier:
        return QString::fromStdString(o.patient.data.identifier);
      case Name:
        return QString::fromStdString(o.patient.data.name);
      case LastSession:  // ISO-8601 UTC sorts as text; never seen sorts first
        return o.last_session_at ? QString::fromStdString(*o.last_session_at) : QString();
      case SessionsDone:
        return o.sessions_completed;
      default:
        return {};
    }
  }
  if (role == Qt::ForegroundRole && o.patient.archived()) return QBrush(QColor(0x75, 0x75, 0x75));
  if (role == Qt::TextAlignmentRole && index.column() == SessionsDone)
    return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
  return {};
}

QVariant PatientTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  if (role == Qt::ToolTipRole && section == SessionsDone) return tr("Sessions completed (stopped ones not counted)");
  if (role == Qt::ToolTipRole && section == LastSession) return tr("Date of the last session, whatever its outcome");
  if (role == Qt::ToolTipRole && jointOfColumn(section) >= 0)
    return tr("Trends of the %1 over the last two completed sessions. RTE (tracking error): lower is better, the "
              "arm followed the prescribed motion more closely. MCV (maximal control torque |u|): lower is better, "
              "the drive needed less torque to move the limb. The arrow shows the way the value went; steady: "
              "within 5 %; n/a: fewer than two completed sessions with the value.")
        .arg(jointLabel(jointOfColumn(section)));
  if (role != Qt::DisplayRole) return {};
  switch (section) {
    case Identifier:
      return tr("ID");
    case Name:
      return tr("Name");
    case LastSession:
      return tr("Last\nsession");
    case SessionsDone:
      return tr("Sessions\ndone");
    case ShoulderTrend:
      return tr("Shoulder\ntrends");
    case ElbowTrend:
      return tr("Elbow\ntrends");
    case WristTrend:
      return tr("Wrist\ntrends");
    default:
      return {};
  }
}

}  // namespace ulel::app
