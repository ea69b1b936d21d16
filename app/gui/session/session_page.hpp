#pragma once
// The Run-session screen: choose patient, protocol and backend (the simulated arm with subject,
// spasticity and simulated spasms, or the station's real robot when an admin has set one in the
// settings: StationRobot, shown here read-only), the pre-check panel (session_precheck.hpp; for the
// real robot the robot check of robot_precheck.hpp on a worker thread, with a busy indicator and
// one row per drive), Start / Pause / Resume / Stop and an emergency stop, live plots
// (live_plot.hpp), phase, set, repetition and time left (session_progress.hpp), the alarms that
// need acknowledgement (session_alarms.hpp), timing statistics, and the outcome, where the
// therapist writes the note on the session once it has ended (session/session_notes.hpp; the
// review and the PDF report show it).
//
// The page's code, by part: session_page.cpp (layout, texts), session_setup_form.cpp (the form and
// the request it makes), session_robot_panel.cpp (the station's robot and its check),
// session_precheck_panel.cpp, session_run_controls.cpp (start, commands, display frames, finish),
// session_outcome_view.cpp (outcome, note), session_page_tour.cpp (the screenshot tour only: its
// own simulated drives; no production path builds them).
//
// Threads. The SessionController (session/session_controller.hpp) owns the service and runs its
// construction and finish() (joining the engine, the brake handshake and deactivate, the storage
// drain) on a worker: this page never waits. It commands the service directly and, every kFrame_ms
// on the GUI thread, drains its display telemetry and events (try_lock, never blocking the engine)
// into the plots and the alarm list; once the service reports Ended the controller finishes it while
// the page shows "Stopping the robot…", then "Saving the session…", with the emergency stop live until
// the drives are disabled. No modal dialog ever opens here: errors and refusals show inline.
//
// The station's active session is set from the service's construction to its finish(), so the
// header's emergency stop and F12 reach it from every screen.
//
// Clock: real time (1 kHz wall clock) for the clinic. Lockstep (as fast as the CPU allows,
// deterministic) is for the tests and the tour only, through setClockMode(); no setting shows it.
#include <QPointer>
#include <QTimer>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "gui/session/session_precheck.hpp"
#include "gui/station.hpp"
#include "gui/station_page.hpp"
#include "session/robot_check.hpp"
#include "session/session_controller.hpp"
#include "session/session_request_error.hpp"
#include "session/session_service.hpp"
#include "ulel/session/backend_kind.hpp"
#include "ulel/session/telemetry.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QFutureWatcherBase;
class QGroupBox;
class QLabel;
class QLineEdit;
class QListView;
class QListWidget;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace ulel::app {

class LivePlot;
class SessionAlarmModel;
class SessionProgressTracker;

class SessionPage : public StationPage {
  Q_OBJECT
 public:
  static constexpr int kFrame_ms = 30;  ///< display refresh (>= 30 fps)

  explicit SessionPage(Station& station, QWidget* parent = nullptr);
  ~SessionPage() override;

  [[nodiscard]] QString title() const override { return tr("Run session"); }
  void retranslate() override;
  void activated() override;
  void tour(TourCamera& camera) override;

  /// Test and tour hook: lockstep instead of the clinic's real time (see above).
  void setClockMode(session::ClockMode clock) { clock_ = clock; }
  [[nodiscard]] session::ClockMode clockMode() const noexcept { return clock_; }
  /// Test and tour hook: the station robot's bus is this (a socketpair to simulated drives) instead of
  /// SocketCAN on its interface, and the drives step per SYNC (lockstep allowed). Empty: SocketCAN.
  void setRobotBus(std::function<hardware::can::SocketCanTransport()> open_bus, bool drives_on_sync_clock);
  /// The request the form describes now. A station robot whose settings do not make a backend (a device
  /// file that does not load, ...) leaves the simulated arm in it and says why in *robot_error.
  [[nodiscard]] SessionRequest request(QString* robot_error = nullptr) const;
  /// The station's real robot is the chosen backend.
  [[nodiscard]] bool robotChosen() const;
  /// Runs the robot check again (the "Check the robot" button); no-op unless robotChosen().
  void checkRobot();
  [[nodiscard]] bool robotCheckRunning() const noexcept { return robot_check_running_; }
  [[nodiscard]] const std::optional<RobotCheckReport>& robotReport() const noexcept { return robot_report_; }
  /// The running (or ended, not yet finished) service; nullptr otherwise.
  [[nodiscard]] SessionService* service() const noexcept { return controller_->service(); }
  /// Start was pressed and the service is being made on the worker (for the station's robot: its drives
  /// started up, NMT, SDO configuration, referencing, switch-on, seconds on a real bus), or a session made
  /// for a therapist who logged off meanwhile is being ended there; the page answers meanwhile.
  [[nodiscard]] bool robotStarting() const noexcept { return starting_ || discarding_; }
  /// The session has ended and the worker finishes it (stops the robot, stores the end).
  [[nodiscard]] bool finishing() const noexcept;
  [[nodiscard]] SessionController& controller() const noexcept { return *controller_; }
  /// The last finished session's outcome.
  [[nodiscard]] const std::optional<SessionOutcome>& outcome() const noexcept { return outcome_; }
  [[nodiscard]] const PreCheck& preCheck() const noexcept { return precheck_; }
  [[nodiscard]] bool databaseCheckRunning() const noexcept { return db_check_running_; }
  [[nodiscard]] LivePlot* plot() const noexcept { return plot_; }
  [[nodiscard]] SessionAlarmModel* alarms() const noexcept { return alarms_; }

  /// One display frame (the timer's slot; tests may call it).
  void frame();

 Q_SIGNALS:
  /// The session ended and its end is stored (outcome() holds it).
  void sessionFinished();

 private:
  /// The backend combo box's data: the backend table's names ("sim", "canopen").
  [[nodiscard]] static QString backendKey(session::BackendKind kind) {
    const std::string_view name = session::toString(kind);
    return QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size()));
  }
  void reloadChoices();
  void reloadBackends();
  void showBackendRows();
  /// The station's robot: the settings', or the tour's simulated drives.
  [[nodiscard]] StationRobot robotSettings() const;
  void tourRobot(TourCamera& camera, const std::function<bool(const std::function<bool()>&, int)>& wait);
  void runPreCheck();
  void startDatabaseCheck();
  void showPreCheck();
  void startSession();
  /// The rest of Start once the controller has made the service.
  void sessionPrepared();
  /// The controller's finish() has ended: the outcome, or why its end could not be stored.
  void sessionEnded(const std::optional<SessionOutcome>& outcome, const QString& error);
  void showFinishStage(SessionController::Stage stage);
  /// What the service's construction threw, as the pre-check and the message show it.
  void showPrepareError(const std::exception_ptr& error);
  void command(session::SessionCommand c);
  void showRefusal(session::SessionCommand c, session::CommandRefusal r);
  void refreshButtons();
  void refreshStatus();
  void finishSession();
  void showOutcome();
  void saveNote();
  void setFormEnabled(bool enabled);
  /// Marks the form's widget for the field a SessionRequestError names (none: clears the marks).
  void markField(SessionField field);

  session::ClockMode clock_ = session::ClockMode::WallClock;
  std::unique_ptr<SessionController> controller_;
  bool starting_ = false;    ///< the controller prepares the service
  bool discarding_ = false;  ///< it ends one prepared for a therapist who logged off meanwhile
  std::optional<std::int64_t> started_by_;
  std::unique_ptr<SessionProgressTracker> progress_;
  std::optional<SessionOutcome> outcome_;
  std::vector<session::TelemetrySample> samples_;  // reused each frame
  std::vector<session::SessionEvent> events_;      // reused each frame
  std::uint64_t display_dropped_reported_ = 0;
  double last_t_s_ = 0.0;
  QString message_;
  PreCheck precheck_;
  bool db_check_running_ = false;
  bool db_check_again_ = false;
  std::optional<std::string> db_problem_;
  bool db_checked_ = false;
  StationRobot robot_settings_;
  std::optional<StationRobot> tour_robot_;  // the settings the backend list was made from
  std::function<hardware::can::SocketCanTransport()> robot_bus_;
  bool robot_sync_clock_ = false;
  std::optional<RobotCheckReport> robot_report_;
  bool robot_check_running_ = false;
  bool robot_check_again_ = false;

  QTimer timer_;
  QGroupBox* setup_box_ = nullptr;
  QLabel* patient_label_ = nullptr;
  QComboBox* patient_ = nullptr;
  QLabel* protocol_label_ = nullptr;
  QComboBox* protocol_ = nullptr;
  QLabel* backend_label_ = nullptr;
  QComboBox* backend_ = nullptr;
  QLabel* subject_label_ = nullptr;
  QComboBox* subject_ = nullptr;
  QLabel* spasticity_label_ = nullptr;
  QDoubleSpinBox* spasticity_ = nullptr;
  QLabel* spasms_label_ = nullptr;
  QLineEdit* spasms_ = nullptr;
  QFormLayout* form_ = nullptr;
  QLabel* robot_label_ = nullptr;
  QLabel* robot_ = nullptr;
  QPushButton* robot_check_ = nullptr;
  QCheckBox* robot_reference_ = nullptr;  ///< the therapist confirms the reference pose (one session)
  QProgressBar* robot_progress_ = nullptr;
  QGroupBox* precheck_box_ = nullptr;
  QListWidget* precheck_list_ = nullptr;
  QPushButton* start_ = nullptr;
  QPushButton* pause_ = nullptr;
  QPushButton* resume_ = nullptr;
  QPushButton* stop_ = nullptr;
  QPushButton* estop_ = nullptr;
  QLabel* phase_ = nullptr;
  QLabel* set_rep_ = nullptr;
  QLabel* time_left_ = nullptr;
  QLabel* message_label_ = nullptr;
  QProgressBar* busy_ = nullptr;  ///< the worker prepares or finishes the session
  QGroupBox* alarm_box_ = nullptr;
  QListView* alarm_list_ = nullptr;
  QLabel* alarm_count_ = nullptr;
  QPushButton* acknowledge_ = nullptr;
  QPushButton* acknowledge_all_ = nullptr;
  QGroupBox* timing_box_ = nullptr;
  QLabel* timing_ = nullptr;
  QGroupBox* outcome_box_ = nullptr;
  QLabel* outcome_label_ = nullptr;
  QTableWidget* outcome_table_ = nullptr;
  QLabel* note_label_ = nullptr;
  QPlainTextEdit* note_ = nullptr;
  QPushButton* note_save_ = nullptr;
  QLabel* note_status_ = nullptr;
  LivePlot* plot_ = nullptr;
  SessionAlarmModel* alarms_ = nullptr;
};

}  // namespace ulel::app
