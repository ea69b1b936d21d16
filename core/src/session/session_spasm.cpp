// The spasm rule of the session engine (RT): runs the SpasmDetector every cycle
// and carries out the CPM-style reaction described in session_engine.hpp.
// Nothing here allocates, locks, does I/O or throws.
#include <cmath>

#include "ulel/joints.hpp"
#include "ulel/session/session_engine.hpp"

namespace ulel::session {

namespace {

const char* jointName(int j) noexcept {
  return j >= 0 && j < kJoints ? kJointNames[static_cast<std::size_t>(j)].data() : "?";
}

/// Appends v with `decimals` digits after the point (|v| < 1e9). RT-safe.
void appendFixed(SessionEvent& e, double v, int decimals) noexcept {
  char buf[32];
  int n = 0;
  if (!std::isfinite(v)) {
    appendMessage(e, "?");
    return;
  }
  if (v < 0.0) {
    buf[n++] = '-';
    v = -v;
  }
  double scale = 1.0;
  for (int i = 0; i < decimals; ++i) scale *= 10.0;
  auto units = static_cast<unsigned long long>(std::llround(std::fmin(v, 1e9) * scale));
  const unsigned long long whole = units / static_cast<unsigned long long>(scale);
  unsigned long long frac = units % static_cast<unsigned long long>(scale);
  char digits[24];
  int d = 0;
  unsigned long long w = whole;
  do {
    digits[d++] = static_cast<char>('0' + w % 10);
    w /= 10;
  } while (w != 0 && d < 20);
  while (d > 0) buf[n++] = digits[--d];
  if (decimals > 0) {
    buf[n++] = '.';
    for (int i = decimals - 1; i >= 0; --i) {
      digits[i] = static_cast<char>('0' + frac % 10);
      frac /= 10;
    }
    for (int i = 0; i < decimals; ++i) buf[n++] = digits[i];
  }
  buf[n] = '\0';
  appendMessage(e, buf);
}

void appendCount(SessionEvent& e, std::uint32_t v) noexcept { appendFixed(e, static_cast<double>(v), 0); }

bool followingPhase(Phase p) noexcept { return p == Phase::RampIn || p == Phase::Exercise || p == Phase::RampOut; }

}  // namespace

double SessionEngine::reverseTarget_s(int joint) const noexcept {
  const trajectory::ReferenceTrajectory& traj = *plan_.reference;
  const double t = t_ref_s_;
  const std::optional<double> own = traj.movementStart_s(t, joint);
  if (own && *own < t) return *own;
  // The tripping joint is holding still: the current movement is the latest one under way.
  bool known = own.has_value();
  double latest = -1.0;
  for (int j = 0; j < kJoints; ++j) {
    const std::optional<double> s = traj.movementStart_s(t, j);
    if (!s) continue;
    known = true;
    if (*s<t&& * s> latest) latest = *s;
  }
  if (latest >= 0.0) return latest;
  if (known) return t;                                     // nothing moves: hold where the arm is
  const double back = t - supervisor_.config().reverse_s;  // no notion of movements: go back reverse_s
  return back > 0.0 ? back : 0.0;
}

void SessionEngine::closeSpasmEpisode(double t_s) noexcept {
  if (!episode_open_) return;
  episode_open_ = false;
  SessionEvent e =
      makeEvent(t_s, EventKind::Info, EventCode::SpasmCalm, "spasm on ", jointName(episode_joint_), " subsided: peak ");
  appendFixed(e, episode_peak_Nm_, 2);
  appendMessage(e, " N·m, ");
  appendFixed(e, t_s - spasm_trip_s_, 2);
  appendMessage(e, " s after the trip");
  e.joint = static_cast<std::int8_t>(episode_joint_);
  e.value = episode_peak_Nm_;
  e.limit = episode_limit_;
  emit(e);
}

void SessionEngine::reactToSpasm(const SpasmVerdict& v, bool interaction_limit, double t_s) noexcept {
  ++spasm_count_;
  const SpasmDetectionConfig& sc = spasm_->config();
  const bool saturation = v.trip == SpasmTrip::TorqueSaturation;
  spasm_flags_ = bit(saturation ? SafetyRule::TorqueSaturation : SafetyRule::Spasm);
  if (interaction_limit) spasm_flags_ |= bit(SafetyRule::InteractionTorque);
  SessionEvent trip =
      makeEvent(t_s, EventKind::SafetyTrip, saturation ? EventCode::SpasmTorqueSaturation : EventCode::SpasmTrip,
                saturation ? "torque-saturation " : "spasm ");
  appendCount(trip, spasm_count_);
  appendMessage(trip, " of ");
  appendCount(trip, sc.max_spasms);
  appendMessage(trip, " on ");
  appendMessage(trip, jointName(v.joint));
  if (interaction_limit) appendMessage(trip, " (absolute interaction limit)");
  trip.joint = static_cast<std::int8_t>(v.joint);
  trip.value = v.value;
  trip.limit = v.limit;
  spasm_trip_s_ = t_s;
  calm_since_s_ = -1.0;
  episode_open_ = true;
  episode_joint_ = v.joint;
  // The episode follows the filtered residual (the trip's own value for a residual trip).
  episode_peak_Nm_ = saturation || interaction_limit ? spasm_->filteredResidual_Nm()[v.joint] : v.value;
  episode_limit_ = saturation || interaction_limit ? sc.threshold_Nm[v.joint] : v.limit;

  if (spasm_count_ >= sc.max_spasms) {
    appendMessage(trip, ": limit reached, stop");
    trip.code = EventCode::SpasmMaxReached;
    emit(trip);
    spasm_stage_ = SpasmStage::Stopping;
    moveToRest(last_ref_, t_s, AfterMove::Stopped);
    transition(Phase::Stopping, t_s, "spasm limit reached: ramp-out to the rest pose");
    return;
  }
  appendMessage(trip, ": hold, back to the movement start");
  emit(trip);
  paused_from_ = phase_;
  // Where to go back to: the start of the current movement, unless the final move to
  // the rest pose was under way (then hold and redo that move).
  const bool final_move = motion_ == Motion::Move && after_move_ == AfterMove::Complete;
  if (!final_move) {
    const double back = reverseTarget_s(v.joint);
    reverse_target_ = trajectory::ReferenceSample{};
    reverse_target_.q_rad = plan_.reference->sample(back).q_rad;
    t_ref_s_ = back;
  }
  // Decelerate to a hold first, then move back at the reduced speed.
  holdFrom(last_ref_, sc.stop_s, t_s);
  if (!final_move) {
    const Vec3 hold_pose = move_.sample(move_.duration()).q_rad;
    double d = trajectory::QuinticMove::minimumRestToRestDuration(reverse_target_.q_rad - hold_pose,
                                                                  sc.reverse_speed_radps, sc.reverse_accel_radps2);
    if (!(d >= config_.pause_decel_s)) d = config_.pause_decel_s;
    reverse_duration_s_ = d;
    after_move_ = AfterMove::ThenReverse;
  }
  spasm_stage_ = SpasmStage::Reacting;
  transition(Phase::Paused, t_s,
             saturation ? "torque saturation: hold, then back to the movement start"
                        : "spasm: hold, then back to the movement start");
}

void SessionEngine::superviseSpasm(const Vec3* tau_h, const Vec3& u_requested, const trajectory::ReferenceSample& ref,
                                   const SafetyVerdict& safety_verdict, double t_s, std::uint32_t& flags) noexcept {
  const SafetyConfig& safety = supervisor_.config();
  SpasmInput in;
  in.dt_s = config_.period_s;
  in.q_rad = &measured_.q_rad;
  in.tau_h_hat_Nm = tau_h;
  in.q_ref_rad = &ref.q_rad;
  in.u_requested_Nm = u_requested;
  for (int j = 0; j < kJoints; ++j) in.torque_limit_Nm[j] = safety.joints[static_cast<std::size_t>(j)].max_torque_Nm;
  // Armed while following the reference (or moving back onto it) with an observer.
  in.armed = tau_h != nullptr && spasm_stage_ == SpasmStage::None && followingPhase(phase_) &&
             scope() == SupervisionScope::Tracking;
  SpasmVerdict v = spasm_->update(in);
  // The supervisor's absolute interaction limit (base + the arm's peak gravity) can
  // fire first, at a pose where the arm's own weight is near its peak and adds to the
  // spasm. With the spasm rule on it starts the same reaction (counted as a spasm)
  // instead of a hold that waits for a manual resume. Its verdict's Hold is then
  // ignored by applyVerdict() (the session is paused already).
  bool interaction_limit = false;
  if (v.trip == SpasmTrip::None && in.armed && safety_verdict.action == SafetyAction::Hold &&
      safety_verdict.rule == SafetyRule::InteractionTorque && safety_verdict.joint >= 0 &&
      safety_verdict.joint < kJoints) {
    v.trip = SpasmTrip::Spasm;
    v.joint = safety_verdict.joint;
    v.value = safety_verdict.value;
    v.limit = safety_verdict.limit;
    interaction_limit = true;
  }

  if (episode_open_) {
    const double r = spasm_->filteredResidual_Nm()[episode_joint_];
    if (std::fabs(r) > std::fabs(episode_peak_Nm_)) episode_peak_Nm_ = r;
    if (v.calm) closeSpasmEpisode(t_s);
  }
  if (v.trip != SpasmTrip::None) {
    reactToSpasm(v, interaction_limit, t_s);
    flags |= spasm_flags_;
    return;
  }
  if (spasm_stage_ == SpasmStage::None) return;
  flags |= spasm_flags_;
  if (spasm_stage_ == SpasmStage::Stopping) {
    if (phase_ != Phase::Stopping) spasm_stage_ = SpasmStage::None;
    return;
  }
  // Reacting: an operator command (resume, stop) or a fault may have ended the pause.
  if (phase_ != Phase::Paused) {
    spasm_stage_ = SpasmStage::None;
    spasm_flags_ = 0;
    return;
  }
  const SpasmDetectionConfig& sc = spasm_->config();
  if (t_s - spasm_trip_s_ >= sc.max_hold_s) {
    SessionEvent e = makeEvent(t_s, EventKind::SafetyTrip, EventCode::SpasmNotSubsiding, "spasm on ",
                               jointName(episode_joint_), " has not subsided: stop");
    e.joint = static_cast<std::int8_t>(episode_joint_);
    e.value = spasm_->filteredResidual_Nm()[episode_joint_ >= 0 ? episode_joint_ : 0];
    e.limit = sc.max_hold_s;
    emit(e);
    spasm_stage_ = SpasmStage::Stopping;
    moveToRest(last_ref_, t_s, AfterMove::Stopped);
    transition(Phase::Stopping, t_s, "spasm not subsiding: ramp-out to the rest pose");
    return;
  }
  if (v.calm) {
    if (calm_since_s_ < 0.0) calm_since_s_ = t_s;
  } else {
    calm_since_s_ = -1.0;
  }
  const bool back_at_start = motion_ == Motion::Move && after_move_ == AfterMove::Hold &&
                             t_s - move_start_s_ + 0.5 * config_.period_s >= move_.duration();
  if (back_at_start && calm_since_s_ >= 0.0 && t_s - calm_since_s_ + 0.5 * config_.period_s >= sc.calm_s) {
    closeSpasmEpisode(t_s);
    spasm_stage_ = SpasmStage::None;
    spasm_flags_ = 0;
    if (paused_from_ == Phase::RampOut && final_move_planned_) {
      moveToRest(last_ref_, t_s, AfterMove::Complete);
    } else {
      startMove(last_ref_, plan_.reference->sample(t_ref_s_), config_.resume_s, t_s, AfterMove::Follow);
    }
    transition(paused_from_, t_s, "calm again after the spasm: continue");
  }
}

}  // namespace ulel::session
