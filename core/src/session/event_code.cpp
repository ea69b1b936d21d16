#include "ulel/session/event_code.hpp"

namespace ulel::session {

const char* toString(EventCode c) noexcept {
  switch (c) {
    case EventCode::None:
      return "";
    case EventCode::Transition:
      return "transition";
    case EventCode::CommandAccepted:
      return "command.accepted";
    case EventCode::CommandRefused:
      return "command.refused";
    case EventCode::EmergencyStopInFault:
      return "safety.emergency_stop";
    case EventCode::PreChecksBackendFault:
      return "prechecks.backend_fault";
    case EventCode::PreChecksNonFinite:
      return "prechecks.non_finite";
    case EventCode::PreChecksOutsideRange:
      return "prechecks.outside_range";
    case EventCode::PreChecksNotAtStart:
      return "prechecks.not_at_start";
    case EventCode::PreChecksNotReferenced:
      return "prechecks.not_referenced";
    case EventCode::TorqueSaturated:
      return "safety.torque_saturated";
    case EventCode::JointLimit:
      return "safety.joint_limit";
    case EventCode::VelocityLimit:
      return "safety.velocity_limit";
    case EventCode::TorqueLimit:
      return "safety.torque_limit";
    case EventCode::TrackingError:
      return "safety.tracking_error";
    case EventCode::InteractionLimit:
      return "safety.interaction_limit";
    case EventCode::NonFinite:
      return "safety.non_finite";
    case EventCode::Watchdog:
      return "safety.watchdog";
    case EventCode::BackendHealth:
      return "safety.backend_health";
    case EventCode::LimitSwitch:
      return "safety.limit_switch";
    case EventCode::ControlledStopBraked:
      return "safety.controlled_stop_braked";
    case EventCode::SessionMaxLength:
      return "session.max_length";
    case EventCode::SpasmTrip:
      return "spasm.trip";
    case EventCode::SpasmTorqueSaturation:
      return "spasm.torque_saturation";
    case EventCode::SpasmMaxReached:
      return "spasm.max_reached";
    case EventCode::SpasmCalm:
      return "spasm.calm";
    case EventCode::SpasmNotSubsiding:
      return "spasm.not_subsiding";
    case EventCode::RecordingFault:
      return "recording.fault";
    case EventCode::RecordingFaultStop:
      return "recording.fault_stop";
    case EventCode::RecordingStalled:
      return "recording.stalled";
    case EventCode::SamplesLost:
      return "recording.samples_lost";
    case EventCode::StorageRetry:
      return "storage.commit_retry";
    case EventCode::StorageRecovered:
      return "storage.recovered";
    case EventCode::SchedFifo:
      return "realtime.sched_fifo";
    case EventCode::SchedFifoDenied:
      return "realtime.sched_fifo_denied";
    case EventCode::MemoryLocked:
      return "realtime.memory_locked";
    case EventCode::MemlockDenied:
      return "realtime.memlock_denied";
    case EventCode::RealtimeNotRequested:
      return "realtime.not_requested";
    case EventCode::BrakeNotEngaged:
      return "safety.brake_not_engaged";
    case EventCode::BrakeNotReleased:
      return "safety.brake_not_released";
    case EventCode::DeactivateFailed:
      return "backend.deactivate_failed";
  }
  return "unknown";
}

}  // namespace ulel::session
