// The engine's commands (RT): Start, Pause, Resume, Stop, EmergencyStop, and the session-length
// limit that stops like Stop. Nothing here allocates, locks, does I/O or throws.
#include "engine_internal.hpp"
#include "ulel/session/session_engine.hpp"

namespace ulel::session {

using detail::following;

void SessionEngine::handleCommand(SessionCommand c, double t_s) noexcept {
  CommandRefusal refusal = commandRefusal(c, phase_);
  // Faulted and already braked (not holding under a controlled stop): nothing left to stop.
  if (c == SessionCommand::EmergencyStop && refusal == CommandRefusal::None && terminal())
    refusal = CommandRefusal::SessionEnded;
  if (refusal != CommandRefusal::None) {
    SessionEvent r =
        makeEvent(t_s, EventKind::Command, EventCode::CommandRefused, "command refused: ", toString(c), " (");
    appendMessage(r, toString(refusal));
    appendMessage(r, ")");
    r.command = c;
    r.refusal = refusal;
    emit(r);
    return;
  }
  SessionEvent accepted = makeEvent(t_s, EventKind::Command, EventCode::CommandAccepted, "command: ", toString(c));
  accepted.command = c;
  emit(accepted);
  switch (c) {
    case SessionCommand::Start:
      if (phase_ == Phase::Idle) {
        pre_checks_until_s_ = t_s + config_.pre_checks_s;
        transition(Phase::PreChecks, t_s, "start");
      }
      return;
    case SessionCommand::Pause:
      if (following(phase_) && motion_ != Motion::Brakes) {
        paused_from_ = phase_;
        holdFrom(last_ref_, config_.pause_decel_s, t_s);
        transition(Phase::Paused, t_s, "pause");
      }
      return;
    case SessionCommand::Resume:
      if (phase_ == Phase::Paused) {
        if (paused_from_ == Phase::RampOut && final_move_planned_) {
          moveToRest(last_ref_, t_s, AfterMove::Complete);
        } else {
          startMove(last_ref_, plan_.reference->sample(t_ref_s_), config_.resume_s, t_s, AfterMove::Follow);
        }
        transition(paused_from_, t_s, "resume");
      }
      return;
    case SessionCommand::Stop:
      if (phase_ == Phase::Idle || phase_ == Phase::PreChecks) {
        engageBrakes();
        transition(Phase::Stopped, t_s, "stop");
      } else if (following(phase_) || phase_ == Phase::Paused) {
        moveToRest(last_ref_, t_s, AfterMove::Stopped);
        transition(Phase::Stopping, t_s, "stop: ramp-out to the rest pose");
      }
      return;
    case SessionCommand::EmergencyStop:
      sticky_flags_ |= bit(SafetyRule::EmergencyStop);
      quickStopDrives();
      engageBrakes();
      if (phase_ == Phase::Faulted) {
        emit(makeEvent(t_s, EventKind::Alarm, EventCode::EmergencyStopInFault,
                       "emergency stop: zero torque, brakes engaged"));
      } else {
        transition(Phase::Stopped, t_s, "emergency stop: zero torque, brakes engaged");
      }
      return;
  }
}

void SessionEngine::enforceSessionLength(double t_s) noexcept {
  if (session_length_reached_ || config_.max_session_s <= 0.0 || t_s + 0.5 * config_.period_s < config_.max_session_s)
    return;
  session_length_reached_ = true;
  if (terminal() || phase_ == Phase::Stopping || phase_ == Phase::Faulted) return;  // already on its way out
  SessionEvent e =
      makeEvent(t_s, EventKind::Alarm, EventCode::SessionMaxLength, "maximum session length reached: controlled stop");
  e.value = t_s;
  e.limit = config_.max_session_s;
  emit(e);
  if (phase_ == Phase::Idle || phase_ == Phase::PreChecks) {
    engageBrakes();
    transition(Phase::Stopped, t_s, "maximum session length reached");
  } else {
    moveToRest(last_ref_, t_s, AfterMove::Stopped);
    transition(Phase::Stopping, t_s, "maximum session length: ramp-out to the rest pose");
  }
}

}  // namespace ulel::session
