#pragma once
// The station: what every screen of the GUI shares. It owns the services of the GUI thread's
// database connection (storage/station_services.hpp), the logged-in actor, the user's settings,
// the language, and the session that is running (if any). Screens hold no business rule: they
// call the services (patients, accounts, reports, audit, devices, protocols, SessionService)
// through this object and show their answers.
//
// Threads: GUI thread only. The running SessionService is itself thread-safe; the station only
// keeps a pointer to it so that the always-visible emergency stop reaches it from any screen.
#include <QObject>
#include <QString>
#include <QTranslator>
#include <memory>
#include <optional>
#include <string>

#include "access/access_control.hpp"
#include "storage/station_services.hpp"
#include "ulel/session/backend_kind.hpp"

namespace ulel::app {

class SessionService;

/// Why the station logs off: the therapist asked (the log-off button), or inactivity.
enum class LogOffReason { Therapist, Inactivity };

/// The station's real robot, set by an admin (Settings): sessions may then run on it as well as on the
/// simulated arm. Becomes a CanRobotBackend through applyCanBackendChoice() (gui/session/robot_precheck.hpp).
struct StationRobot {
  bool can = false;       ///< false: no real robot here (the simulated arm only)
  QString interface;      ///< the CAN interface; empty: the device file's, else can0
  QString device_config;  ///< the device configuration file (JSON with its "can" object); empty: the built-in default
  int period_ms = 0;      ///< 1, 2, 5 or 10; 0: the device file's, else 1
  friend bool operator==(const StationRobot&, const StationRobot&) = default;
};

/// The backend a stored "robot/backend" setting names: the table's names (backend_kind.hpp), and the
/// names stored before them ("simulated", "can"); nothing stored, or anything else: the simulated arm.
[[nodiscard]] session::BackendKind storedBackend(const QString& stored);

/// The GUI settings (QSettings of the computer's user account the station runs under). Units are
/// always degrees in the UI.
struct StationSettings {
  QString language = QStringLiteral("en");  ///< "en" or "fr"
  int auto_logoff_min = 10;                 ///< inactivity before log-off, minutes (1..240)
  int recording_rate_hz = 100;              ///< rate of the stored series (the engine records at 1 kHz)
  StationRobot robot;
};

class Station : public QObject {
  Q_OBJECT
 public:
  /// Takes the GUI thread's connection (opened by the caller with openStationDatabase(): a
  /// foreign, newer or damaged file is refused before the station exists).
  explicit Station(std::unique_ptr<Database> db, QObject* parent = nullptr);
  ~Station() override;

  /// The services of the GUI thread's connection.
  [[nodiscard]] StationServices& services() noexcept { return *services_; }
  /// The connection itself, for the session service (which records on it).
  [[nodiscard]] Database& database() noexcept { return services_->database(); }
  [[nodiscard]] AccessControl& access() noexcept { return services_->access(); }
  [[nodiscard]] QString databasePath() const { return QString::fromStdString(services_->database().path()); }

  /// The logged-in actor (setup mode counts as logged in only while no login account exists).
  [[nodiscard]] const std::optional<Actor>& actor() const noexcept { return actor_; }
  void logIn(const Actor& actor);
  /// Refused (returns false) while a session runs. Emits loggingOff(reason) first, while the actor
  /// is still set: pages with unsaved edits discard them there and record that in the audit trail.
  bool logOff(LogOffReason reason = LogOffReason::Therapist);
  /// A page discards `what` (e.g. "unsaved edits of the patient form") of `subject` ("patient:P-1042") at a
  /// log-off: it is written to the audit trail (action kDraftDiscardAction) and the log, never silently.
  /// Call it while actor() is still the one logged in (on loggingOff); a failed audit write is logged.
  void recordDraftDiscard(LogOffReason reason, const std::string& subject, const std::string& what);

  [[nodiscard]] const StationSettings& settings() const noexcept { return settings_; }
  void setSettings(const StationSettings& s);
  /// Installs the translator for s.language at once; every widget gets a LanguageChange event.
  void applyLanguage();

  /// The patient the therapist works with (database row id; the patients screen sets it, the
  /// protocol, session and review screens follow it). nullopt: none chosen.
  [[nodiscard]] std::optional<std::int64_t> currentPatient() const noexcept { return current_patient_; }
  void setCurrentPatient(std::optional<std::int64_t> patient_id);

  /// The session that runs now (the session screen sets and clears it).
  [[nodiscard]] SessionService* activeSession() const noexcept { return active_session_; }
  void setActiveSession(SessionService* s);
  /// The emergency stop of the active session (no-op without one). Returns true if one was sent.
  bool emergencyStop();

 Q_SIGNALS:
  /// The station is about to log off (actor() is still the one logged in).
  void loggingOff(ulel::app::LogOffReason reason);
  void actorChanged();
  void settingsChanged();
  void activeSessionChanged(bool running);
  void currentPatientChanged();

 private:
  void loadSettings();
  void saveSettings() const;

  std::unique_ptr<StationServices> services_;
  std::optional<Actor> actor_;
  StationSettings settings_;
  QTranslator translator_;
  bool translator_installed_ = false;
  SessionService* active_session_ = nullptr;
  std::optional<std::int64_t> current_patient_;
};

}  // namespace ulel::app
