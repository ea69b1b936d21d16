#include "ulel/identify/online_estimator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ulel::identify {

ParameterMask allParameters() noexcept {
  ParameterMask m{};
  m.fill(true);
  return m;
}

ParameterMask sixteenParameters() noexcept {
  ParameterMask m = allParameters();
  m[8] = m[9] = m[12] = false;  // XZ3, YZ3, MY3
  return m;
}

namespace {
void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("OnlineEstimatorConfig.") + field + " " + what);
}
}  // namespace

OnlineEstimator::OnlineEstimator(const OnlineEstimatorConfig& c, const Chi& chi0) : config_(c) {
  require(std::isfinite(c.alpha_per_s) && c.alpha_per_s > 0.0, "alpha_per_s", "must be positive and finite");
  require(std::isfinite(c.k0) && c.k0 > 0.0, "k0", "must be positive and finite");
  require(std::isfinite(c.k_max) && c.k_max >= c.k0, "k_max", "must be finite and >= k0");
  require(std::isfinite(c.p_trace_max) && c.p_trace_max > static_cast<double>(kParams) / c.k0, "p_trace_max",
          "must be finite and exceed trace(K(0)^{-1}) = 19 / k0");
  require(chi0.allFinite(), "chi0", "must be finite");
  for (int i = 0; i < kParams; ++i) mask_[i] = c.active[static_cast<size_t>(i)] ? 1.0 : 0.0;
  p_floor_ = 1.0 / c.k_max;
  reset(chi0);
}

void OnlineEstimator::reset(const Chi& chi0) noexcept {
  chi_ = chi0;
  P_ = ChiMatrix::Identity() / config_.k0;
  gamma_tilde_.setZero();
  residual_.setZero();
}

ChiMatrix OnlineEstimator::gain() const noexcept {
  Eigen::LDLT<ChiMatrix> ldlt(P_);
  return ldlt.solve(ChiMatrix::Identity());
}

void OnlineEstimator::update(const Regressor& W, const Vec3& tau, double dt) noexcept {
  if (!(dt > 0.0) || !W.allFinite() || !tau.allFinite()) return;  // keep the last good state
  const double a = config_.alpha_per_s;
  const Regressor We = W * mask_.asDiagonal();  // frozen columns carry no information
  const ChiMatrix WtW = We.transpose() * We;

  // Information matrix: exact step of dP/dt = 2 W^T W - alpha (P - P_f).
  const double decay = std::exp(-a * dt);
  P_ = decay * P_ + (1.0 - decay) * (2.0 / a) * WtW;
  P_.diagonal().array() += (1.0 - decay) * p_floor_;
  const double floor_trace = p_floor_ * kParams;
  const double tr = P_.trace();
  if (tr > config_.p_trace_max) {  // bounded information: scale P - P_f, keeps P >= P_f
    const double s = (config_.p_trace_max - floor_trace) / (tr - floor_trace);
    P_ *= s;
    P_.diagonal().array() += (1.0 - s) * p_floor_;
  }
  P_ = 0.5 * (P_ + P_.transpose()).eval();

  // Parameters: backward-Euler step (P + dt W^T W) dchi = dt W^T (Gamma~ + tau - W chi).
  const Vec3 drive = gamma_tilde_ + tau - W * chi_;
  ldlt_.compute(P_ + dt * WtW);
  const Chi rhs = dt * (We.transpose() * drive);
  const Chi dchi = ldlt_.solve(rhs);
  if (dchi.allFinite()) chi_ += dchi.cwiseProduct(mask_);

  residual_ = tau - W * chi_;
  if (config_.integral_term) {
    const double half = std::exp(-0.5 * a * dt);
    gamma_tilde_ = half * gamma_tilde_ + (1.0 - half) * (2.0 / a) * residual_;
  }
}

}  // namespace ulel::identify
