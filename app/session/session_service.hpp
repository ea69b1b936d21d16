#pragma once
// One therapy session, for every front end (the CLI's `session run` and `demo`,
// the GUI): the only place that wires backend, controller, observer, safety
// configuration, engine, recorder and storage together.
//
// Construction validates and prepares, in this order, and throws before anything
// is stored if any step fails:
//   1. the actor may run sessions (AccessControl: RunSessions; a custom device
//      configuration also needs ManageDeviceConfig);
//   2. the patient and the protocol exist, and the protocol fits the device and
//      the patient (session_setup.hpp: controller, observer, safety
//      configuration, simulated robot, trajectory, plan);
//   3. the station's device lock on the robot (another session on it is refused);
//   4. the backend is configured and activated (SessionEngine::prepare());
//      the real robot (CanRobotBackend): its bus opened and the drives started up
//      (configure, activate: Switched on, brakes on), then one sample read and
//      the trajectory planned from that MEASURED pose (planFromPose: outside the
//      range the session may use is a SessionRequestError, and the drives are switched
//      off again); the lock names the CAN interface. Lockstep over CAN only with
//      drives on the SYNC clock (CanRobotBackend::drives_on_sync_clock). Between
//      configure and activate the referencing: with confirm_reference_pose the
//      drives are referenced at the device's reference pose
//      (robot_referencing.hpp), and a drive still unreferenced refuses the
//      session (SessionRequestError naming the joint and what to do);
//   5. only then the session row (status 'running', audit 'session.start' by the
//      actor), the recorder's own connection, the storage sink, the
//      passive-resistance tap and the display tap (display_tap.hpp).
// The session then waits, brakes on, in phase Idle (state Ready) until start(). The real robot's
// drives are kept in touch meanwhile (SYNC, RPDOs with zero torque and brakes on, the master's
// heartbeat at the control period: BackendKeepAlive, on a thread of its own), so that a wait of any
// length before Start leaves their heartbeat consumers (0x1016) and 0x6007 untouched; start() hands
// the bus over to the engine's RT thread.
//
// Errors (front ends show what()):
//   AccessError / AccessDenied   the actor may not do this;
//   SessionRequestError          the request cannot run (the field it is about, a stable code) (unknown patient or
//   protocol, a
//                                protocol outside the device or patient range, bad
//                                simulated arm, busy robot, no database file);
//   SessionBackendError          the backend did not configure or activate;
//   database::DatabaseError      storage failed.
//
// Threads. Commands (start, pause, resume, stop, emergencyStop) and observation
// (phase, state, drain*) may be called from any thread; they never wait on the
// engine or the recorder (commands take a short service-side lock that serialises
// the command producers of the engine's mailbox, and nothing else takes it). The
// constructor and finish() use `db`, the caller's connection: call them from the
// thread that owns it. finish() blocks until the session has ended, then joins the engine,
// engages the brakes, deactivates the backend and stores the end (seconds on the real robot,
// up to a minute of storage retries): a GUI calls it from a worker (session_controller.hpp).
//
// Lifecycle: Ready --start()--> Running --(the engine's state machine,
// session_engine.hpp, ends Completed, Stopped or Faulted)--> Ended --finish()-->
// Finished. stop() or emergencyStop() while Ready ends the session Stopped without
// motion; so does finish() while Ready. Destroyed without finish(): a running
// session is emergency-stopped, and every session is stored as it ended.
//
// Lockstep sessions run in the engine's worker thread, which never lets the
// telemetry ring fill (it waits for the recorder's thread): the same request gives
// the same numbers as SessionEngine::runLockstep(), while other threads command it.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "access/access_control.hpp"
#include "session/session_request.hpp"
#include "session/session_request_error.hpp"
#include "session/session_setup.hpp"
#include "ulel/database/device_lock.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/sessions.hpp"
#include "ulel/hardware/canopen_robot.hpp"
#include "ulel/session/command_rules.hpp"
#include "ulel/session/session_engine.hpp"

namespace ulel::database {
class Database;
}
namespace ulel::identify {
class PassiveResistanceAccumulator;
}
namespace ulel::session {
class Recorder;
}

namespace ulel::app {

class BackendKeepAlive;
class DisplayTap;
class PassiveResistanceTap;
class SessionRecording;

/// The backend did not configure or activate; nothing was stored. what(): English; text(): the user's language.
class SessionBackendError : public std::runtime_error {
 public:
  /// The backend's own (English) text.
  explicit SessionBackendError(const std::string& english)
      : std::runtime_error(english), message_(QString::fromStdString(english)) {}
  /// A message of the service: `source` marked QT_TRANSLATE_NOOP("ulel::session", …); `args` fill %1, %2, ….
  explicit SessionBackendError(const char* source, std::initializer_list<UiText> args)
      : SessionBackendError(UiText(kSessionContext, source, args)) {}
  [[nodiscard]] QString text() const { return message_.translated(); }

 private:
  explicit SessionBackendError(const UiText& message)
      : std::runtime_error(message.english().toStdString()), message_(message) {}
  UiText message_;
};

enum class ServiceState : std::uint8_t {
  Ready,    ///< prepared, row stored, brakes on, waiting for start()
  Running,  ///< the engine's worker runs the session
  Ended,    ///< the session ended (Completed, Stopped or Faulted); finish() stores the end
  Finished  ///< finish() has stored the end
};
[[nodiscard]] const char* toString(ServiceState s) noexcept;

/// What finish() returns: the engine's summary and what the database holds.
struct SessionOutcome {
  std::int64_t session_id = 0;
  session::SessionSummary summary;
  database::SessionRecord record;
  std::vector<database::StoredEvent> events;
};

class SessionService {
 public:
  /// Validates and prepares as described above. db must be a file database; it and the
  /// service's other arguments need not outlive the constructor except db (used by finish()).
  SessionService(database::Database& db, const Actor& actor, const SessionRequest& request);
  ~SessionService();
  SessionService(const SessionService&) = delete;
  SessionService& operator=(const SessionService&) = delete;

  // ---- Commands (any thread) ----
  /// Ready: starts the recorder and the engine (pre-checks, ramp-in, ...). Otherwise AlreadyStarted,
  /// or SessionEnded once the session is over. The other commands: NotStarted (pause, resume)
  /// while Ready, SessionEnded once over, otherwise SessionEngine::request()'s answer
  /// (command_rules.hpp: None when queued, or why the command does not apply in this phase).
  [[nodiscard]] session::CommandRefusal start();
  [[nodiscard]] session::CommandRefusal pause();
  [[nodiscard]] session::CommandRefusal resume();
  /// Controlled stop: a ramp to the rest pose, then Stopped with the brakes on. Ready: Stopped at once.
  [[nodiscard]] session::CommandRefusal stop();
  /// Zero torque and brakes at once, then Stopped. Never lost (the engine's sticky flag).
  [[nodiscard]] session::CommandRefusal emergencyStop();

  // ---- Observation (any thread, lock-free except the drains' try_lock) ----
  [[nodiscard]] session::Phase phase() const noexcept;
  [[nodiscard]] ServiceState state() const noexcept;
  /// Appends the display samples queued since the last call (every displayStride()-th cycle, cycles increasing).
  /// Any thread, one at a time: a concurrent second call returns 0 instead of waiting.
  std::size_t drainTelemetry(std::vector<session::TelemetrySample>& out);
  /// Appends the session's events queued since the last call (transitions, commands, alarms,
  /// safety trips, storage faults), in order. Same threading as drainTelemetry().
  std::size_t drainEvents(std::vector<session::SessionEvent>& out);
  /// The display decimation: drainTelemetry() gives the samples of every displayStride()-th cycle
  /// (kDisplayRate_Hz of session time at the backend's period; 1 at 10 ms).
  [[nodiscard]] std::uint64_t displayStride() const noexcept;
  /// The engine has been joined and the backend deactivated (brakes on, drives disabled): what is left
  /// of finish() is storage.
  [[nodiscard]] bool backendStopped() const noexcept { return backend_stopped_.load(std::memory_order_acquire); }
  /// Display samples / events dropped because nobody drained them in time.
  [[nodiscard]] std::uint64_t droppedDisplaySamples() const noexcept;
  [[nodiscard]] std::uint64_t droppedDisplayEvents() const noexcept;
  /// Blocks the caller (not the engine) until the session has ended or timeout passed; true if
  /// ended. False at once while Ready.
  bool waitUntilEnded(std::chrono::milliseconds timeout) const;

  // ---- Fixed at construction (any thread) ----
  [[nodiscard]] std::int64_t sessionId() const noexcept { return session_id_; }
  [[nodiscard]] const database::Patient& patient() const noexcept { return patient_; }
  [[nodiscard]] const protocols::Prescription& prescription() const noexcept { return setup_.prescription; }
  /// The observer that estimates tau_h, and whether it is the device default (the protocol names none).
  [[nodiscard]] const std::string& observerName() const noexcept { return setup_.observer_name; }
  [[nodiscard]] bool observerDefaulted() const noexcept { return setup_.observer_defaulted; }
  [[nodiscard]] session::ClockMode clockMode() const noexcept { return clock_; }
  /// What the session was built from (reference trajectory, safety configuration with the spasm
  /// thresholds): the GUI's progress and spasm band read it. Fixed at construction.
  [[nodiscard]] const SessionSetup& setup() const noexcept { return setup_; }

  // ---- The end (the thread that owns db) ----
  /// Waits for the session to end (Ready: stops it first), stores its end (summary, passive
  /// resistance, status; audit 'session.completed/stopped/faulted') and returns what is stored.
  /// Idempotent. Throws what Recorder::finish() throws when storage cannot take the end (the row
  /// then stays 'running' and the next open marks it interrupted).
  SessionOutcome finish();

 private:
  void makeEngine(const session::EngineConfig& ec);
  database::DeviceLock prepareCanRobot(database::Database& db, const CanRobotBackend& can,
                                       const model::DeviceConfig& device, const protocols::Prescription& prescription,
                                       const std::string& holder, session::EngineConfig& ec);
  void launch(bool auto_start);
  [[nodiscard]] session::CommandRefusal command(session::SessionCommand c);
  [[nodiscard]] bool ended() const noexcept;
  session::SessionSummary endSession();
  void storePassiveFits(const identify::PassiveResistanceAccumulator& acc);

  database::Database& db_;
  database::Patient patient_;
  SessionSetup setup_;
  session::ClockMode clock_ = session::ClockMode::Lockstep;
  std::unique_ptr<session::SessionEngine> engine_;
  hardware::CanopenRobot* can_robot_ = nullptr;  ///< the real robot (owned by setup_), for its safe stop
  /// The real robot while Ready: the bus kept alive until the engine's first cycle (backend_keep_alive.hpp).
  std::unique_ptr<BackendKeepAlive> keep_alive_;
  std::unique_ptr<SessionRecording> recording_;
  std::unique_ptr<PassiveResistanceTap> passive_tap_;
  std::unique_ptr<DisplayTap> display_;
  std::unique_ptr<session::Recorder> recorder_;
  std::int64_t session_id_ = 0;

  std::mutex command_mutex_;  ///< serialises the mailbox's producers (front-end threads only)
  std::atomic<bool> launched_{false};
  std::mutex finish_mutex_;
  bool end_stored_ = false;       ///< the recorder's finish() was attempted (guarded by finish_mutex_)
  std::exception_ptr end_error_;  ///< what it threw, if it did (guarded by finish_mutex_)
  std::atomic<bool> finished_{false};
  std::atomic<bool> backend_stopped_{false};
  std::optional<SessionOutcome> outcome_;
};

}  // namespace ulel::app
