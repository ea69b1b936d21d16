#include "gui/session/session_alarms.hpp"

#include <QApplication>
#include <QColor>
#include <QFont>
#include <QLocale>
#include <QStyle>
#include <algorithm>
#include <cstring>

#include "text/event_text.hpp"
#include "ulel/session/event_code.hpp"
#include "ulel/session/phase.hpp"
#include "ulel/session/session_command.hpp"

namespace ulel::app {

using session::EventCode;

std::optional<AlarmPriority> alarmPriority(const session::SessionEvent& e) noexcept {
  if (e.kind != session::EventKind::SafetyTrip && e.kind != session::EventKind::Alarm) return std::nullopt;
  switch (e.code) {
    case EventCode::SpasmTrip:
    case EventCode::SpasmTorqueSaturation:
    case EventCode::SpasmMaxReached:
    case EventCode::SpasmNotSubsiding:
      return AlarmPriority::Spasm;
    case EventCode::RecordingFault:
    case EventCode::RecordingFaultStop:
    case EventCode::RecordingStalled:
    case EventCode::SamplesLost:
    case EventCode::StorageRetry:
      return AlarmPriority::StorageFault;
    case EventCode::SchedFifoDenied:
    case EventCode::MemlockDenied:
      return AlarmPriority::Timing;
    default:
      // Every other trip (range, speed, torque, tracking, interaction, watchdog, backend, limit
      // switch, pre-checks) and alarm (saturated command, maximum length, a failed deactivation).
      return AlarmPriority::SafetyTrip;
  }
}

StoredEvent toStoredEvent(const session::SessionEvent& e) {
  StoredEvent s;
  s.t_s = e.t_s;
  s.kind = e.kind;
  s.joint = e.joint;
  s.value = e.value;
  s.limit = e.limit;
  s.message.assign(e.message.data(), strnlen(e.message.data(), e.message.size()));
  s.code = session::toString(e.code);
  if (e.code == EventCode::Transition) {
    s.from_phase = session::toString(e.from);
    s.to_phase = session::toString(e.to);
  }
  if (e.code == EventCode::CommandAccepted || e.code == EventCode::CommandRefused)
    s.command = session::toString(e.command);
  if (e.code == EventCode::CommandRefused) s.refusal = session::toString(e.refusal);
  return s;
}

SessionAlarmModel::SessionAlarmModel(QObject* parent) : QAbstractListModel(parent) {}

bool SessionAlarmModel::add(const session::SessionEvent& e) {
  const auto p = alarmPriority(e);
  if (!p) return false;
  insert({*p, e.t_s, toStoredEvent(e), QString(), false});
  return true;
}

void SessionAlarmModel::addTiming(double t_s, const QString& text) {
  insert({AlarmPriority::Timing, t_s, {}, text, false});
}

void SessionAlarmModel::insert(Alarm a) {
  const auto it = std::upper_bound(alarms_.begin(), alarms_.end(), a, [](const Alarm& x, const Alarm& y) {
    return x.priority != y.priority ? x.priority < y.priority : x.t_s < y.t_s;
  });
  const int row = static_cast<int>(it - alarms_.begin());
  beginInsertRows({}, row, row);
  alarms_.insert(it, std::move(a));
  endInsertRows();
  Q_EMIT unacknowledgedCountChanged(unacknowledgedCount());
}

bool SessionAlarmModel::acknowledge(int row) {
  if (row < 0 || row >= rowCount() || alarms_[static_cast<std::size_t>(row)].acknowledged) return false;
  alarms_[static_cast<std::size_t>(row)].acknowledged = true;
  Q_EMIT dataChanged(index(row), index(row));
  Q_EMIT unacknowledgedCountChanged(unacknowledgedCount());
  return true;
}

int SessionAlarmModel::acknowledgeAll() {
  int n = 0;
  for (auto& a : alarms_) {
    if (a.acknowledged) continue;
    a.acknowledged = true;
    ++n;
  }
  if (n > 0) {
    Q_EMIT dataChanged(index(0), index(rowCount() - 1));
    Q_EMIT unacknowledgedCountChanged(0);
  }
  return n;
}

void SessionAlarmModel::clear() {
  beginResetModel();
  alarms_.clear();
  endResetModel();
  Q_EMIT unacknowledgedCountChanged(0);
}

int SessionAlarmModel::unacknowledgedCount() const noexcept {
  return static_cast<int>(
      std::count_if(alarms_.begin(), alarms_.end(), [](const Alarm& a) { return !a.acknowledged; }));
}

int SessionAlarmModel::count(AlarmPriority p) const noexcept {
  return static_cast<int>(
      std::count_if(alarms_.begin(), alarms_.end(), [p](const Alarm& a) { return a.priority == p; }));
}

QString SessionAlarmModel::priorityText(AlarmPriority p) {
  switch (p) {
    case AlarmPriority::SafetyTrip:
      return tr("Safety trip");
    case AlarmPriority::Spasm:
      return tr("Spasm");
    case AlarmPriority::StorageFault:
      return tr("Storage fault");
    case AlarmPriority::Timing:
      return tr("Timing");
  }
  return {};
}

QIcon SessionAlarmModel::priorityIcon(AlarmPriority p) {
  QStyle* s = QApplication::style();
  switch (p) {
    case AlarmPriority::SafetyTrip:
      return s->standardIcon(QStyle::SP_MessageBoxCritical);
    case AlarmPriority::Spasm:
      return s->standardIcon(QStyle::SP_MessageBoxWarning);
    case AlarmPriority::StorageFault:
      return s->standardIcon(QStyle::SP_DriveHDIcon);
    case AlarmPriority::Timing:
      return s->standardIcon(QStyle::SP_MessageBoxInformation);
  }
  return {};
}

QString SessionAlarmModel::text(const Alarm& a) const {
  const QString what = a.gui_text.isEmpty() ? eventText(a.event) : a.gui_text;
  const QString line = tr("%1 at %2 s: %3").arg(priorityText(a.priority), QLocale().toString(a.t_s, 'f', 1), what);
  return a.acknowledged ? tr("%1 (acknowledged)").arg(line) : line;
}

int SessionAlarmModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(alarms_.size());
}

QVariant SessionAlarmModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const Alarm& a = alarms_[static_cast<std::size_t>(index.row())];
  switch (role) {
    case Qt::DisplayRole:
    case Qt::AccessibleTextRole:
      return text(a);
    case Qt::DecorationRole:
      return priorityIcon(a.priority);
    case Qt::ForegroundRole:
      if (a.acknowledged) return QColor(Qt::darkGray);
      return a.priority == AlarmPriority::SafetyTrip ? QColor(0xb7, 0x1c, 0x1c)
             : a.priority == AlarmPriority::Spasm    ? QColor(0xe6, 0x51, 0x00)
                                                     : QVariant();
    case Qt::FontRole: {
      QFont f;
      f.setBold(!a.acknowledged);
      return f;
    }
    case PriorityRole:
      return static_cast<int>(a.priority);
    case AcknowledgedRole:
      return a.acknowledged;
    case TimeRole:
      return a.t_s;
    case CodeRole:
      return QString::fromStdString(a.event.code);
    default:
      return {};
  }
}

}  // namespace ulel::app
