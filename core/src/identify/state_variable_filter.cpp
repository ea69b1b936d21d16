#include "ulel/identify/state_variable_filter.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ulel::identify {

StateVariableFilter::StateVariableFilter(double cutoff_hz, double damping) : cutoff_hz_(cutoff_hz), zeta_(damping) {
  if (!(cutoff_hz > 0.0) || !std::isfinite(cutoff_hz))
    throw std::invalid_argument("StateVariableFilter: cutoff_hz must be a positive finite number");
  if (!(damping > 0.0) || !std::isfinite(damping))
    throw std::invalid_argument("StateVariableFilter: damping must be a positive finite number");
  wc_ = 2.0 * std::numbers::pi * cutoff_hz;
}

void StateVariableFilter::reset(const Vec3& x0) noexcept {
  x1_ = x0;
  x2_.setZero();
  x3_.setZero();
  u_prev_ = x0;
  y_ = x0;
  x_prev_ = x0;
}

void StateVariableFilter::prepare(double dt) noexcept {
  if (dt == dt_cached_) return;
  dt_cached_ = dt;
  // Continuous: x1' = x2, x2' = -wc^2 x1 - 2 zeta wc x2 + wc^2 u.
  // Tustin: (I - dt/2 A) x+ = (I + dt/2 A) x + dt/2 B (u + u+).
  const double w2 = wc_ * wc_, c = 2.0 * zeta_ * wc_, h = 0.5 * dt;
  // M = I - h A = [[1, -h], [h w2, 1 + h c]]
  const double m11 = 1.0, m12 = -h, m21 = h * w2, m22 = 1.0 + h * c;
  const double det = m11 * m22 - m12 * m21;
  const double i11 = m22 / det, i12 = -m12 / det, i21 = -m21 / det, i22 = m11 / det;
  // N = I + h A = [[1, h], [-h w2, 1 - h c]]
  const double n11 = 1.0, n12 = h, n21 = -h * w2, n22 = 1.0 - h * c;
  a11_ = i11 * n11 + i12 * n21;
  a12_ = i11 * n12 + i12 * n22;
  a21_ = i21 * n11 + i22 * n21;
  a22_ = i21 * n12 + i22 * n22;
  // B = [0, w2]; Bd = M^{-1} h B (applied to u + u+).
  b1_ = i12 * h * w2;
  b2_ = i22 * h * w2;
  // Pre-stage y' = wc (x - y), Tustin.
  p_a_ = (1.0 - h * wc_) / (1.0 + h * wc_);
  p_b_ = h * wc_ / (1.0 + h * wc_);
}

void StateVariableFilter::update(const Vec3& x, double dt) noexcept {
  if (!(dt > 0.0)) return;
  prepare(dt);
  y_ = p_a_ * y_ + p_b_ * (x + x_prev_);
  x_prev_ = x;
  const Vec3 u = y_ + u_prev_;
  const Vec3 n1 = a11_ * x1_ + a12_ * x2_ + b1_ * u;
  const Vec3 n2 = a21_ * x1_ + a22_ * x2_ + b2_ * u;
  x1_ = n1;
  x2_ = n2;
  x3_ = wc_ * wc_ * (y_ - x1_) - 2.0 * zeta_ * wc_ * x2_;
  u_prev_ = y_;
}

}  // namespace ulel::identify
