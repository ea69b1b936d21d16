#include "ulel/trajectory/quintic.hpp"

#include <algorithm>
#include <cmath>

namespace ulel::trajectory {

QuinticMove::QuinticMove(const ReferenceSample& a, const ReferenceSample& b, double T) noexcept
    : duration_s_(T > 0.0 ? T : 0.0) {
  if (duration_s_ <= 0.0) {
    c_.col(0) = b.q_rad;
    return;
  }
  const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  for (int i = 0; i < kJoints; ++i) {
    const double h = b.q_rad[i] - a.q_rad[i];
    const double v0 = a.dq_radps[i], v1 = b.dq_radps[i];
    const double a0 = a.ddq_radps2[i], a1 = b.ddq_radps2[i];
    c_(i, 0) = a.q_rad[i];
    c_(i, 1) = v0;
    c_(i, 2) = 0.5 * a0;
    c_(i, 3) = (20.0 * h - (8.0 * v1 + 12.0 * v0) * T - (3.0 * a0 - a1) * T2) / (2.0 * T3);
    c_(i, 4) = (-30.0 * h + (14.0 * v1 + 16.0 * v0) * T + (3.0 * a0 - 2.0 * a1) * T2) / (2.0 * T4);
    c_(i, 5) = (12.0 * h - 6.0 * (v1 + v0) * T + (a1 - a0) * T2) / (2.0 * T5);
  }
}

ReferenceSample QuinticMove::sample(double t) const noexcept {
  const double tc = std::clamp(t, 0.0, duration_s_);
  ReferenceSample s;
  for (int i = 0; i < kJoints; ++i) {
    const auto c = c_.row(i);
    s.q_rad[i] = c[0] + tc * (c[1] + tc * (c[2] + tc * (c[3] + tc * (c[4] + tc * c[5]))));
    s.dq_radps[i] = c[1] + tc * (2.0 * c[2] + tc * (3.0 * c[3] + tc * (4.0 * c[4] + tc * 5.0 * c[5])));
    s.ddq_radps2[i] = 2.0 * c[2] + tc * (6.0 * c[3] + tc * (12.0 * c[4] + tc * 20.0 * c[5]));
  }
  if (t > duration_s_) {  // hold the end state; past the end the velocity is the end velocity
    s.q_rad += s.dq_radps * (t - duration_s_);
  }
  return s;
}

double QuinticMove::minimumRestToRestDuration(const Vec3& d, const Vec3& vmax, const Vec3& amax) noexcept {
  // Rest-to-rest quintic: peak speed 15/8 |h|/T, peak acceleration 10/sqrt(3) |h|/T^2.
  double T = 0.0;
  for (int i = 0; i < kJoints; ++i) {
    const double h = std::abs(d[i]);
    if (vmax[i] > 0.0) T = std::max(T, 15.0 / 8.0 * h / vmax[i]);
    if (amax[i] > 0.0) T = std::max(T, std::sqrt(10.0 / std::sqrt(3.0) * h / amax[i]));
  }
  return T;
}

}  // namespace ulel::trajectory
