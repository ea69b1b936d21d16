#include "ulel/observe/sliding_mode_observer.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ulel/model/dynamics.hpp"
#include "ulel/observe/observer_friction.hpp"

namespace ulel::observe {
namespace {

inline double signum(double x) noexcept { return static_cast<double>((x > 0.0) - (x < 0.0)); }

/// Signed power |x|^p sign(x) (model card erratum 3).
inline double spow(double x, double p) noexcept { return signum(x) * std::pow(std::abs(x), p); }

/// Positive root s of s³ + b s² + c s + d = rhs for b, c, d >= 0 and rhs > d
/// (monotone convex cubic on s >= 0). Newton from the upper bound rhs^{1/3}
/// converges monotonically from above. Bounded iteration count: RT-safe.
double cubicRoot(double b, double c, double d, double rhs) noexcept {
  double s = std::cbrt(rhs);
  for (int it = 0; it < 60; ++it) {
    const double f = ((s + b) * s + c) * s + d - rhs;
    const double df = (3.0 * s + 2.0 * b) * s + c;
    const double step = f / df;
    s -= step;
    if (s <= 0.0) s = 0.0;
    if (std::abs(step) <= 1e-15 * (s + 1e-300)) break;
  }
  return s;
}

void requirePositive(double v, const char* field) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(std::string("SlidingModeObserverConfig.") + field + " must be positive and finite");
  }
}

}  // namespace

SlidingModeObserver::SlidingModeObserver(const model::NominalModel& model, const SlidingModeObserverConfig& config)
    : model_(model), config_(config) {
  for (int i = 0; i < kJoints; ++i) {
    requirePositive(config.xi_bar[i], ("xi_bar[" + std::to_string(i) + "]").c_str());
  }
  requirePositive(config.k1_factor, "k1_factor");
  requirePositive(config.k2_factor, "k2_factor");
  requirePositive(config.k3_factor, "k3_factor");
  for (int i = 0; i < kJoints; ++i) {
    if (!(config.boundary_layer_rad[i] >= 0.0) || !std::isfinite(config.boundary_layer_rad[i])) {
      throw std::invalid_argument("SlidingModeObserverConfig.boundary_layer_rad[" + std::to_string(i) +
                                  "] must be non-negative and finite");
    }
  }
  if (!(config.friction_width_radps >= 0.0) || !std::isfinite(config.friction_width_radps)) {
    throw std::invalid_argument("SlidingModeObserverConfig.friction_width_radps must be non-negative and finite");
  }
  if (config.euler_substeps < 1) {
    throw std::invalid_argument("SlidingModeObserverConfig.euler_substeps must be >= 1");
  }
  for (int i = 0; i < kJoints; ++i) {
    k1_[i] = config.k1_factor * std::cbrt(config.xi_bar[i]);
    k2_[i] = config.k2_factor * std::sqrt(config.xi_bar[i]);
    k3_[i] = config.k3_factor * config.xi_bar[i];
  }
  reset(Vec3::Zero(), Vec3::Zero());
}

void SlidingModeObserver::reset(const Vec3& q0_rad, const Vec3& dq0_radps) noexcept {
  est_.q_rad = q0_rad;
  est_.dq_radps = dq0_radps;
  est_.tau_h_Nm.setZero();
  q_prev_meas_ = q0_rad;
  dq_prev_meas_ = dq0_radps;
}

void SlidingModeObserver::modelAcceleration(const Vec3& q, const Vec3& u, Mat3& M, Vec3& a) const noexcept {
  const Vec3& v = config_.model_velocity == SmoModelVelocity::Measured ? dq_prev_meas_ : est_.dq_radps;
  Vec3 bias;
  model::massAndBias(model_.geometry, model_.chi, q, v, M, bias);
  M.diagonal() += model_.reflected_inertia_kgm2;
  a = model::solveSpd3(M, u + est_.tau_h_Nm - bias - observerFriction(model_.chi, v, config_.friction_width_radps));
}

void SlidingModeObserver::stepExplicit(double h, const Vec3& u) noexcept {
  Mat3 M;
  Vec3 a;
  modelAcceleration(q_prev_meas_, u, M, a);
  Vec3 z1, z2, z3;
  for (int i = 0; i < kJoints; ++i) {
    const double e = q_prev_meas_[i] - est_.q_rad[i];
    const double d = config_.boundary_layer_rad[i];
    if (d > 0.0 && std::abs(e) < d) {
      // Linear inside the boundary layer, continuous with the laws outside it.
      const double x = e / d;
      z1[i] = k1_[i] * std::cbrt(d * d) * x;
      z2[i] = k2_[i] * std::sqrt(k1_[i]) * std::cbrt(d) * x;
      z3[i] = k3_[i] * x;
    } else {
      z1[i] = k1_[i] * spow(e, 2.0 / 3.0);
      z2[i] = k2_[i] * spow(z1[i], 0.5);
      z3[i] = k3_[i] * signum(z2[i]);
    }
  }
  est_.q_rad += h * (est_.dq_radps + z1);
  est_.dq_radps += h * (a + z2);
  est_.tau_h_Nm += h * (M * z3);
}

void SlidingModeObserver::stepImplicit(double h, const Vec3& q_meas, const Vec3& u) noexcept {
  Mat3 M;
  Vec3 a;
  modelAcceleration(q_prev_meas_, u, M, a);
  const Vec3 p1 = est_.q_rad + h * est_.dq_radps + (0.5 * h * h) * a;
  const Vec3 p2 = est_.dq_radps + h * a;
  Vec3 e_new, z2, z3;
  for (int i = 0; i < kJoints; ++i) {
    const double r = q_meas[i] - p1[i];
    const double l1 = k1_[i];
    const double l2 = k2_[i] * std::sqrt(k1_[i]);
    const double l3 = k3_[i];
    const double dead = h * h * h * l3;
    const double d = config_.boundary_layer_rad[i];
    const double cd = std::cbrt(d);
    const double r_layer = d + h * l1 * cd * cd + h * h * l2 * cd + dead;  // r at |e+| = d
    if (d > 0.0 && std::abs(r) <= r_layer) {
      // Inside the boundary layer the corrections are linear in e+: one division.
      const double gain = 1.0 + h * l1 / cd + h * h * l2 / (cd * cd) + dead / d;
      e_new[i] = r / gain;
      z2[i] = l2 * cd * (e_new[i] / d);
      z3[i] = l3 * (e_new[i] / d);
    } else if (std::abs(r) <= dead) {
      // e+ = 0; the set-valued Sign(0) takes the value that absorbs r exactly.
      e_new[i] = 0.0;
      z2[i] = 0.0;
      z3[i] = l3 * (r / dead);
    } else {
      const double s = cubicRoot(h * l1, h * h * l2, dead, std::abs(r));
      const double sg = signum(r);
      e_new[i] = sg * s * s * s;
      z2[i] = l2 * sg * s;
      z3[i] = l3 * sg;
    }
  }
  est_.q_rad = q_meas - e_new;
  est_.dq_radps = p2 + h * z2 + (h * h) * z3;
  est_.tau_h_Nm += h * (M * z3);
}

const ObserverEstimate& SlidingModeObserver::update(const ObserverInput& in) noexcept {
  if (!(in.dt_s > 0.0)) return est_;
  if (config_.discretization == SmoDiscretization::ImplicitTaylor) {
    stepImplicit(in.dt_s, in.q_rad, in.tau_cmd_Nm);
  } else {
    const double h = in.dt_s / static_cast<double>(config_.euler_substeps);
    for (int k = 0; k < config_.euler_substeps; ++k) stepExplicit(h, in.tau_cmd_Nm);
  }
  q_prev_meas_ = in.q_rad;
  dq_prev_meas_ = in.dq_radps;
  return est_;
}

}  // namespace ulel::observe
