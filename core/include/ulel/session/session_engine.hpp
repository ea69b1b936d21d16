#pragma once
// The real-time session engine. One worker thread runs, every period:
//   commands -> read -> reference/phase -> observer -> controller -> safety -> write -> telemetry
// in one of two clock modes:
//   WallClock: sleeps on absolute CLOCK_MONOTONIC deadlines (periodic_clock.hpp),
//     asks for SCHED_FIFO and locks the RT thread's memory (realtime_thread.hpp; falls
//     back with an Alarm event when not permitted) and counts overruns (a cycle that
//     ends after the next deadline).
//     Memory locking: not mlockall(), which is process-wide and, with MCL_FUTURE,
//     would lock every later allocation of the GUI or any other thread. The RT thread
//     instead prefaults and mlock()s only what it touches every cycle and owns: the
//     top kRtStackLockBytes of its own stack (found with pthread_getattr_np), the
//     engine object (its state, the command mailbox, the published snapshots, the
//     spasm detector) and the telemetry and event rings; it munlock()s them when the
//     session ends. Info event realtime.memory_locked (value: bytes locked) on
//     success, Alarm realtime.memlock_denied (value: errno) when a region could not be
//     locked (no CAP_IPC_LOCK, RLIMIT_MEMLOCK too small); the session runs on either
//     way. TimingStatistics::memory_locked: every region was locked. Not locked: the
//     program text and the backend's, controller's and observer's own storage (all
//     resident after prepare() and the first cycles; they page-fault only if the
//     system swaps them out).
//   Lockstep: no sleeping; simulated time advances exactly one period per cycle,
//     as fast as the CPU allows; bit-for-bit reproducible. runLockstep() runs it
//     synchronously in the calling thread (tests, batch simulation).
// Inside the cycle: no allocation, lock, I/O or exception. The engine talks to
// other threads only through the command mailbox and the telemetry/event rings
// (all preallocated at construction). phase() and cycles() are atomics; lastCommand()
// and supervisor() are Seqlock copies published at the end of every cycle.
//
// State machine (every transition is a SessionEvent "from -> to: reason"):
//   Idle --Start--> PreChecks --ok--> RampIn --t>=ramp_in_end--> Exercise
//     --t>=exercise_end--> RampOut --(trajectory end, then quintic to rest)--> Completed
//   PreChecks --check failed--> Faulted (brakes)
//   RampIn/Exercise/RampOut --Pause--> Paused (decelerate along a quintic, hold)
//   Paused --Resume--> the phase it left (quintic back onto the reference, then follow)
//   any active phase --Stop--> Stopping (quintic to the rest pose) --> Stopped (brakes)
//   any phase --EmergencyStop--> Stopped (the backend's quickStop(), zero torque + brakes at once)
//   t >= max_session_s --> as Stop (Alarm event "maximum session length reached")
//   supervisor SafeStop --> Faulted (the backend's quickStop(), zero torque + brakes at once)
//   supervisor ControlledStop --> Faulted (decelerate, hold controlled_stop_hold_s, brakes)
//   supervisor Hold (interaction torque) --> Paused (hold, or move back along the path)
//   recording fault (reportRecordingFault(), or in wall-clock mode a telemetry ring the
//     recorder has not drained for max_telemetry_stall_cycles) --> Stopping (quintic to
//     the rest pose) --> Faulted (brakes); before any motion: Faulted (brakes) at once
//   spasm (SafetyConfig::spasm, spasm_detector.hpp) --> Paused: decelerate and hold,
//     move back to the start of the current movement at the reduced speed, wait
//     until the arm stayed calm for calm_s, then continue from there (the phase it
//     left; the movement is done again). Each trip is a SafetyTrip event (joint,
//     filtered residual, threshold); its end an Info event with the peak and length.
//     With the spasm rule on, the absolute interaction-torque limit's Hold starts the
//     same reaction (counted as a spasm) rather than a hold awaiting a manual resume.
//     The max_spasms-th trip --> Stopping (ramp-out to the rest pose) --> Stopped;
//     so does a spasm that has not subsided after max_hold_s.
// The session ends (the loop exits) once Completed, Stopped or Faulted with brakes engaged.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#include "ulel/control/controller.hpp"
#include "ulel/metrics/tracking_metrics.hpp"
#include "ulel/observe/observer.hpp"
#include "ulel/session/command_mailbox.hpp"
#include "ulel/session/command_rules.hpp"
#include "ulel/session/event_ring.hpp"
#include "ulel/session/latency_histogram.hpp"
#include "ulel/session/realtime_thread.hpp"
#include "ulel/session/robot_backend.hpp"
#include "ulel/session/safety_supervisor.hpp"
#include "ulel/session/seqlock.hpp"
#include "ulel/session/session_plan.hpp"
#include "ulel/session/session_snapshots.hpp"
#include "ulel/session/spasm_detector.hpp"
#include "ulel/session/spsc_ring.hpp"
#include "ulel/session/telemetry.hpp"
#include "ulel/trajectory/quintic.hpp"

namespace ulel::session {

class Recorder;

using TelemetryRing = SpscRing<TelemetrySample, 8192>;

enum class ClockMode : std::uint8_t { Lockstep, WallClock };

struct EngineConfig {
  double period_s = 1e-3;
  ClockMode clock = ClockMode::Lockstep;
  bool request_realtime = true;  ///< WallClock: try SCHED_FIFO at rt_priority and lock the RT thread's memory
  int rt_priority = 80;
  double pre_checks_s = 0.02;  ///< duration of the pre-check phase (brakes on)
  /// After the pre-checks the brakes are released with zero torque, and the controller's torque
  /// starts only once every joint reports its brake released (JointHealth::brake_engaged false).
  /// Longest wait for that feedback; beyond it a safe stop (EventCode::BrakeNotReleased).
  double brake_release_timeout_s = 0.25;
  /// At the end, before deactivate() disables the drives: zero torque and the brakes commanded, and
  /// cycles (read, write) until every joint reports its brake engaged, at most this long; beyond it
  /// an Alarm (EventCode::BrakeNotEngaged) and the drives are disabled anyway.
  double brake_engage_timeout_s = 0.25;
  double start_tolerance_rad = 0.05;             ///< |q - q_ref(0)| allowed at the start, per joint
  double pause_decel_s = 0.5;                    ///< pause: quintic deceleration to a hold
  double resume_s = 1.0;                         ///< resume: quintic back onto the reference
  double stop_min_s = 1.5;                       ///< stop / final ramp to the rest pose: shortest duration
  Vec3 ramp_speed_radps = Vec3::Constant(0.3);   ///< speed bound for moves to the rest pose
  Vec3 ramp_accel_radps2 = Vec3::Constant(0.6);  ///< acceleration bound for moves to the rest pose
  double controlled_stop_s = 0.3;                ///< controlled stop: deceleration time
  double controlled_stop_hold_s = 0.5;           ///< controlled stop: active hold before the brakes
  double rest_tolerance_rad = 1e-3;              ///< trajectory end this close to the rest pose needs no extra move
  bool controller_uses_observer_velocity = false;
  std::uint64_t max_cycles = 0;  ///< 0: unlimited; otherwise the session is Interrupted after this many cycles
  /// Wall-clock: this many cycles in a row whose sample the full telemetry ring refused mean the
  /// recorder is not draining (hung or dead): a recording fault. 0 disables the check.
  std::uint32_t max_telemetry_stall_cycles = 500;
  /// Longest session (s of session time; the device's max_session_s). 0: unlimited. When a
  /// session reaches it, the engine emits an Alarm event and stops under control: a ramp to
  /// the rest pose (Stopping), then Stopped with the brakes on.
  double max_session_s = 0.0;
};

/// prepare() found the backend in Error: a latched fault needs the operator's acknowledgement.
class LatchedBackendFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SessionEngine {
 public:
  /// Validates plan and config (std::invalid_argument naming the field). The
  /// backend, controller, observer and trajectory must outlive the engine.
  SessionEngine(RobotBackend& backend, control::Controller& controller, observe::InteractionObserver* observer,
                const SessionPlan& plan, const SafetyConfig& safety, const EngineConfig& config);
  ~SessionEngine();
  SessionEngine(const SessionEngine&) = delete;
  SessionEngine& operator=(const SessionEngine&) = delete;

  // ---- Control (GUI/CLI thread) ----
  /// Posts an operator command without checking it (lock-free; any number of posting
  /// threads). False if the mailbox was full (an emergency stop is still delivered).
  /// Front ends use request().
  bool post(SessionCommand command) noexcept { return mailbox_.post(command); }
  /// Checks the command against phase() (command_rules.hpp) and posts it if it applies.
  /// None: queued. Otherwise the reason it was refused (MailboxFull: the queue was full;
  /// an emergency stop is still delivered). The RT thread checks again when it handles
  /// the command and emits an EventCode::CommandRefused event if the phase has changed
  /// meanwhile. An emergency stop is never refused while the session is not over.
  /// Any thread, lock-free.
  [[nodiscard]] CommandRefusal request(SessionCommand c) noexcept;
  /// Prepares (configure/activate the backend, reset controller and observer) and
  /// starts the worker thread in the configured clock mode. With auto_start a Start
  /// command is posted. Throws std::runtime_error if the backend does not activate.
  void start(bool auto_start = true);
  /// Waits for the worker to finish the session; returns the summary.
  SessionSummary join();
  [[nodiscard]] bool running() const noexcept { return running_.load(std::memory_order_acquire); }
  /// The recorder failed (storage fault past its bound, sink exception, thread death): the RT
  /// thread makes a controlled stop to the rest pose and the session ends Faulted. Any thread,
  /// lock-free, idempotent.
  void reportRecordingFault() noexcept { recording_fault_.store(true, std::memory_order_release); }

  // ---- Synchronous lockstep (tests, batch) ----
  /// prepare() + Start + cycles until the session ends, in the calling thread. If a
  /// recorder is given it is drained every 64 cycles (its own thread must not run). If
  /// stop_requested is given (e.g. set by a SIGINT/SIGTERM handler) it is checked between
  /// cycles; once true, a Stop command is posted, as an operator's Stop would be: the
  /// session ramps out to the rest pose and ends Stopped.
  SessionSummary runLockstep(Recorder* recorder = nullptr, const std::atomic<bool>* stop_requested = nullptr);
  /// Configures/activates the backend and resets controller and observer. Not RT.
  /// A backend in Error (a latched fault: a drive fault, a comm loss, a safe stop) is not cleared
  /// here: prepare() throws LatchedBackendFault with the backend's lastError(), and the backend
  /// stays in Error until the operator acknowledges the fault (acknowledgeBackendFault()).
  void prepare();
  /// The operator's acknowledgement of a latched backend fault, which the front end asks for after
  /// showing the fault: recover() (Error -> Inactive). Ok if there was nothing to acknowledge. Not RT;
  /// only before start().
  [[nodiscard]] BackendStatus acknowledgeBackendFault();
  /// One lockstep cycle. False once the session has ended. RT-safe.
  bool stepCycle() noexcept;
  /// Ends the session: deactivates the backend and returns the summary. Not RT.
  SessionSummary finish();

  // ---- Observation (any thread) ----
  [[nodiscard]] Phase phase() const noexcept { return phase_snapshot_.load(std::memory_order_acquire); }
  /// Consumer side belongs to one thread (the recorder).
  [[nodiscard]] TelemetryRing& telemetry() noexcept { return *telemetry_; }
  [[nodiscard]] EventRing& events() noexcept { return *events_; }
  /// Valid after the session ended (join()/runLockstep()/finish()).
  [[nodiscard]] const SessionSummary& summary() const noexcept { return summary_; }
  /// The supervisor's verdict of the last cycle. Any thread, lock-free (Seqlock copy).
  [[nodiscard]] SupervisorSnapshot supervisor() const noexcept { return supervisor_snapshot_.read(); }
  /// The limits the supervisor enforces (immutable after construction). Any thread.
  [[nodiscard]] const SafetyConfig& safetyConfig() const noexcept { return supervisor_.config(); }
  /// The command last written to the backend. Any thread, lock-free (Seqlock copy).
  [[nodiscard]] JointCommand lastCommand() const noexcept;
  /// Cycles completed. Any thread: the RT thread publishes it (release) after the
  /// cycle's telemetry, event and snapshots, so a reader that sees n (acquire) also
  /// sees lastCommand()/supervisor() of cycle n or later.
  [[nodiscard]] std::uint64_t cycles() const noexcept { return cycles_published_.load(std::memory_order_acquire); }
  [[nodiscard]] ClockMode clockMode() const noexcept { return config_.clock; }
  /// Bytes of the RT thread's stack that wall-clock mode locks (the top of the stack).
  static constexpr std::size_t kRtStackLockBytes = 256 * 1024;
  /// A recording fault was reported (or detected) and is being, or has been, acted on.
  [[nodiscard]] bool recordingFaulted() const noexcept { return recording_fault_.load(std::memory_order_acquire); }
  /// Spasm / torque-saturation trips so far (valid after the session, or between lockstep cycles).
  [[nodiscard]] std::uint32_t spasmCount() const noexcept { return spasm_count_; }
  /// The spasm detector (nullptr unless SafetyConfig::spasm.enabled).
  [[nodiscard]] const SpasmDetector* spasmDetector() const noexcept { return spasm_ ? &*spasm_ : nullptr; }

 private:
  /// Release: the brakes commanded released with zero torque, waiting for their feedback (pre-checks passed).
  enum class Motion : std::uint8_t { Brakes, Release, Follow, Move };
  /// ThenRest: a deceleration that ends at rest, then moveToRest(rest_after_) (a stop while moving).
  enum class AfterMove : std::uint8_t {
    Hold,
    Follow,
    Complete,
    Stopped,
    BrakeAfterHold,
    Faulted,
    ThenReverse,
    ThenRest
  };
  enum class SpasmStage : std::uint8_t { None, Reacting, Stopping };

  void cycle(double lateness_s) noexcept;
  void handleCommand(SessionCommand c, double t_s) noexcept;
  trajectory::ReferenceSample reference(double t_s) noexcept;
  void applyVerdict(const SafetyVerdict& v, double t_s) noexcept;
  void transition(Phase to, double t_s, const char* reason) noexcept;
  void startMove(const trajectory::ReferenceSample& from, const trajectory::ReferenceSample& to, double duration_s,
                 double t_s, AfterMove after) noexcept;
  void moveToRest(const trajectory::ReferenceSample& from, double t_s, AfterMove after) noexcept;
  void holdFrom(const trajectory::ReferenceSample& from, double decel_s, double t_s) noexcept;
  /// A quintic from `from` to rest that never leaves the range of motion (RT-safe): preferred_s
  /// long, shortened when a joint would otherwise pass its range's edge. Sets target and duration.
  void planDeceleration(const trajectory::ReferenceSample& from, double preferred_s,
                        trajectory::ReferenceSample& target, double& duration_s) const noexcept;
  void engageBrakes() noexcept;
  /// The backend's quick stop (once per session), before the brakes on an emergency stop or a safe stop. RT-safe.
  void quickStopDrives() noexcept;
  /// Motion::Release: starts the exercise once every brake reports released, or trips after the timeout. RT-safe.
  void awaitBrakeRelease(double t_s) noexcept;
  /// finish(): the brakes engaged, with their feedback, before the drives are disabled. Not RT.
  void engageBrakesBeforeDisable();
  void runPreChecks(double t_s) noexcept;
  void enforceSessionLength(double t_s) noexcept;
  void emit(const SessionEvent& e) noexcept;
  void checkRecording(double t_s) noexcept;
  void stopForRecordingFault(double t_s, EventCode code, const char* reason) noexcept;
  [[nodiscard]] SupervisionScope scope() const noexcept;
  [[nodiscard]] bool terminal() const noexcept;
  void runWallClock() noexcept;
  void runLockstepThread() noexcept;
  void fillTiming(TimingStatistics& t) const noexcept;
  void publish(const SafetyVerdict& v, std::uint32_t flags) noexcept;
  /// Wall-clock: prefaults and mlock()s the RT thread's regions; returns the bytes locked.
  std::size_t lockRtMemory() noexcept;
  void unlockRtMemory() noexcept;
  // Spasm rule (session_spasm.cpp).
  void superviseSpasm(const Vec3* tau_h, const Vec3& u_requested, const trajectory::ReferenceSample& ref,
                      const SafetyVerdict& safety_verdict, double t_s, std::uint32_t& flags) noexcept;
  /// interaction_limit: the supervisor's absolute interaction-torque limit tripped (v carries its value and limit).
  void reactToSpasm(const SpasmVerdict& v, bool interaction_limit, double t_s) noexcept;
  [[nodiscard]] double reverseTarget_s(int joint) const noexcept;
  void closeSpasmEpisode(double t_s) noexcept;

  RobotBackend& backend_;
  control::Controller& controller_;
  observe::InteractionObserver* observer_;
  SessionPlan plan_;
  SafetySupervisor supervisor_;
  EngineConfig config_;

  std::unique_ptr<TelemetryRing> telemetry_;
  std::unique_ptr<EventRing> events_;
  CommandMailbox mailbox_;
  std::atomic<Phase> phase_snapshot_{Phase::Idle};
  std::atomic<bool> running_{false};
  std::atomic<bool> recording_fault_{false};
  // Published by the RT thread at the end of every cycle (see cycles()).
  std::atomic<std::uint64_t> cycles_published_{0};
  Seqlock<CommandSnapshot> command_snapshot_;
  Seqlock<SupervisorSnapshot> supervisor_snapshot_;
  std::thread worker_;

  // ---- RT state (touched only by the cycle) ----
  Phase phase_ = Phase::Idle;
  Phase paused_from_ = Phase::Exercise;
  Motion motion_ = Motion::Brakes;
  AfterMove after_move_ = AfterMove::Hold;
  AfterMove rest_after_ = AfterMove::Stopped;  ///< ThenRest: what the move to the rest pose ends in
  trajectory::QuinticMove move_;
  double move_start_s_ = 0.0;
  double t_ref_s_ = 0.0;             ///< time along the plan's reference
  double brake_at_s_ = 0.0;          ///< controlled stop: when the brakes engage
  bool final_move_planned_ = false;  ///< ramp-out: the move to the rest pose has been planned
  double pre_checks_until_s_ = 0.0;
  trajectory::ReferenceSample last_ref_{};
  JointState measured_{};           ///< the last good sample (what the cycle uses)
  JointState sample_{};             ///< this cycle's read
  std::uint32_t late_samples_ = 0;  ///< late samples in a row (read Timeout without comm_timeout)
  JointCommand command_{};
  Vec3 u_prev_ = Vec3::Zero();
  bool last_write_ok_ = true;
  bool saturating_ = false;
  double release_start_s_ = 0.0;    ///< when the brakes were commanded released (Motion::Release)
  bool quick_stopped_ = false;      ///< backend_.quickStop() accepted in this session
  std::uint32_t sticky_flags_ = 0;  ///< e.g. EmergencyStop, kept in telemetry once set
  std::uint64_t cycle_ = 0;
  std::uint64_t overruns_ = 0;
  std::uint32_t consecutive_overruns_ = 0;
  bool realtime_ = false, memory_locked_ = false;
  std::array<LockedRegion, 4> locked_{};  ///< wall-clock: regions mlock()ed, munlock()ed at the end
  bool prepared_ = false, finished_ = false, interrupted_ = false;
  bool recording_fault_handled_ = false;
  std::uint32_t telemetry_stall_cycles_ = 0;  ///< consecutive samples the full ring refused
  bool session_length_reached_ = false;
  LatencyHistogram latency_, compute_;
  metrics::TrackingMetrics tracking_{};
  metrics::ErrorStatistics tau_h_{};
  SessionSummary summary_{};

  // ---- Spasm rule state (RT) ----
  std::optional<SpasmDetector> spasm_;
  SpasmStage spasm_stage_ = SpasmStage::None;
  std::uint32_t spasm_count_ = 0;
  trajectory::ReferenceSample reverse_target_{};
  double reverse_duration_s_ = 0.0;
  double spasm_trip_s_ = 0.0;   ///< when the current reaction started
  double calm_since_s_ = -1.0;  ///< start of the current calm stretch, -1 if not calm
  bool episode_open_ = false;   ///< from a trip until the residual first falls below the release level
  int episode_joint_ = -1;
  double episode_peak_Nm_ = 0.0;  ///< signed peak of the filtered residual on episode_joint_
  double episode_limit_ = 0.0;
  std::uint32_t spasm_flags_ = 0;  ///< Spasm / TorqueSaturation while a reaction runs
};

}  // namespace ulel::session
