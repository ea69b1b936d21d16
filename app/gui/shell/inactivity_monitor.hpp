#pragma once
// Automatic log-off after inactivity (Station settings: auto_logoff_min, default 10 min).
// An application-wide event filter restarts the timer on every input event (keys, mouse,
// wheel, touch) while someone is logged in. When it expires the station logs off, except while
// a session runs (Station::activeSession()): then nothing happens until the session has ended,
// and the full period starts again from there. Tests shorten the period with setTimeoutMs().
#include <QObject>
#include <QTimer>
#include <optional>

namespace ulel::app {

class Station;

class InactivityMonitor : public QObject {
  Q_OBJECT
 public:
  /// Installs itself as an event filter of the application.
  explicit InactivityMonitor(Station& station, QObject* parent = nullptr);
  ~InactivityMonitor() override;

  /// The period in ms: the override if set, else the station's auto_logoff_min.
  [[nodiscard]] int timeoutMs() const;
  /// Tests: a period in ms instead of the settings' minutes (nullopt: the settings again).
  void setTimeoutMs(std::optional<int> timeout_ms);
  /// The timer runs (someone is logged in and no session runs).
  [[nodiscard]] bool armed() const { return timer_.isActive(); }
  /// ms until the log-off (-1 if not armed).
  [[nodiscard]] int remainingMs() const { return timer_.remainingTime(); }

 Q_SIGNALS:
  /// The station was logged off for inactivity.
  void loggedOff();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  /// Arms (or re-arms) the timer if someone is logged in and no session runs; otherwise stops it.
  void restart();
  void expire();

  Station& station_;
  QTimer timer_;
  std::optional<int> override_ms_;
};

}  // namespace ulel::app
