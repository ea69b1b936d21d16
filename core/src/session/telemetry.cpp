#include "ulel/session/telemetry.hpp"

#include "ulel/session/command_mailbox.hpp"
#include "ulel/session/robot_backend.hpp"
#include "ulel/session/safety_supervisor.hpp"

namespace ulel::session {

const char* toString(Phase p) noexcept {
  switch (p) {
    case Phase::Idle:
      return "idle";
    case Phase::PreChecks:
      return "pre-checks";
    case Phase::RampIn:
      return "ramp-in";
    case Phase::Exercise:
      return "exercise";
    case Phase::Paused:
      return "paused";
    case Phase::RampOut:
      return "ramp-out";
    case Phase::Completed:
      return "completed";
    case Phase::Stopping:
      return "stopping";
    case Phase::Stopped:
      return "stopped";
    case Phase::Faulted:
      return "faulted";
  }
  return "unknown";
}

const char* toString(SessionStatus s) noexcept {
  switch (s) {
    case SessionStatus::Running:
      return "running";
    case SessionStatus::Completed:
      return "completed";
    case SessionStatus::Stopped:
      return "stopped";
    case SessionStatus::Faulted:
      return "faulted";
    case SessionStatus::Interrupted:
      return "interrupted";
  }
  return "unknown";
}

const char* toString(EventKind k) noexcept {
  for (const EventKindName& n : kEventKindNames)
    if (n.kind == k) return n.name;
  return "unknown";
}

std::optional<EventKind> eventKindFromString(std::string_view name) noexcept {
  for (const EventKindName& n : kEventKindNames)
    if (name == n.name) return n.kind;
  return std::nullopt;
}

const char* toString(SessionCommand c) noexcept {
  switch (c) {
    case SessionCommand::Start:
      return "start";
    case SessionCommand::Pause:
      return "pause";
    case SessionCommand::Resume:
      return "resume";
    case SessionCommand::Stop:
      return "stop";
    case SessionCommand::EmergencyStop:
      return "emergency-stop";
  }
  return "unknown";
}

const char* toString(BackendState s) noexcept {
  switch (s) {
    case BackendState::Unconfigured:
      return "unconfigured";
    case BackendState::Inactive:
      return "inactive";
    case BackendState::Active:
      return "active";
    case BackendState::Error:
      return "error";
  }
  return "unknown";
}

const char* toString(DriveState s) noexcept {
  switch (s) {
    case DriveState::Unknown:
      return "unknown";
    case DriveState::NotReadyToSwitchOn:
      return "not ready to switch on";
    case DriveState::SwitchOnDisabled:
      return "switch on disabled";
    case DriveState::ReadyToSwitchOn:
      return "ready to switch on";
    case DriveState::SwitchedOn:
      return "switched on";
    case DriveState::OperationEnabled:
      return "operation enabled";
    case DriveState::QuickStopActive:
      return "quick stop active";
    case DriveState::FaultReactionActive:
      return "fault reaction active";
    case DriveState::Fault:
      return "fault";
  }
  return "unknown";
}

const char* toString(BackendStatus s) noexcept {
  switch (s) {
    case BackendStatus::Ok:
      return "ok";
    case BackendStatus::NotActive:
      return "not-active";
    case BackendStatus::Timeout:
      return "timeout";
    case BackendStatus::Error:
      return "error";
  }
  return "unknown";
}

const char* toString(SafetyRule r) noexcept {
  switch (r) {
    case SafetyRule::None:
      return "none";
    case SafetyRule::RangeOfMotion:
      return "range-of-motion";
    case SafetyRule::Velocity:
      return "velocity";
    case SafetyRule::TorqueLimit:
      return "torque-limit";
    case SafetyRule::TrackingError:
      return "tracking-error";
    case SafetyRule::InteractionTorque:
      return "interaction-torque";
    case SafetyRule::NonFinite:
      return "non-finite";
    case SafetyRule::DeadlineWatchdog:
      return "deadline-watchdog";
    case SafetyRule::BackendHealth:
      return "backend-health";
    case SafetyRule::LimitSwitch:
      return "limit-switch";
    case SafetyRule::EmergencyStop:
      return "emergency-stop";
    case SafetyRule::Spasm:
      return "spasm";
    case SafetyRule::TorqueSaturation:
      return "torque-saturation";
  }
  return "unknown";
}

const char* toString(SafetyAction a) noexcept {
  switch (a) {
    case SafetyAction::None:
      return "none";
    case SafetyAction::Saturate:
      return "saturate";
    case SafetyAction::Hold:
      return "hold";
    case SafetyAction::ControlledStop:
      return "controlled stop";
    case SafetyAction::SafeStop:
      return "safe stop (zero torque, brakes)";
  }
  return "unknown";
}

}  // namespace ulel::session
