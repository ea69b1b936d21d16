#pragma once
// Third-order state-variable filter (SVF), one per joint:
//   H(s) = wc / (s + wc) * wc^2 / (s^2 + 2 zeta wc s + wc^2),
// fed with a measured signal x (position, or torque). It returns the filtered
// value x_f and its exact first and second derivatives dx_f, ddx_f, so
// W(q_f, dq_f, ddq_f) can be formed without ever measuring the acceleration.
// Applying the SAME filter to the torque keeps tau_f and W_f consistent (the
// filter commutes with the linear part of the dynamics; the residual mismatch
// from the nonlinear terms is of order (motion bandwidth / wc)^2).
// Why third order: with a second-order SVF the acceleration output
// wc^2 (x - x_f) - 2 zeta wc dx_f feeds the input straight through, so white
// position noise (40 dB SNR: ~6 mrad) reaches ddq_f amplified by wc^2 and, through
// M ddq_f, biases least squares (errors in variables). The first-order
// pre-stage makes ddq_f strictly proper (noise rolled off above wc).
//
// How the ch. 3 identifier gets ddq: the plant's true acceleration is not
// measurable, so the estimator and the adaptive controller feed the measured
// position through this SVF (default wc = 2 pi 8 Hz, zeta = 1/sqrt 2) and use
// its second derivative; the commanded torque goes through an identical SVF.
//
// Discretization: trapezoidal (Tustin) rule on the 2-state linear system,
// A-stable for any dt. update() is RT-safe (fixed-size, no heap, no exceptions).
#include "ulel/types.hpp"

namespace ulel::identify {

class StateVariableFilter {
 public:
  /// cutoff_hz > 0, damping > 0. Throws std::invalid_argument naming the field.
  explicit StateVariableFilter(double cutoff_hz = 8.0, double damping = 0.7071067811865476);

  /// At rest at x0 (x_f = x0, derivatives zero). RT-safe.
  void reset(const Vec3& x0) noexcept;
  /// One step of dt_s > 0 with input x (held linearly between samples). RT-safe.
  void update(const Vec3& x, double dt_s) noexcept;

  [[nodiscard]] const Vec3& value() const noexcept { return x1_; }
  [[nodiscard]] const Vec3& rate() const noexcept { return x2_; }
  [[nodiscard]] const Vec3& acceleration() const noexcept { return x3_; }
  [[nodiscard]] double cutoffHz() const noexcept { return cutoff_hz_; }

 private:
  void prepare(double dt_s) noexcept;

  double cutoff_hz_, zeta_, wc_;
  double dt_cached_ = -1.0;
  // x+ = Ad x + Bd (u + u+) / 2 for the state [x1, x2].
  double a11_ = 1, a12_ = 0, a21_ = 0, a22_ = 1, b1_ = 0, b2_ = 0;
  double p_a_ = 1.0, p_b_ = 0.0;  ///< pre-stage: y+ = p_a y + p_b (x + x_prev)
  Vec3 y_ = Vec3::Zero(), x_prev_ = Vec3::Zero();
  Vec3 x1_ = Vec3::Zero(), x2_ = Vec3::Zero(), x3_ = Vec3::Zero(), u_prev_ = Vec3::Zero();
};

}  // namespace ulel::identify
