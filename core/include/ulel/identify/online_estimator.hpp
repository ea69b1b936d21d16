#pragma once
// On-line estimator of the base parameters (thesis eq. 3.3):
//   dGamma_hat/dt = W chi_hat + alpha/2 (Gamma - Gamma_hat),   Gamma = int tau dt
//   dchi_hat/dt   = K W^T (Gamma - Gamma_hat) + K W^T (tau - W chi_hat)
//   dK/dt         = -2 K W^T W K + alpha K
// With integral_term = false it is the estimator loop of the adaptive
// controller (eq. 3.11), which drops the Gamma term.
//
// Discretization (one step of dt with W, tau held):
//  * Information form. P = K^{-1} obeys dP/dt = 2 W^T W - alpha P, a linear ODE
//    that is integrated exactly: P+ = P_f + e^{-alpha dt}(P - P_f) + (1 - e^{-alpha dt}) 2 W^T W / alpha.
//    A convex mix of SPD and PSD matrices: P stays symmetric positive definite.
//  * Anti-windup (bounded forgetting). Without excitation eq. 3.3 lets K grow as
//    e^{alpha t}. Here the forgetting pulls P towards the floor P_f = I / k_max
//    instead of towards 0 (dP/dt = 2 W^T W - alpha (P - P_f)), so
//    lambda_max(K) <= k_max always; V of eq. 3.5 still decreases. If
//    trace(P) exceeds p_trace_max, P - P_f is scaled down so that it does not,
//    so lambda_min(K) >= 1 / p_trace_max. P is re-symmetrized every step.
//  * chi_hat by an implicit (backward-Euler) step, unconditionally stable for
//    any gain: (P + dt W^T W) dchi = dt W^T (Gamma_tilde + tau - W chi_hat),
//    solved by a fixed-size 19x19 LDL^T.
//  * Gamma_tilde = Gamma - Gamma_hat is propagated directly
//    (dGamma_tilde/dt = tau - W chi_hat - alpha/2 Gamma_tilde, exact in the alpha
//    part), so nothing drifts as int tau dt grows over a long session.
//  * A parameter mask freezes chosen entries at their initial value (their W
//    columns are withheld from the update; erratum 6: 16 vs 19 parameters).
//
// The caller supplies W and tau consistently; to avoid the unmeasurable
// acceleration, pass W(q_f, dq_f, ddq_f) and tau_f from StateVariableFilter.
#include <Eigen/Cholesky>
#include <array>

#include "ulel/types.hpp"

namespace ulel::identify {

/// Which of the 19 base parameters are estimated (true) or frozen (false).
using ParameterMask = std::array<bool, kParams>;
/// All 19 estimated.
[[nodiscard]] ParameterMask allParameters() noexcept;
/// The 16 of thesis §3.5.2 (K_a = 0.5 I16): XZ3, YZ3, MY3 (zero in chi_nom) frozen.
[[nodiscard]] ParameterMask sixteenParameters() noexcept;

struct OnlineEstimatorConfig {
  double alpha_per_s = 2.0;    ///< forgetting rate alpha > 0 (1/s)
  double k0 = 20.0;            ///< K(0) = k0 I, k0 > 0
  double k_max = 20.0;         ///< lambda_max(K) <= k_max (>= k0); floor of P is I / k_max
  double p_trace_max = 1.0e7;  ///< trace(P) <= p_trace_max, so lambda_min(K) >= 1 / p_trace_max
  bool integral_term = true;   ///< eq. 3.3 (true) or the loop of eq. 3.11 (false)
  ParameterMask active = allParameters();
};

class OnlineEstimator {
 public:
  /// Throws std::invalid_argument naming the offending field.
  explicit OnlineEstimator(const OnlineEstimatorConfig& config = {}, const Chi& chi0 = Chi::Zero());

  /// chi_hat = chi0, K = k0 I, Gamma_tilde = 0. RT-safe.
  void reset(const Chi& chi0) noexcept;
  /// One step with the regressor W, measured torque tau (N·m) and period dt_s. RT-safe.
  void update(const Regressor& W, const Vec3& tau_Nm, double dt_s) noexcept;

  [[nodiscard]] const Chi& chi() const noexcept { return chi_; }
  /// P = K^{-1}, the information matrix.
  [[nodiscard]] const ChiMatrix& information() const noexcept { return P_; }
  /// K = P^{-1} (solves a 19x19 LDL^T; not needed by update()). RT-safe.
  [[nodiscard]] ChiMatrix gain() const noexcept;
  /// Gamma - Gamma_hat after the last update (N·m·s).
  [[nodiscard]] const Vec3& integralError() const noexcept { return gamma_tilde_; }
  /// tau - W chi_hat of the last update, with the updated chi_hat (N·m).
  [[nodiscard]] const Vec3& torqueResidual() const noexcept { return residual_; }
  [[nodiscard]] const OnlineEstimatorConfig& config() const noexcept { return config_; }

 private:
  OnlineEstimatorConfig config_;
  Chi mask_ = Chi::Ones();  ///< 1 active, 0 frozen
  Chi chi_ = Chi::Zero();
  ChiMatrix P_ = ChiMatrix::Identity();
  Vec3 gamma_tilde_ = Vec3::Zero();
  Vec3 residual_ = Vec3::Zero();
  double p_floor_ = 0.05;
  Eigen::LDLT<ChiMatrix> ldlt_;  ///< fixed-size workspace, reused every step
};

}  // namespace ulel::identify
