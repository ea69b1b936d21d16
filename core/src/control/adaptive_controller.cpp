#include "ulel/control/adaptive_controller.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ulel/model/dynamics.hpp"

namespace ulel::control {
namespace {
void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("AdaptiveControllerConfig.") + field + " " + what);
}
}  // namespace

AdaptiveControllerConfig thesisE1AdaptiveConfig(const model::NominalModel& model, double gamma) {
  AdaptiveControllerConfig c;
  c.model = model;
  c.gamma = gamma;
  return c;  // the defaults are the E1 gains
}

AdaptiveController::AdaptiveController(const AdaptiveControllerConfig& c)
    : config_(c), estimator_(c.estimator, c.chi0), filtered_(c.filter_cutoff_hz, c.model.reflected_inertia_kgm2) {
  require(std::isfinite(c.lambda_per_s) && c.lambda_per_s > 0.0, "lambda_per_s", "must be positive and finite");
  require(c.kv_Nmsprad.allFinite() && (c.kv_Nmsprad.array() > 0.0).all(), "kv_Nmsprad", "must be positive and finite");
  require(std::isfinite(c.ka) && c.ka > 0.0, "ka", "must be positive and finite");
  require(std::isfinite(c.gamma) && c.gamma >= 0.0, "gamma", "must be finite and >= 0");
  require(c.chi0.allFinite(), "chi0", "must be finite");
  require(c.model.reflected_inertia_kgm2.allFinite() && (c.model.reflected_inertia_kgm2.array() >= 0.0).all(),
          "model.reflected_inertia_kgm2", "must be finite and >= 0");
  for (int i = 0; i < kParams; ++i) mask_[i] = c.active[static_cast<size_t>(i)] ? 1.0 : 0.0;
  reset(Vec3::Zero());
}

void AdaptiveController::reset(const Vec3& q0) noexcept {
  chi_a_ = config_.chi0;
  estimator_.reset(config_.chi0);
  filtered_.reset(q0, Vec3::Zero());
  tau_prev_.setZero();
  first_ = true;
}

const char* AdaptiveController::name() const noexcept { return config_.gamma > 0.0 ? "adaptive" : "adaptive-noest"; }

Vec3 AdaptiveController::update(const ControlInput& in) noexcept {
  const double dt = in.dt_s > 0.0 ? in.dt_s : 1e-3;
  const auto& geo = config_.model.geometry;
  const Vec3& Ia = config_.model.reflected_inertia_kgm2;
  const double lambda = config_.lambda_per_s;

  const Vec3 e = in.q_rad - in.ref.q_rad;
  const Vec3 de = in.dq_radps - in.ref.dq_radps;
  const Vec3 s = de + lambda * e;
  const Vec3 dq_r = in.ref.dq_radps - lambda * e;
  const Vec3 ddq_r = in.ref.ddq_radps2 - lambda * de;
  const Regressor Wr = model::slotineLiRegressor(geo, in.q_rad, in.dq_radps, dq_r, ddq_r);

  Vec3 tau = Wr * chi_a_ + Ia.cwiseProduct(ddq_r) - config_.kv_Nmsprad.cwiseProduct(s);
  if (!tau.allFinite()) tau.setZero();

  if (config_.gamma > 0.0) {
    // Estimator loop (3.11) on filtered signals; tau is the previous command.
    if (first_) {
      filtered_.reset(in.q_rad, Vec3::Zero());
      first_ = false;
    } else {
      filtered_.update(geo, in.q_rad, in.dq_radps, tau_prev_, dt);
      estimator_.update(filtered_.regressor(), filtered_.torque(), dt);
    }
  }
  // Adaptation law (3.11), explicit Euler.
  const Chi dchi = -config_.ka * (Wr.transpose() * s) + config_.ka * config_.gamma * (estimator_.chi() - chi_a_);
  if (dchi.allFinite()) chi_a_ += dt * dchi.cwiseProduct(mask_);
  tau_prev_ = tau;
  return tau;
}

}  // namespace ulel::control
