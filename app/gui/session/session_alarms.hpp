#pragma once
// The alarms of a running session, for the session screen's list: every safety trip and alarm
// event the service's display tap delivers (SessionService::drainEvents), sorted by priority
// (safety trip, spasm, storage fault, timing) and then by time, each waiting for the
// therapist's acknowledgement. The text comes from text/event_text.hpp (translated, degrees);
// each priority has its own icon and words as well as its colour (colour never alone).
//
// Rules live here, not in the widget: which event is an alarm, its priority, and that an
// acknowledged alarm stays in the list (greyed, "acknowledged") until the next session.
// GUI thread only.
#include <QAbstractListModel>
#include <QIcon>
#include <QString>
#include <cstdint>
#include <optional>
#include <vector>

#include "session/session_records.hpp"
#include "ulel/session/telemetry.hpp"

namespace ulel::app {

/// Highest first.
enum class AlarmPriority : std::uint8_t { SafetyTrip, Spasm, StorageFault, Timing };

/// The alarm priority of an event; nullopt for events that are not alarms (transitions,
/// commands, information such as a spasm that subsided).
[[nodiscard]] std::optional<AlarmPriority> alarmPriority(const session::SessionEvent& e) noexcept;
/// The event as the database stores it (stable keys), for eventText().
[[nodiscard]] StoredEvent toStoredEvent(const session::SessionEvent& e);

class SessionAlarmModel : public QAbstractListModel {
  Q_OBJECT
 public:
  enum Role { PriorityRole = Qt::UserRole + 1, AcknowledgedRole, TimeRole, CodeRole };

  explicit SessionAlarmModel(QObject* parent = nullptr);

  /// Adds e if it is an alarm; returns true if it did.
  bool add(const session::SessionEvent& e);
  /// A timing alarm the GUI itself raises (the display path dropped samples), with its text.
  void addTiming(double t_s, const QString& text);
  /// Acknowledges the alarm in `row`; false if there is none or it already was.
  bool acknowledge(int row);
  /// Acknowledges every alarm; returns how many were waiting.
  int acknowledgeAll();
  void clear();

  [[nodiscard]] int unacknowledgedCount() const noexcept;
  [[nodiscard]] int count(AlarmPriority p) const noexcept;

  [[nodiscard]] static QString priorityText(AlarmPriority p);
  [[nodiscard]] static QIcon priorityIcon(AlarmPriority p);

  int rowCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;

 Q_SIGNALS:
  void unacknowledgedCountChanged(int count);

 private:
  struct Alarm {
    AlarmPriority priority;
    double t_s;
    StoredEvent event;  ///< text re-made at each data() call: follows a language switch
    QString gui_text;   ///< alarms the GUI raises (no event)
    bool acknowledged = false;
  };
  void insert(Alarm a);
  [[nodiscard]] QString text(const Alarm& a) const;

  std::vector<Alarm> alarms_;  // priority, then time
};

}  // namespace ulel::app
