#include "ulel/experiments/excitation_trajectories.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace ulel::experiments {

FourierExcitation::FourierExcitation(const model::DeviceConfig& device, double period_s, double margin_rad,
                                     double duration_s)
    : duration_s_(duration_s) {
  if (!(period_s > 0.0)) throw std::invalid_argument("FourierExcitation: period_s must be positive");
  w_ = 2.0 * std::numbers::pi / period_s;
  for (int i = 0; i < kJoints; ++i) {
    const auto& j = device.joints[static_cast<size_t>(i)];
    const double half = 0.5 * (j.q_max_rad - j.q_min_rad) - margin_rad;
    if (!(margin_rad >= 0.0) || !(half > 0.0))
      throw std::invalid_argument("FourierExcitation: margin_rad leaves no room in joints[" + std::to_string(i) + "]");
    centre_[i] = 0.5 * (j.q_max_rad + j.q_min_rad);
    for (int k = 0; k < kHarmonics; ++k) {
      amp_(i, k) = 1.0 / (k + 1.0);
      phase_(i, k) = 1.3 * (i + 1) * (k + 1) + 0.4 * k * k;
    }
    // Scale so the peak over one period equals `half`.
    double peak = 0.0;
    for (int n = 0; n < 4000; ++n) {
      const double t = period_s * n / 4000.0;
      double x = 0.0;
      for (int k = 0; k < kHarmonics; ++k) x += amp_(i, k) * std::sin((k + 1) * w_ * t + phase_(i, k));
      peak = std::max(peak, std::abs(x));
    }
    amp_.row(i) *= half / peak;
  }
}

trajectory::ReferenceSample FourierExcitation::sample(double t) const noexcept {
  trajectory::ReferenceSample s;
  for (int i = 0; i < kJoints; ++i) {
    s.q_rad[i] = centre_[i];
    for (int k = 0; k < kHarmonics; ++k) {
      const double wk = (k + 1) * w_, ph = wk * t + phase_(i, k);
      s.q_rad[i] += amp_(i, k) * std::sin(ph);
      s.dq_radps[i] += amp_(i, k) * wk * std::cos(ph);
      s.ddq_radps2[i] -= amp_(i, k) * wk * wk * std::sin(ph);
    }
  }
  return s;
}

E1Trajectory::E1Trajectory(double move_s, double hold_s, const Vec3& amp) {
  if (!(move_s > 0.0) || !(hold_s >= 0.0)) throw std::invalid_argument("E1Trajectory: move_s > 0, hold_s >= 0");
  const auto at = [](int joint, double q) {
    trajectory::ReferenceSample s;
    if (joint >= 0) s.q_rad[joint] = q;
    return s;
  };
  const trajectory::ReferenceSample rest = at(-1, 0.0);
  const std::array<std::pair<trajectory::ReferenceSample, trajectory::ReferenceSample>, kMoves> legs = {{
      {rest, at(0, amp[0])},
      {at(0, amp[0]), rest},
      {rest, at(1, amp[1])},
      {at(1, amp[1]), rest},
      {rest, at(2, amp[2])},
      {at(2, amp[2]), at(2, -amp[2])},
      {at(2, -amp[2]), rest},
  }};
  double t = hold_s;
  for (int m = 0; m < kMoves; ++m) {
    // Extension through the full +-amplitude of the wrist takes twice as long.
    const double T = (m == 5) ? 2.0 * move_s : move_s;
    moves_[static_cast<size_t>(m)] =
        trajectory::QuinticMove(legs[static_cast<size_t>(m)].first, legs[static_cast<size_t>(m)].second, T);
    start_s_[static_cast<size_t>(m)] = t;
    t += T;
    if (m == 1 || m == 3) t += hold_s;  // pause between joints
  }
  duration_s_ = t + hold_s;
}

trajectory::ReferenceSample E1Trajectory::sample(double t) const noexcept {
  // QuinticMove::sample holds `from` before its start and the (resting) end state after it.
  size_t m = 0;
  while (m + 1 < moves_.size() && t >= start_s_[m + 1]) ++m;
  return moves_[m].sample(t - start_s_[m]);
}

ConstantVelocitySweep::ConstantVelocitySweep(const Vec3& from, int joint, double to, double speed, double blend_s)
    : from_(from), joint_(joint), v_(0.0), blend_s_(blend_s), cruise_s_(0.0) {
  if (joint < 0 || joint >= kJoints) throw std::invalid_argument("ConstantVelocitySweep: joint must be 0, 1 or 2");
  if (!(speed > 0.0) || !(blend_s > 0.0))
    throw std::invalid_argument("ConstantVelocitySweep: speed_radps and blend_s must be positive");
  const double d = to - from[joint];
  v_ = d >= 0.0 ? speed : -speed;
  // Each blend covers v blend / 2; the cruise covers the rest.
  cruise_s_ = (std::abs(d) - speed * blend_s) / speed;
  if (!(cruise_s_ > 0.0)) throw std::invalid_argument("ConstantVelocitySweep: the sweep is too short for its blends");
}

trajectory::ReferenceSample ConstantVelocitySweep::sample(double t) const noexcept {
  trajectory::ReferenceSample s;
  s.q_rad = from_;
  const double T = duration();
  const double tc = std::clamp(t, 0.0, T);
  // Velocity profile v * S(x), S = 3x^2 - 2x^3 on each blend; position = integral.
  const auto blendPos = [&](double x) { return v_ * blend_s_ * (x * x * x - 0.5 * x * x * x * x); };
  double q = 0.0, dq = 0.0, ddq = 0.0;
  if (tc < blend_s_) {
    const double x = tc / blend_s_;
    q = blendPos(x);
    dq = v_ * (3 * x * x - 2 * x * x * x);
    ddq = v_ * (6 * x - 6 * x * x) / blend_s_;
  } else if (tc < blend_s_ + cruise_s_) {
    q = 0.5 * v_ * blend_s_ + v_ * (tc - blend_s_);
    dq = v_;
  } else {
    const double x = (T - tc) / blend_s_;  // mirror of the start
    q = v_ * blend_s_ + v_ * cruise_s_ - blendPos(x);
    dq = v_ * (3 * x * x - 2 * x * x * x);
    ddq = -v_ * (6 * x - 6 * x * x) / blend_s_;
  }
  if (t >= T) dq = ddq = 0.0;
  s.q_rad[joint_] += q;
  s.dq_radps[joint_] = dq;
  s.ddq_radps2[joint_] = ddq;
  return s;
}

}  // namespace ulel::experiments
