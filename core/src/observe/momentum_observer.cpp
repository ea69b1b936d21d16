#include "ulel/observe/momentum_observer.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ulel/model/dynamics.hpp"
#include "ulel/observe/observer_friction.hpp"

namespace ulel::observe {

MomentumObserver::MomentumObserver(const model::NominalModel& model, const MomentumObserverConfig& config)
    : model_(model), config_(config) {
  for (int i = 0; i < kJoints; ++i) {
    if (!(config.gain_per_s[i] > 0.0) || !std::isfinite(config.gain_per_s[i])) {
      throw std::invalid_argument("MomentumObserverConfig.gain_per_s[" + std::to_string(i) +
                                  "] must be positive and finite");
    }
  }
  if (!(config.friction_width_radps >= 0.0) || !std::isfinite(config.friction_width_radps)) {
    throw std::invalid_argument("MomentumObserverConfig.friction_width_radps must be non-negative and finite");
  }
  reset(Vec3::Zero(), Vec3::Zero());
}

void MomentumObserver::momentumAndBeta(const Vec3& q, const Vec3& dq, Vec3& p, Vec3& beta) const noexcept {
  Mat3 M = model::inertiaMatrix(model_.geometry, model_.chi, q);
  M.diagonal() += model_.reflected_inertia_kgm2;
  const Mat3 C = model::coriolisMatrix(model_.geometry, model_.chi, q, dq);
  p = M * dq;
  beta = C.transpose() * dq - model::gravityVector(model_.geometry, model_.chi, q) -
         observerFriction(model_.chi, dq, config_.friction_width_radps);
}

void MomentumObserver::reset(const Vec3& q0_rad, const Vec3& dq0_radps) noexcept {
  momentumAndBeta(q0_rad, dq0_radps, p0_, beta_prev_);
  integral_.setZero();
  est_.q_rad = q0_rad;
  est_.dq_radps = dq0_radps;
  est_.tau_h_Nm.setZero();
}

const ObserverEstimate& MomentumObserver::update(const ObserverInput& in) noexcept {
  const double h = in.dt_s;
  if (!(h > 0.0)) return est_;
  Vec3 p, beta;
  momentumAndBeta(in.q_rad, in.dq_radps, p, beta);
  integral_ += h * (in.tau_cmd_Nm + 0.5 * (beta + beta_prev_) + est_.tau_h_Nm);
  beta_prev_ = beta;
  est_.tau_h_Nm = config_.gain_per_s.cwiseProduct(p - integral_ - p0_);
  est_.q_rad = in.q_rad;
  est_.dq_radps = in.dq_radps;
  return est_;
}

}  // namespace ulel::observe
