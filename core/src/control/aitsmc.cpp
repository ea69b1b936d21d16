#include "ulel/control/aitsmc.hpp"

#include <cmath>
#include <stdexcept>

#include "ulel/model/dynamics.hpp"

namespace ulel::control {
namespace {

bool allFinite(const Vec3& v) noexcept { return v.allFinite(); }

std::string indexed(const char* field, int i) {
  return std::string("AitsmcGains.") + field + "[" + std::to_string(i) + "]";
}

}  // namespace

double signedPower(double x, double a) noexcept {
  if (x == 0.0) return 0.0;
  const double m = std::pow(std::abs(x), a);
  return x > 0.0 ? m : -m;
}

Vec3 signedPower(const Vec3& x, double a) noexcept {
  return {signedPower(x[0], a), signedPower(x[1], a), signedPower(x[2], a)};
}

Vec3 boundaryLayerDirection(const Vec3& s, double delta) noexcept {
  const double n = s.norm();
  return n > delta ? Vec3(s / n) : Vec3(s / delta);
}

double boundaryLayerAdaptationRate(const Vec3& s, double delta, double mu) noexcept {
  const double n = s.norm();
  return n > delta ? n + mu : 0.0;
}

std::optional<std::string> validate(const AitsmcGains& g) {
  if (!std::isfinite(g.gamma) || g.gamma <= 0.0 || g.gamma >= 1.0)
    return std::string("AitsmcGains.gamma must lie strictly between 0 and 1 (q/p with p > q > 0)");
  for (int i = 0; i < kJoints; ++i) {
    if (!std::isfinite(g.alpha[i]) || g.alpha[i] <= 0.0) return indexed("alpha", i) + " must be positive and finite";
    if (!std::isfinite(g.beta[i]) || g.beta[i] <= 0.0) return indexed("beta", i) + " must be positive and finite";
    if (!std::isfinite(g.lambda[i]) || g.lambda[i] <= 0.0) return indexed("lambda", i) + " must be positive and finite";
  }
  for (int i = 0; i < kAitsmcBounds; ++i) {
    if (!std::isfinite(g.gamma_adapt[i]) || g.gamma_adapt[i] < 0.0)
      return indexed("gamma_adapt", i) + " must be non-negative and finite";
    if (!std::isfinite(g.a_hat0[i]) || g.a_hat0[i] < 0.0)
      return indexed("a_hat0", i) + " must be non-negative and finite";
    if (g.a_hat0[i] > g.a_hat_max) return indexed("a_hat0", i) + " must not exceed AitsmcGains.a_hat_max";
  }
  if (!std::isfinite(g.delta) || g.delta <= 0.0) return std::string("AitsmcGains.delta must be positive and finite");
  if (!std::isfinite(g.mu) || g.mu <= 0.0) return std::string("AitsmcGains.mu must be positive and finite");
  if (!std::isfinite(g.friction_sign_width_radps) || g.friction_sign_width_radps < 0.0)
    return std::string("AitsmcGains.friction_sign_width_radps must be non-negative and finite");
  if (std::isnan(g.a_hat_max) || g.a_hat_max < 0.0) return std::string("AitsmcGains.a_hat_max must be non-negative");
  return std::nullopt;
}

AitsmcController::AitsmcController(const model::NominalModel& nominal, const AitsmcGains& gains)
    : nominal_(nominal), gains_(gains), position_exponent_(gains.gamma / (2.0 - gains.gamma)) {
  if (auto err = validate(gains)) throw std::invalid_argument(*err);
  if (!nominal.chi.allFinite()) throw std::invalid_argument("AitsmcController: NominalModel.chi must be finite");
  if (!nominal.reflected_inertia_kgm2.allFinite() || (nominal.reflected_inertia_kgm2.array() < 0.0).any())
    throw std::invalid_argument("AitsmcController: NominalModel.reflected_inertia_kgm2 must be finite and >= 0");
  reset(Vec3::Zero());
}

void AitsmcController::reset(const Vec3& /*q0_rad*/) noexcept {
  integral_.setZero();
  s_.setZero();
  a_hat_ = gains_.a_hat0;
  psi_.setZero();
  switching_gain_ = 0.0;
  last_input_valid_ = true;
}

Vec3 AitsmcController::update(const ControlInput& in) noexcept {
  const double dt = in.dt_s;
  last_input_valid_ = std::isfinite(dt) && dt > 0.0 && allFinite(in.q_rad) && allFinite(in.dq_radps) &&
                      allFinite(in.ref.q_rad) && allFinite(in.ref.dq_radps) && allFinite(in.ref.ddq_radps2);
  if (!last_input_valid_) return Vec3::Zero();

  const Vec3& q = in.q_rad;
  const Vec3& dq = in.dq_radps;
  const Vec3 e = in.ref.q_rad - q;
  const Vec3 de = in.ref.dq_radps - dq;
  const Vec3 de_pow = signedPower(de, gains_.gamma);
  const Vec3 e_pow = signedPower(e, position_exponent_);
  const Vec3 surface_rate = gains_.alpha.cwiseProduct(de_pow) + gains_.beta.cwiseProduct(e_pow);

  // (4.19), rectangle rule including the current sample.
  integral_ += dt * surface_rate;
  s_ = de + integral_;

  // psi of (4.22) with erratum 4.
  const double dq_norm = dq.norm();
  psi_ << 1.0, 1.0 + q.norm(), 1.0 + dq_norm, 1.0 + dq_norm * dq_norm, 1.0 + de_pow.norm(), 1.0 + e_pow.norm(),
      1.0 + s_.norm();
  switching_gain_ = psi_.dot(a_hat_);

  // Nominal model: M_N (+ diag Ia if modelled) and H_N = C dq + G + D.
  Mat3 M;
  Vec3 h;
  model::massAndBias(nominal_.geometry, nominal_.chi, q, dq, M, h);
  M.diagonal() += nominal_.reflected_inertia_kgm2;
  for (int i = 0; i < kJoints; ++i) {
    const double w = gains_.friction_sign_width_radps;
    const double sgn = w > 0.0 ? std::tanh(dq[i] / w) : static_cast<double>((dq[i] > 0.0) - (dq[i] < 0.0));
    h[i] += nominal_.chi[13 + i] * sgn + nominal_.chi[16 + i] * dq[i];
  }

  // (4.24): u = M_N [ddq_d + alpha de^g + beta e^g' + lambda s + psi^T A_hat sigma_delta(s)] + H_N.
  const Vec3 v = in.ref.ddq_radps2 + surface_rate + gains_.lambda.cwiseProduct(s_) +
                 switching_gain_ * boundaryLayerDirection(s_, gains_.delta);
  const Vec3 u = M * v + h;

  // (4.25) with (4.28), explicit Euler, projected onto [0, a_hat_max].
  const double rate = boundaryLayerAdaptationRate(s_, gains_.delta, gains_.mu);
  if (rate > 0.0) {
    a_hat_ += (dt * rate) * gains_.gamma_adapt.cwiseProduct(psi_);
    a_hat_ = a_hat_.cwiseMin(gains_.a_hat_max);
  }
  return u;
}

}  // namespace ulel::control
