#pragma once
// Adaptive controller of thesis ch. 3 (eqs. 3.10-3.12) with the on-line
// estimator loop of eq. 3.11:
//   e = q - q_d (ch. 3 convention, erratum 5),  s = de + lambda e,
//   dq_r = dq_d - lambda e,  ddq_r = ddq_d - lambda de,
//   tau        = W_r chi_a - K_v s                     (+ diag(Ia) ddq_r, see below)
//   dchi_a/dt  = -K_a W_r^T s + K_a gamma (chi_i - chi_a)
//   dchi_i/dt  = K_i W^T (tau - W chi_i),   dK_i/dt = -2 K_i W^T W K_i + alpha K_i
// W_r = model::slotineLiRegressor(q, dq, dq_r, ddq_r), W = model::regressor.
// gamma = 0 is the conventional (Slotine-Li) adaptive controller ("adaptive-noest");
// the estimator loop is then skipped since it cannot influence tau.
//
// Choices (documented):
//  * W needs ddq, which is not measured: the estimator sees identify::FilteredRegressor
//    output, W(q_f, dq_f, ddq_f) and tau_f through the same third-order SVF
//    (filter_cutoff_hz), Coulomb columns from the input velocity; tau is the
//    controller's own previous command.
//  * Erratum 6: by default 16 parameters adapt (K_a = 0.5 I16, K_i(0) = 20 I16 of
//    §3.5.2); XZ3, YZ3, MY3 stay at their initial value (0 in chi_nom).
//  * The reflected motor inertia Ia (not in chi, model card) is a known
//    catalogue value: if the nominal model carries it, tau adds diag(Ia) ddq_r
//    and the estimator is given tau_f - diag(Ia) ddq_f.
//  * K_i's discretization and anti-windup are those of identify::OnlineEstimator
//    (information form, K_i <= k_max I); chi_a uses an explicit Euler step.
// update() is RT-safe: fixed-size 19x19 Eigen, no heap, no exceptions.
#include "ulel/control/controller.hpp"
#include "ulel/identify/filtered_regressor.hpp"
#include "ulel/identify/online_estimator.hpp"
#include "ulel/model/nominal_model.hpp"

namespace ulel::control {

struct AdaptiveControllerConfig {
  model::NominalModel model{};             ///< geometry and Ia; model.chi is not used (see chi0)
  Chi chi0 = Chi::Zero();                  ///< chi_a(0) = chi_i(0); thesis: no prior knowledge (0)
  double lambda_per_s = 10.0;              ///< lambda > 0
  Vec3 kv_Nmsprad = Vec3::Constant(10.0);  ///< K_v diagonal, > 0
  double ka = 0.5;                         ///< K_a = ka I over the active parameters, > 0
  double gamma = 20.0;                     ///< coupling to the estimator, >= 0 (0: conventional)
  identify::OnlineEstimatorConfig estimator{2.0, 20.0, 20.0, 1.0e7, false, identify::sixteenParameters()};
  double filter_cutoff_hz = 8.0;  ///< SVF for W's ddq and for tau
  /// The 19 or 16 adapted parameters (applies to chi_a; the estimator has its own mask).
  identify::ParameterMask active = identify::sixteenParameters();
};

/// E1 gains (§3.5.2): K_a = 0.5 I, K_i(0) = 20 I, K_v = 10 I, lambda = 10, alpha = 2, gamma = 20.
[[nodiscard]] AdaptiveControllerConfig thesisE1AdaptiveConfig(const model::NominalModel& model, double gamma = 20.0);

class AdaptiveController final : public Controller {
 public:
  /// Throws std::invalid_argument naming the offending field.
  explicit AdaptiveController(const AdaptiveControllerConfig& config);

  void reset(const Vec3& q0_rad) noexcept override;
  /// RT-safe.
  [[nodiscard]] Vec3 update(const ControlInput& in) noexcept override;
  /// "adaptive" (gamma > 0) or "adaptive-noest" (gamma = 0).
  [[nodiscard]] const char* name() const noexcept override;

  [[nodiscard]] const Chi& adaptationEstimate() const noexcept { return chi_a_; }
  [[nodiscard]] const Chi& identificationEstimate() const noexcept { return estimator_.chi(); }
  [[nodiscard]] const identify::OnlineEstimator& estimator() const noexcept { return estimator_; }
  [[nodiscard]] const AdaptiveControllerConfig& config() const noexcept { return config_; }

 private:
  AdaptiveControllerConfig config_;
  Chi mask_ = Chi::Ones();
  Chi chi_a_ = Chi::Zero();
  identify::OnlineEstimator estimator_;
  identify::FilteredRegressor filtered_;
  Vec3 tau_prev_ = Vec3::Zero();
  bool first_ = true;
};

}  // namespace ulel::control
