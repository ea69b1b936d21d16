// The RT part of the session engine: one cycle and the state machine. Nothing
// here allocates, locks, does I/O or throws.
#include <cmath>

#include "engine_internal.hpp"
#include "ulel/session/session_engine.hpp"

namespace ulel::session {

using detail::atRest;
using detail::following;

namespace {

/// The event code of a supervisor trip.
EventCode tripCode(SafetyRule r) noexcept {
  switch (r) {
    case SafetyRule::RangeOfMotion:
      return EventCode::JointLimit;
    case SafetyRule::Velocity:
      return EventCode::VelocityLimit;
    case SafetyRule::TorqueLimit:
      return EventCode::TorqueLimit;
    case SafetyRule::TrackingError:
      return EventCode::TrackingError;
    case SafetyRule::InteractionTorque:
      return EventCode::InteractionLimit;
    case SafetyRule::NonFinite:
      return EventCode::NonFinite;
    case SafetyRule::DeadlineWatchdog:
      return EventCode::Watchdog;
    case SafetyRule::BackendHealth:
      return EventCode::BackendHealth;
    case SafetyRule::LimitSwitch:
      return EventCode::LimitSwitch;
    case SafetyRule::EmergencyStop:
      return EventCode::EmergencyStopInFault;
    case SafetyRule::Spasm:
      return EventCode::SpasmTrip;
    case SafetyRule::TorqueSaturation:
      return EventCode::SpasmTorqueSaturation;
    case SafetyRule::None:
      break;
  }
  return EventCode::None;
}

void copyTo(std::array<double, kJoints>& dst, const Vec3& v) noexcept {
  for (int j = 0; j < kJoints; ++j) dst[static_cast<std::size_t>(j)] = v[j];
}

}  // namespace

void SessionEngine::emit(const SessionEvent& e) noexcept { (void)events_->tryPush(e); }

void SessionEngine::transition(Phase to, double t_s, const char* reason) noexcept {
  SessionEvent e = makeEvent(t_s, EventKind::Transition, EventCode::Transition, toString(phase_), " -> ", toString(to));
  e.from = phase_;
  e.to = to;
  appendMessage(e, ": ");
  appendMessage(e, reason);
  phase_ = to;
  phase_snapshot_.store(to, std::memory_order_release);  // pairs with the acquire load in phase()
  emit(e);
}

void SessionEngine::quickStopDrives() noexcept {
  // The drives' own stop first (CiA 402 quick stop: their ramp, no torque), then the brakes; the backend
  // keeps it latched until deactivate(). A backend that is not active any more has nothing to stop.
  if (!quick_stopped_) quick_stopped_ = backend_.quickStop() == BackendStatus::Ok;
}

void SessionEngine::engageBrakes() noexcept {
  motion_ = Motion::Brakes;
  command_.torque_Nm.setZero();
  command_.brake_engaged = {true, true, true};
}

SupervisionScope SessionEngine::scope() const noexcept {
  switch (motion_) {
    case Motion::Brakes:
    case Motion::Release:
      return SupervisionScope::Passive;
    case Motion::Follow:
      return SupervisionScope::Tracking;
    case Motion::Move:
      if (after_move_ == AfterMove::BrakeAfterHold) return SupervisionScope::Braking;
      if (after_move_ == AfterMove::Hold || after_move_ == AfterMove::ThenReverse) return SupervisionScope::Holding;
      return SupervisionScope::Tracking;
  }
  return SupervisionScope::Passive;
}

bool SessionEngine::terminal() const noexcept {
  return motion_ == Motion::Brakes &&
         (phase_ == Phase::Completed || phase_ == Phase::Stopped || phase_ == Phase::Faulted);
}

void SessionEngine::runPreChecks(double t_s) noexcept {
  if (t_s + 0.5 * config_.period_s < pre_checks_until_s_) return;
  const JointState& m = measured_;
  const trajectory::ReferenceSample start = plan_.reference->sample(0.0);
  const char* failure = nullptr;
  EventCode code = EventCode::None;
  int joint = -1;
  double value = 0.0, limit = 0.0;
  // First: an unreferenced joint's position means nothing, so no other check on it does either.
  int unreferenced = -1;
  for (int j = kJoints - 1; j >= 0; --j)
    if (!m.joints[static_cast<std::size_t>(j)].position_referenced) unreferenced = j;
  if (unreferenced >= 0) {
    failure = "pre-checks failed: joint position not referenced (homing or pose confirmation needed)";
    code = EventCode::PreChecksNotReferenced;
    joint = unreferenced;
  } else if (!m.healthy()) {
    failure = "pre-checks failed: backend reports a fault, timeout or pressed limit switch";
    code = EventCode::PreChecksBackendFault;
  } else if (!std::isfinite(m.q_rad.sum()) || !std::isfinite(m.dq_radps.sum())) {
    failure = "pre-checks failed: non-finite measurement";
    code = EventCode::PreChecksNonFinite;
  } else if (!supervisor_.insideRangeOfMotion(m.q_rad, supervisor_.config().rom_tolerance_rad)) {
    failure = "pre-checks failed: arm outside the range of motion";
    code = EventCode::PreChecksOutsideRange;
  } else {
    for (int j = 0; j < kJoints && failure == nullptr; ++j) {
      const double d = start.q_rad[j] - m.q_rad[j];
      if (std::fabs(d) > config_.start_tolerance_rad) {
        failure = "pre-checks failed: arm not at the trajectory start";
        code = EventCode::PreChecksNotAtStart;
        joint = j;
        value = d;
        limit = config_.start_tolerance_rad;
      }
    }
  }
  if (failure != nullptr) {
    SessionEvent e = makeEvent(t_s, EventKind::SafetyTrip, code, failure);
    e.joint = static_cast<std::int8_t>(joint);
    e.value = value;
    e.limit = limit;
    emit(e);
    engageBrakes();
    transition(Phase::Faulted, t_s, failure);
    return;
  }
  // Release the brakes with zero torque; the exercise starts on their feedback (awaitBrakeRelease).
  motion_ = Motion::Release;
  release_start_s_ = t_s;
  command_.torque_Nm.setZero();
  command_.brake_engaged = {false, false, false};
}

void SessionEngine::awaitBrakeRelease(double t_s) noexcept {
  int still_engaged = -1;
  for (int j = kJoints - 1; j >= 0; --j)
    if (measured_.joints[static_cast<std::size_t>(j)].brake_engaged) still_engaged = j;
  if (still_engaged < 0) {
    t_ref_s_ = 0.0;
    motion_ = Motion::Follow;
    if (plan_.ramp_in_end_s > 0.0) {
      transition(Phase::RampIn, t_s, "pre-checks passed, brakes released");
    } else {
      transition(Phase::Exercise, t_s, "pre-checks passed, brakes released (no ramp-in)");
    }
    return;
  }
  const double waited = t_s - release_start_s_;
  if (waited + 0.5 * config_.period_s < config_.brake_release_timeout_s) return;
  const char* failure = "brake not released: no torque applied, brakes engaged";
  SessionEvent e = makeEvent(t_s, EventKind::SafetyTrip, EventCode::BrakeNotReleased, failure);
  e.joint = static_cast<std::int8_t>(still_engaged);
  e.value = waited;
  e.limit = config_.brake_release_timeout_s;
  emit(e);
  engageBrakes();
  transition(Phase::Faulted, t_s, failure);
}

trajectory::ReferenceSample SessionEngine::reference(double t_s) noexcept {
  const double dt = config_.period_s;
  switch (motion_) {
    case Motion::Brakes:
    case Motion::Release:
      return atRest(measured_.q_rad);
    case Motion::Follow: {
      const trajectory::ReferenceTrajectory& traj = *plan_.reference;
      const double duration = traj.duration();
      const double eps = 0.5 * dt;
      trajectory::ReferenceSample ref = traj.sample(t_ref_s_);
      if (phase_ == Phase::RampIn && t_ref_s_ + eps >= plan_.ramp_in_end_s) {
        transition(Phase::Exercise, t_s, "ramp-in complete");
      }
      if (phase_ == Phase::Exercise && t_ref_s_ + eps >= plan_.exercise_end_s) {
        transition(Phase::RampOut, t_s, "exercise complete");
        const bool has_ramp_out = std::isfinite(duration) && duration > plan_.exercise_end_s + eps;
        if (!has_ramp_out) {
          final_move_planned_ = true;
          moveToRest(ref, t_s, AfterMove::Complete);
          return ref;
        }
      }
      if (phase_ == Phase::RampOut && t_ref_s_ + eps >= duration) {
        if ((ref.q_rad - plan_.rest_pose_rad).cwiseAbs().maxCoeff() > config_.rest_tolerance_rad) {
          final_move_planned_ = true;
          moveToRest(ref, t_s, AfterMove::Complete);
        } else {
          engageBrakes();
          transition(Phase::Completed, t_s, "ramp-out complete, at the rest pose");
        }
        return ref;
      }
      t_ref_s_ += dt;
      return ref;
    }
    case Motion::Move: {
      const double tau = t_s - move_start_s_;
      const trajectory::ReferenceSample ref = move_.sample(tau);
      if (tau + 0.5 * dt >= move_.duration()) {
        switch (after_move_) {
          case AfterMove::Hold:
            break;
          case AfterMove::Follow:
            motion_ = Motion::Follow;
            break;
          case AfterMove::Complete:
            engageBrakes();
            transition(Phase::Completed, t_s, "ramp-out complete, at the rest pose");
            break;
          case AfterMove::Stopped:
            engageBrakes();
            transition(Phase::Stopped, t_s, "stopped at the rest pose");
            break;
          case AfterMove::ThenRest:  // a stop while moving: at rest now, on to the rest pose
            moveToRest(atRest(ref.q_rad), t_s, rest_after_);
            break;
          case AfterMove::ThenReverse:  // spasm: held, now back to the movement start
            startMove(ref, reverse_target_, reverse_duration_s_, t_s, AfterMove::Hold);
            break;
          case AfterMove::Faulted:
            engageBrakes();
            transition(Phase::Faulted, t_s, "recording fault: stopped at the rest pose, brakes engaged");
            break;
          case AfterMove::BrakeAfterHold:
            if (t_s + 0.5 * dt >= brake_at_s_) {
              engageBrakes();
              emit(makeEvent(t_s, EventKind::Info, EventCode::ControlledStopBraked,
                             "controlled stop: held, brakes engaged"));
            }
            break;
        }
      }
      return ref;
    }
  }
  return atRest(measured_.q_rad);
}

void SessionEngine::applyVerdict(const SafetyVerdict& v, double t_s) noexcept {
  const bool saturating = (v.flags & bit(SafetyRule::TorqueLimit)) != 0;
  if (saturating && !saturating_) {
    SessionEvent e = makeEvent(t_s, EventKind::Alarm, EventCode::TorqueSaturated, "torque-limit: command saturated");
    e.joint = v.joint;
    e.value = v.action == SafetyAction::Saturate ? v.value : 0.0;
    e.limit = v.action == SafetyAction::Saturate ? v.limit : 0.0;
    emit(e);
  }
  saturating_ = saturating;
  if (v.action <= SafetyAction::Saturate) return;

  SafetyAction action = v.action;
  if (scope() == SupervisionScope::Braking && action >= SafetyAction::Hold) action = SafetyAction::SafeStop;
  if (action == SafetyAction::Hold && !following(phase_)) return;  // already stopped or stopping

  SessionEvent trip = makeEvent(t_s, EventKind::SafetyTrip, tripCode(v.rule), toString(v.rule), ": ", toString(action));
  trip.joint = v.joint;
  trip.value = v.value;
  trip.limit = v.limit;
  if (v.rule == SafetyRule::BackendHealth && v.joint >= 0 && v.joint < kJoints) {
    // A drive fault: the drive's error code (value) and CiA 402 state go into the log.
    const JointHealth& h = measured_.joints[static_cast<std::size_t>(v.joint)];
    char code[] = " (drive fault 0x0000, ";
    constexpr char kHex[] = "0123456789ABCDEF";
    for (int i = 0; i < 4; ++i) code[16 + i] = kHex[(h.fault_code >> (12 - 4 * i)) & 0xF];
    appendMessage(trip, code);
    appendMessage(trip, toString(h.drive_state));
    appendMessage(trip, ")");
  }
  emit(trip);

  switch (action) {
    case SafetyAction::Hold: {
      paused_from_ = phase_;
      const SafetyConfig& sc = supervisor_.config();
      if (sc.interaction_response == InteractionResponse::Reverse && motion_ == Motion::Follow && sc.reverse_s > 0.0) {
        double back = t_ref_s_ - sc.reverse_s;
        if (back < 0.0) back = 0.0;
        const double duration = sc.reverse_s > config_.pause_decel_s ? sc.reverse_s : config_.pause_decel_s;
        startMove(last_ref_, atRest(plan_.reference->sample(back).q_rad), duration, t_s, AfterMove::Hold);
        t_ref_s_ = back;
        transition(Phase::Paused, t_s, "interaction torque: move back along the path and hold");
      } else {
        holdFrom(last_ref_, config_.pause_decel_s, t_s);
        transition(Phase::Paused, t_s, "interaction torque: hold");
      }
      return;
    }
    case SafetyAction::ControlledStop: {
      trajectory::ReferenceSample from;
      from.q_rad = measured_.q_rad;
      from.dq_radps = measured_.dq_radps;
      holdFrom(from, config_.controlled_stop_s, t_s);
      after_move_ = AfterMove::BrakeAfterHold;
      brake_at_s_ = t_s + config_.controlled_stop_s + config_.controlled_stop_hold_s;
      transition(Phase::Faulted, t_s, toString(v.rule));
      return;
    }
    case SafetyAction::SafeStop:
      quickStopDrives();
      engageBrakes();
      if (phase_ != Phase::Faulted) transition(Phase::Faulted, t_s, toString(v.rule));
      return;
    default:
      return;
  }
}

void SessionEngine::cycle(double lateness_s) noexcept {
  const double dt = config_.period_s;
  const double t_s = static_cast<double>(cycle_) * dt;

  SessionCommand c;
  while (mailbox_.poll(c)) handleCommand(c, t_s);
  checkRecording(t_s);
  enforceSessionLength(t_s);

  // Timing: the sample describes the plant at the previous write()'s instant (CAN: the SYNC that
  // write() sent; JointState::sample_time_ns is each joint's reception time), and this cycle's
  // command acts from the next one on: one period of command latency, the same on both backends.
  // The observer and the controller therefore step with dt = period and u_prev_ (the command that
  // acted over the sampled period), not with the reception times, whose spread is the bus's jitter.
  // A late sample (Timeout, the link not declared lost) keeps the last good one: what the backend
  // left in the buffer is not trusted. The supervisor counts the run (max_consecutive_late_samples).
  const BackendStatus read_status = backend_.read(sample_);
  const bool late = read_status == BackendStatus::Timeout && !sample_.comm_timeout;
  if (late) {
    ++late_samples_;
  } else {
    late_samples_ = 0;
    measured_ = sample_;
  }
  const bool backend_ok = (read_status == BackendStatus::Ok || late) && last_write_ok_;
  if (phase_ == Phase::PreChecks) {
    if (motion_ == Motion::Release) {
      awaitBrakeRelease(t_s);
    } else {
      runPreChecks(t_s);
    }
  }

  const trajectory::ReferenceSample ref = reference(t_s);
  last_ref_ = ref;
  const bool in_exercise = phase_ == Phase::Exercise && motion_ == Motion::Follow;
  const bool braked = motion_ == Motion::Brakes || motion_ == Motion::Release;  // no torque

  const Vec3* tau_h = nullptr;
  Vec3 dq_ctrl = measured_.dq_radps;
  if (observer_ != nullptr && !braked) {
    observe::ObserverInput oi;
    oi.dt_s = dt;
    oi.q_rad = measured_.q_rad;
    oi.dq_radps = measured_.dq_radps;
    oi.tau_cmd_Nm = u_prev_;
    const observe::ObserverEstimate& est = observer_->update(oi);
    tau_h = &est.tau_h_Nm;
    if (config_.controller_uses_observer_velocity) dq_ctrl = est.dq_radps;
  }

  Vec3 u = Vec3::Zero();
  if (!braked) {
    control::ControlInput ci;
    ci.t_s = t_s;
    ci.dt_s = dt;
    ci.q_rad = measured_.q_rad;
    ci.dq_radps = dq_ctrl;
    ci.ref = ref;
    u = controller_.update(ci);
  }

  SafetyInput in;
  in.measured = &measured_;
  in.backend_ok = backend_ok;
  in.consecutive_late_samples = late_samples_;
  in.reference = &ref;
  in.u_Nm = u;
  in.tau_h_hat_Nm = tau_h;
  in.lateness_s = lateness_s;
  in.consecutive_overruns = consecutive_overruns_;
  in.scope = scope();
  const SafetyVerdict verdict = supervisor_.check(in);
  std::uint32_t spasm_flags = 0;
  // The spasm rule first: its reaction (hold, back, continue) takes precedence over
  // the manual-resume hold of the absolute interaction limit; SafeStop and
  // ControlledStop verdicts still override it in applyVerdict().
  if (spasm_) superviseSpasm(tau_h, u, ref, verdict, t_s, spasm_flags);
  applyVerdict(verdict, t_s);

  if (motion_ == Motion::Brakes) {
    command_.torque_Nm.setZero();
    command_.brake_engaged = {true, true, true};
  } else if (motion_ == Motion::Release) {
    command_.torque_Nm.setZero();
    command_.brake_engaged = {false, false, false};
  } else {
    command_.torque_Nm = verdict.u_Nm;
    command_.brake_engaged = {false, false, false};
  }
  last_write_ok_ = backend_.write(command_) == BackendStatus::Ok;
  u_prev_ = command_.torque_Nm;

  if (in_exercise) {
    tracking_.add(t_ref_s_, measured_.q_rad, ref.q_rad, command_.torque_Nm);
    if (tau_h != nullptr) tau_h_.add(t_ref_s_, *tau_h);
  }

  TelemetrySample s;
  s.cycle = cycle_;
  s.t_s = t_s;
  s.phase = phase_;
  copyTo(s.q_rad, measured_.q_rad);
  copyTo(s.qd_rad, ref.q_rad);
  copyTo(s.dq_radps, dq_ctrl);
  copyTo(s.u_Nm, command_.torque_Nm);
  if (tau_h != nullptr) copyTo(s.tau_h_hat_Nm, *tau_h);
  s.safety_flags = verdict.flags | sticky_flags_ | spasm_flags;
  telemetry_stall_cycles_ = telemetry_->tryPush(s) ? 0 : telemetry_stall_cycles_ + 1;
  ++cycle_;
  publish(verdict, s.safety_flags);
}

}  // namespace ulel::session
