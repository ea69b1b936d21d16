// The engine's reaction to a recording fault (see session_engine.hpp): a
// controlled stop to the rest pose, ending Faulted. RT part of the cycle:
// nothing here allocates, locks, does I/O or throws.
#include "ulel/session/session_engine.hpp"

namespace ulel::session {

/// RT-safe: one relaxed-cost atomic load per cycle until a fault is handled.
void SessionEngine::checkRecording(double t_s) noexcept {
  if (recording_fault_handled_) return;
  if (recording_fault_.load(std::memory_order_acquire)) {
    stopForRecordingFault(t_s, EventCode::RecordingFaultStop,
                          "recording fault reported by the recorder: controlled stop to the rest pose");
  } else if (config_.clock == ClockMode::WallClock && config_.max_telemetry_stall_cycles != 0 &&
             telemetry_stall_cycles_ >= config_.max_telemetry_stall_cycles) {
    recording_fault_.store(true, std::memory_order_release);
    stopForRecordingFault(t_s, EventCode::RecordingStalled,
                          "recording fault: telemetry not drained (recorder stalled): controlled stop");
  }
}

/// RT-safe.
void SessionEngine::stopForRecordingFault(double t_s, EventCode code, const char* reason) noexcept {
  recording_fault_handled_ = true;
  SessionEvent e = makeEvent(t_s, EventKind::SafetyTrip, code, reason);
  e.value = static_cast<double>(telemetry_stall_cycles_);
  emit(e);
  switch (phase_) {
    case Phase::Idle:
    case Phase::PreChecks:
      engageBrakes();
      transition(Phase::Faulted, t_s, "recording fault: brakes engaged before any motion");
      return;
    case Phase::RampIn:
    case Phase::Exercise:
    case Phase::RampOut:
    case Phase::Paused:
      moveToRest(last_ref_, t_s, AfterMove::Faulted);
      transition(Phase::Stopping, t_s, "recording fault: ramp-out to the rest pose");
      return;
    case Phase::Stopping:
      // Already on its way to the rest pose (operator stop): arrive there, then end Faulted.
      if (motion_ == Motion::Move) after_move_ = AfterMove::Faulted;
      return;
    case Phase::Completed:
    case Phase::Stopped:
    case Phase::Faulted:
      return;  // at rest, or already stopping under the safety supervisor
  }
}

}  // namespace ulel::session
