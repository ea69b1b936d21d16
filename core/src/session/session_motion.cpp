// The engine's moves (RT): a quintic to a hold, the stop that never leaves the range of motion, the
// move to the rest pose. Nothing here allocates, locks, does I/O or throws.
#include <cmath>

#include "engine_internal.hpp"
#include "ulel/session/session_engine.hpp"

namespace ulel::session {

using detail::atRest;
using detail::kMovingThreshold_radps;

void SessionEngine::startMove(const trajectory::ReferenceSample& from, const trajectory::ReferenceSample& to,
                              double duration_s, double t_s, AfterMove after) noexcept {
  move_ = trajectory::QuinticMove(from, to, duration_s);
  move_start_s_ = t_s;
  motion_ = Motion::Move;
  after_move_ = after;
}

void SessionEngine::planDeceleration(const trajectory::ReferenceSample& from, double preferred_s,
                                     trajectory::ReferenceSample& target, double& duration_s) const noexcept {
  // The stop is the quintic from (q, v, a) to rest at q + D(T), D(T) = v T / 2 + a T^2 / 12: a quartic
  // whose speed (1 - s)^2 (v (1 + 2 s) + a T s), s = t / T, keeps the sign of v as long as a does not
  // oppose v or T <= 3 |v / a|. It never turns back, so it never passes its end. T is preferred_s,
  // shortened until every joint's end lies inside the range of motion that the supervisor enforces
  // (D grows with T over that interval), the room ahead counted from the farther of the reference and
  // the measured position: neither the reference nor the arm, which lags or leads it, is planned past
  // the edge. By construction: no overshoot, no range-of-motion trip from the stop itself.
  double T = preferred_s;
  Vec3 start = from.q_rad;
  for (int j = 0; j < kJoints; ++j) {
    const JointRangeOfMotion r = supervisor_.rangeOfMotion(j);
    start[j] = std::fmin(std::fmax(from.q_rad[j], r.lo_rad), r.hi_rad);
    const double v = from.dq_radps[j], a = from.ddq_radps2[j];
    double dir = 0.0;  // the direction the joint is going
    if (std::fabs(v) > 1e-9) {
      dir = std::copysign(1.0, v);
    } else if (std::fabs(a) > 1e-9) {
      dir = std::copysign(1.0, a);
    } else {
      continue;
    }
    const double vd = dir * v, ad = dir * a;  // along the motion: vd >= 0
    if (ad < 0.0 && vd > 0.0) T = std::fmin(T, 3.0 * vd / -ad);
    const double ahead = dir > 0.0 ? std::fmax(start[j], measured_.q_rad[j]) : std::fmin(start[j], measured_.q_rad[j]);
    const double room = std::fmax(0.0, dir > 0.0 ? r.hi_rad - ahead : ahead - r.lo_rad);
    if (0.5 * vd * T + ad * T * T / 12.0 > room) {  // the largest T with D(T) = room
      const double disc = std::fmax(0.0, 0.25 * vd * vd + ad * room / 3.0);
      T = std::fmin(T, 2.0 * room / (0.5 * vd + std::sqrt(disc)));
    }
  }
  T = std::fmax(T, 2.0 * config_.period_s);
  target = atRest(start);
  for (int j = 0; j < kJoints; ++j) {  // already at the edge: a stop in 2 cycles holds on it
    const JointRangeOfMotion r = supervisor_.rangeOfMotion(j);
    const double end = start[j] + 0.5 * from.dq_radps[j] * T + from.ddq_radps2[j] * T * T / 12.0;
    target.q_rad[j] = std::fmin(std::fmax(end, r.lo_rad), r.hi_rad);
  }
  duration_s = T;
}

void SessionEngine::holdFrom(const trajectory::ReferenceSample& from, double decel_s, double t_s) noexcept {
  trajectory::ReferenceSample target;
  double duration = decel_s;
  planDeceleration(from, decel_s, target, duration);
  startMove(from, target, duration, t_s, AfterMove::Hold);
}

void SessionEngine::moveToRest(const trajectory::ReferenceSample& from, double t_s, AfterMove after) noexcept {
  // Moving: take the speed out first (inside the range of motion), then go to the rest pose. A quintic
  // straight from a moving state to a rest pose behind it would carry on past where it is, perhaps past
  // the range's edge, before it turns.
  if (from.dq_radps.cwiseAbs().maxCoeff() > kMovingThreshold_radps) {
    double comfortable_s = config_.pause_decel_s;  // at most the ramp acceleration: |a| <= 1.5 v / T
    for (int j = 0; j < kJoints; ++j)
      comfortable_s = std::fmax(comfortable_s, 1.5 * std::fabs(from.dq_radps[j]) / config_.ramp_accel_radps2[j]);
    trajectory::ReferenceSample target;
    double duration = comfortable_s;
    planDeceleration(from, comfortable_s, target, duration);
    rest_after_ = after;
    startMove(from, target, duration, t_s, AfterMove::ThenRest);
    return;
  }
  const Vec3 displacement = plan_.rest_pose_rad - from.q_rad;
  double duration = 1.5 * trajectory::QuinticMove::minimumRestToRestDuration(displacement, config_.ramp_speed_radps,
                                                                             config_.ramp_accel_radps2);
  if (!(duration >= config_.stop_min_s)) duration = config_.stop_min_s;
  startMove(from, atRest(plan_.rest_pose_rad), duration, t_s, after);
}

}  // namespace ulel::session
