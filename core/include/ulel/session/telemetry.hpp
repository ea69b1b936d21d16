#pragma once
// What leaves the real-time thread: fixed-size, trivially copyable records that
// travel through the SPSC ring to the recorder thread (and later the GUI), and
// the sink interface that storage implements (database/ implements it with
// SQLite). The sink is only ever called from the recorder thread, never from
// the RT thread, so implementations may allocate, lock and do I/O.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "ulel/session/command_rules.hpp"
#include "ulel/session/event_code.hpp"
#include "ulel/session/phase.hpp"
#include "ulel/session/session_command.hpp"
#include "ulel/types.hpp"

namespace ulel::session {

/// How a session ended (stored in sessions.status).
enum class SessionStatus : std::uint8_t { Running, Completed, Stopped, Faulted, Interrupted };
[[nodiscard]] const char* toString(SessionStatus s) noexcept;

/// One control cycle. Plain doubles so the struct is trivially copyable.
struct TelemetrySample {
  std::uint64_t cycle = 0;  ///< cycle index since session start
  double t_s = 0.0;         ///< session time
  Phase phase = Phase::Idle;
  std::array<double, kJoints> q_rad{};         ///< measured position
  std::array<double, kJoints> qd_rad{};        ///< reference position
  std::array<double, kJoints> dq_radps{};      ///< velocity used by the controller
  std::array<double, kJoints> u_Nm{};          ///< torque command after the safety supervisor
  std::array<double, kJoints> tau_h_hat_Nm{};  ///< observer's interaction-torque estimate (0 without observer)
  std::uint32_t safety_flags = 0;              ///< bit set of active SafetyRule (see safety_supervisor.hpp)
};
static_assert(std::is_trivially_copyable_v<TelemetrySample>);

enum class EventKind : std::uint8_t { Transition, SafetyTrip, Alarm, Command, Info };

/// The one spelling of each event kind: telemetry, logs, the JSON report and the database's
/// events.kind (whose CHECK lists the same words; a rename needs a migration).
struct EventKindName {
  EventKind kind;
  const char* name;
};
inline constexpr EventKindName kEventKindNames[] = {{EventKind::Transition, "transition"},
                                                    {EventKind::SafetyTrip, "safety_trip"},
                                                    {EventKind::Alarm, "alarm"},
                                                    {EventKind::Command, "command"},
                                                    {EventKind::Info, "info"}};
/// "transition", "safety_trip", "alarm", "command", "info"; "unknown" otherwise.
[[nodiscard]] const char* toString(EventKind k) noexcept;
/// The kind named `name` (exact), or nullopt.
[[nodiscard]] std::optional<EventKind> eventKindFromString(std::string_view name) noexcept;

/// A discrete event. Message is a fixed buffer (no allocation on the RT side). The
/// code (event_code.hpp) and the parameters identify the event for front ends, which
/// turn them into translated text; the message is the English text for logs and for
/// rows stored before events had codes.
struct SessionEvent {
  double t_s = 0.0;
  EventKind kind = EventKind::Info;
  std::int8_t joint = -1;  ///< -1: not joint-specific
  double value = 0.0;      ///< the offending value, if any (SI; event_code.hpp says which)
  double limit = 0.0;      ///< the bound it broke, if any (SI)
  EventCode code = EventCode::None;
  Phase from = Phase::Idle;                        ///< EventCode::Transition: the phase left
  Phase to = Phase::Idle;                          ///< EventCode::Transition: the phase entered
  SessionCommand command = SessionCommand::Start;  ///< EventCode::CommandAccepted / CommandRefused
  CommandRefusal refusal = CommandRefusal::None;   ///< EventCode::CommandRefused: why
  std::array<char, 112> message{};  ///< NUL-terminated English text, e.g. "exercise -> ramp-out: completed"
};
static_assert(std::is_trivially_copyable_v<SessionEvent>);

/// Wake-up latency and compute-time statistics of one session (wall-clock mode;
/// in lockstep only compute time is meaningful).
struct TimingStatistics {
  double latency_p50_us = 0, latency_p99_us = 0, latency_p999_us = 0, latency_max_us = 0;
  double compute_p50_us = 0, compute_p99_us = 0, compute_max_us = 0;
  std::uint64_t cycles = 0, overruns = 0;
  std::uint64_t dropped_samples = 0;  ///< telemetry the full ring had to drop
  std::uint64_t dropped_events = 0;   ///< events the full event ring had to drop
  bool realtime_scheduling = false;   ///< SCHED_FIFO obtained
  bool memory_locked = false;         ///< the RT thread's memory (stack, rings, engine) was locked (mlock)
};

/// Per-joint results of a session, computed over the exercise phase.
struct SessionSummary {
  SessionStatus status = SessionStatus::Completed;
  double duration_s = 0.0;
  Vec3 rte_percent = Vec3::Zero();
  Vec3 mcv_Nm = Vec3::Zero();
  Vec3 tau_h_rms_Nm = Vec3::Zero();
  Vec3 tau_h_peak_Nm = Vec3::Zero();
  std::uint64_t samples = 0;  ///< telemetry samples produced
  TimingStatistics timing{};
};

/// Storage of a running session, called from the recorder thread only.
class SessionSink {
 public:
  virtual ~SessionSink() = default;
  /// A batch of consecutive samples (one per control cycle; the sink decimates if configured).
  virtual void writeSamples(const TelemetrySample* samples, std::size_t count) = 0;
  virtual void writeEvent(const SessionEvent& event) = 0;
  /// Makes everything written so far durable. The recorder calls it at least every 200 ms.
  virtual void commit() = 0;
  /// Final results; the sink marks the session ended with summary.status.
  virtual void finish(const SessionSummary& summary) = 0;
};

}  // namespace ulel::session
