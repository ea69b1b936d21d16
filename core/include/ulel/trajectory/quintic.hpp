#pragma once
// A quintic polynomial move per joint between two states (position, velocity,
// acceleration) over a fixed duration: position, velocity and acceleration are
// continuous at both ends. Building and sampling are RT-safe (no heap), so the
// session engine can plan a ramp-out from wherever the arm is.
#include "ulel/trajectory/reference.hpp"
#include "ulel/types.hpp"

namespace ulel::trajectory {

class QuinticMove {
 public:
  QuinticMove() = default;
  /// From `from` at t = 0 to `to` at t = duration_s (> 0). RT-safe.
  QuinticMove(const ReferenceSample& from, const ReferenceSample& to, double duration_s) noexcept;
  /// Clamped to [0, duration]: before the start it returns `from`, after the end `to`. RT-safe.
  [[nodiscard]] ReferenceSample sample(double t_s) const noexcept;
  [[nodiscard]] double duration() const noexcept { return duration_s_; }

  /// The shortest duration (s) that keeps |dq| <= max_speed and |ddq| <= max_accel on every
  /// joint for a rest-to-rest move of the given displacement (closed form). RT-safe.
  [[nodiscard]] static double minimumRestToRestDuration(const Vec3& displacement_rad, const Vec3& max_speed_radps,
                                                        const Vec3& max_accel_radps2) noexcept;

 private:
  // q_i(t) = sum_k c(i, k) t^k, k = 0..5
  Eigen::Matrix<double, kJoints, 6> c_ = Eigen::Matrix<double, kJoints, 6>::Zero();
  double duration_s_ = 0.0;
};

}  // namespace ulel::trajectory
