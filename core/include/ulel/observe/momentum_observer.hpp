#pragma once
// De Luca's generalized-momentum observer (De Luca & Mattone 2003; Haddadin,
// De Luca & Albu-Schäffer 2017), the standard industrial residual:
//   p = M(q) dq,   r = K_O (p - ∫ (tau_cmd + C^T(q, dq) dq - G(q) - D(dq) + r) dt - p0).
// Since dM/dt = C + C^T, dp/dt = tau_cmd + tau_h + C^T dq - G - D, so
// dr/dt = K_O (tau_h - r): r is tau_h through a first-order low-pass of
// bandwidth K_O (1/s) per joint, with no model inversion and no acceleration.
// It needs the velocity: it uses the MEASURED velocity input (in.dq_radps), and
// its estimate().q_rad / dq_radps are the measurements passed through.
// Discretization: trapezoidal rule on the integral (beta = C^T dq - G - D
// averaged over the sample pair, command held, r of the previous step).
// Tuning: K_O trades lag (1/K_O s) against noise; the measured-velocity noise
// enters r as K_O M n_dq at high frequency. Default K_O = 20 1/s (50 ms).
#include "ulel/model/nominal_model.hpp"
#include "ulel/observe/observer.hpp"

namespace ulel::observe {

struct MomentumObserverConfig {
  Vec3 gain_per_s = Vec3::Constant(20.0);  ///< K_O diagonal, 1/s
  double friction_width_radps = 0.0;       ///< 0: exact-sign Coulomb (nominal); > 0: Fc tanh(dq / width)
};

class MomentumObserver final : public InteractionObserver {
 public:
  /// Throws std::invalid_argument if a gain is not positive and finite.
  MomentumObserver(const model::NominalModel& model, const MomentumObserverConfig& config = {});

  void reset(const Vec3& q0_rad, const Vec3& dq0_radps) noexcept override;
  /// RT-safe: no allocation, no exception, fixed-size Eigen only. dt_s <= 0 is ignored.
  const ObserverEstimate& update(const ObserverInput& in) noexcept override;
  [[nodiscard]] const ObserverEstimate& estimate() const noexcept override { return est_; }
  [[nodiscard]] const char* name() const noexcept override { return "momentum"; }

 private:
  /// p = M dq and beta = C^T dq - G - D at (q, dq).
  void momentumAndBeta(const Vec3& q, const Vec3& dq, Vec3& p, Vec3& beta) const noexcept;

  model::NominalModel model_;
  MomentumObserverConfig config_;
  Vec3 p0_ = Vec3::Zero();
  Vec3 integral_ = Vec3::Zero();
  Vec3 beta_prev_ = Vec3::Zero();
  ObserverEstimate est_;
};

}  // namespace ulel::observe
