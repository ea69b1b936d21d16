#pragma once
// Stable codes of session events. Every event the engine and the recorder emit
// carries one; its parameters are in SessionEvent::joint/value/limit (SI units)
// and, for transitions and commands, from/to/command/refusal. The key
// (toString) is stored in the database and never changes meaning; front ends
// turn code and parameters into translated text. New codes go at the end.
#include <cstdint>

namespace ulel::session {

enum class EventCode : std::uint16_t {
  None,             ///< rows stored before events had codes
  Transition,       ///< "transition": the phase changed: from, to
  CommandAccepted,  ///< "command.accepted": an operator command was applied: command
  CommandRefused,   ///< "command.refused": an operator command did not apply in the phase it reached the RT thread:
                    ///< command, refusal
  EmergencyStopInFault,  ///< "safety.emergency_stop": emergency stop during a controlled stop (Faulted): brakes engaged
                         ///< at once
  PreChecksBackendFault,   ///< "prechecks.backend_fault": pre-checks failed: backend fault, timeout or pressed limit
                           ///< switch
  PreChecksNonFinite,      ///< "prechecks.non_finite": pre-checks failed: non-finite measurement
  PreChecksOutsideRange,   ///< "prechecks.outside_range": pre-checks failed: arm outside the range of motion
  PreChecksNotAtStart,     ///< "prechecks.not_at_start": pre-checks failed: joint, value = offset from the start (rad),
                           ///< limit = tolerance (rad)
  PreChecksNotReferenced,  ///< "prechecks.not_referenced": pre-checks failed: the joint's position is not referenced
                           ///< (JointHealth::position_referenced false: incremental encoder not homed): joint
  TorqueSaturated,   ///< "safety.torque_saturated": the torque command was saturated: joint, value = requested (N·m),
                     ///< limit = bound (N·m)
  JointLimit,        ///< "safety.joint_limit": safety trip, range of motion: joint, value = position (rad), limit (rad)
  VelocityLimit,     ///< "safety.velocity_limit": safety trip, velocity: joint, value (rad/s), limit (rad/s)
  TorqueLimit,       ///< "safety.torque_limit": safety trip, torque: joint, value (N·m), limit (N·m)
  TrackingError,     ///< "safety.tracking_error": safety trip, tracking error: joint, value (rad), limit (rad)
  InteractionLimit,  ///< "safety.interaction_limit": safety trip, interaction torque: joint, value (N·m), limit (N·m)
  NonFinite,         ///< "safety.non_finite": safety trip, non-finite measurement or command
  Watchdog,          ///< "safety.watchdog": safety trip, deadline watchdog: value = lateness (s), limit (s)
  BackendHealth,     ///< "safety.backend_health": safety trip, backend fault or timeout; for a run of late samples
                     ///< value = the run, limit = the tolerated run; for a drive fault joint, value = the drive's
                     ///< error code (0x603F / EMCY, 0: none given) and the message names it and the CiA 402 state
  LimitSwitch,       ///< "safety.limit_switch": safety trip, limit switch: joint
  ControlledStopBraked,   ///< "safety.controlled_stop_braked": controlled stop: held, brakes engaged
  SessionMaxLength,       ///< "session.max_length": maximum session length reached: value = session time (s), limit (s)
  SpasmTrip,              ///< "spasm.trip": spasm: joint, value = filtered residual (N·m), limit = threshold (N·m)
  SpasmTorqueSaturation,  ///< "spasm.torque_saturation": sustained torque saturation with a growing error: joint,
                          ///< value, limit (N·m)
  SpasmMaxReached,       ///< "spasm.max_reached": the last allowed spasm: joint, value, limit (N·m); the session stops
  SpasmCalm,             ///< "spasm.calm": a spasm subsided: joint, value = peak (N·m), limit = threshold (N·m)
  SpasmNotSubsiding,     ///< "spasm.not_subsiding": a spasm did not subside: joint, value = residual (N·m), limit =
                         ///< longest hold (s)
  RecordingFault,        ///< "recording.fault": the recorder failed (message: why); the session stops under control
  RecordingFaultStop,    ///< "recording.fault_stop": the engine's controlled stop for a reported recording fault
  RecordingStalled,      ///< "recording.stalled": the recorder stopped draining the telemetry: value = cycles refused
  SamplesLost,           ///< "recording.samples_lost": samples that could not be stored: value = count
  StorageRetry,          ///< "storage.commit_retry": a storage commit failed and is retried (message: why)
  StorageRecovered,      ///< "storage.recovered": commits accepted again: value = seconds of the fault
  SchedFifo,             ///< "realtime.sched_fifo": SCHED_FIFO obtained: value = priority
  SchedFifoDenied,       ///< "realtime.sched_fifo_denied": SCHED_FIFO not permitted: value = error number
  MemoryLocked,          ///< "realtime.memory_locked": the RT thread's memory was locked: value = bytes
  MemlockDenied,         ///< "realtime.memlock_denied": mlock not permitted: value = error number
  RealtimeNotRequested,  ///< "realtime.not_requested": real-time scheduling not requested
  DeactivateFailed,      ///< "backend.deactivate_failed": the backend did not deactivate at the end (message: why)
  BrakeNotReleased,      ///< "safety.brake_not_released": after the pre-checks a brake never reported released: joint,
                         ///< value = the wait (s), limit = EngineConfig::brake_release_timeout_s; no torque was applied
  BrakeNotEngaged,  ///< "safety.brake_not_engaged": at the end a brake never reported engaged before the drives were
                    ///< disabled: joint, value = the wait (s), limit = EngineConfig::brake_engage_timeout_s
};
/// Stable key, e.g. "spasm.trip" ("" for None). RT-safe.
[[nodiscard]] const char* toString(EventCode c) noexcept;

}  // namespace ulel::session
