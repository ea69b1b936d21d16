#pragma once
// Reference motions of the ch. 2/3 identification and E1 experiments. Sampling
// is RT-safe (no heap, no exceptions); construction may throw on bad arguments.
#include <array>

#include "ulel/angles.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/trajectory/quintic.hpp"
#include "ulel/trajectory/reference.hpp"

namespace ulel::experiments {

/// Exciting trajectory for identification: a five-harmonic Fourier series per
/// joint, q_i(t) = c_i + sum_k a_ik sin(k w t + phi_ik), w = 2 pi / period,
/// with fixed coefficients (a_ik ~ 1/k, distinct phases per joint) scaled so
/// that q stays inside each joint's range of motion with `margin_rad` to spare,
/// centred in the range. Periodic, smooth (C-infinity); all joints move at once.
class FourierExcitation final : public trajectory::ReferenceTrajectory {
 public:
  /// period_s > 0, margin_rad >= 0 and smaller than half of every range.
  FourierExcitation(const model::DeviceConfig& device, double period_s = 10.0, double margin_rad = 0.1,
                    double duration_s = 1e300);
  [[nodiscard]] trajectory::ReferenceSample sample(double t_s) const noexcept override;
  [[nodiscard]] double duration() const noexcept override { return duration_s_; }

 private:
  static constexpr int kHarmonics = 5;
  Vec3 centre_ = Vec3::Zero();
  Eigen::Matrix<double, kJoints, kHarmonics> amp_ = Eigen::Matrix<double, kJoints, kHarmonics>::Zero();
  Eigen::Matrix<double, kJoints, kHarmonics> phase_ = Eigen::Matrix<double, kJoints, kHarmonics>::Zero();
  double w_ = 0.0, duration_s_ = 0.0;
};

/// E1 passive flexion/extension (§3.5.2), one joint at a time from q = 0:
///   hold, shoulder 0 -> 60 deg -> 0, hold, elbow 0 -> 90 deg -> 0, hold,
///   wrist 0 -> +30 deg -> -30 deg -> 0, hold,
/// every move a rest-to-rest quintic (minimum-jerk: position, velocity and
/// acceleration continuous) of move_s seconds, holds of hold_s seconds. The
/// elbow starts at 0, below its 10 deg limit switch: the thesis ran it that way
/// in simulation and E1 reproduces it (an experiment, not a clinical protocol).
class E1Trajectory final : public trajectory::ReferenceTrajectory {
 public:
  static constexpr int kMoves = 7;
  explicit E1Trajectory(double move_s = 4.0, double hold_s = 1.0,
                        const Vec3& amplitude_rad = Vec3(60.0, 90.0, 30.0) * kRadPerDeg);
  [[nodiscard]] trajectory::ReferenceSample sample(double t_s) const noexcept override;
  [[nodiscard]] double duration() const noexcept override { return duration_s_; }

 private:
  std::array<trajectory::QuinticMove, kMoves> moves_{};
  std::array<double, kMoves> start_s_{};
  double duration_s_ = 0.0;
};

/// One constant-velocity sweep of a single joint for friction identification
/// (§2.6.1): from `from` the joint accelerates smoothly (cubic smoothstep
/// velocity profile over blend_s) to `velocity_radps`, holds it, and stops
/// smoothly at `to`; the other joints hold. |to - from| must allow the blends.
class ConstantVelocitySweep final : public trajectory::ReferenceTrajectory {
 public:
  ConstantVelocitySweep(const Vec3& from_rad, int joint, double to_rad, double speed_radps, double blend_s = 0.5);
  [[nodiscard]] trajectory::ReferenceSample sample(double t_s) const noexcept override;
  [[nodiscard]] double duration() const noexcept override { return 2.0 * blend_s_ + cruise_s_; }
  /// Start and end (s) of the constant-velocity part.
  [[nodiscard]] double cruiseStart() const noexcept { return blend_s_; }
  [[nodiscard]] double cruiseEnd() const noexcept { return blend_s_ + cruise_s_; }

 private:
  Vec3 from_;
  int joint_;
  double v_, blend_s_, cruise_s_;
};

}  // namespace ulel::experiments
