#pragma once
// Adaptive integral terminal sliding mode controller (AITSMC), thesis ch. 4.
//
// Convention of ch. 4 (model card erratum 5): e = q_d - q, de = dq_d - dq.
//   sliding surface (4.19): s = de + integral(alpha de^g + beta e^(g/(2-g))) dt,
//     g = q/p = 7/9, g/(2-g) = q/(2p-q) = 7/11 (erratum 2); x^a is the signed
//     power |x|^a sign(x), element-wise (erratum 3).
//   control law (4.24) with the boundary layer (4.27):
//     u = M_N [ddq_d + alpha de^g + beta e^(g/(2-g)) + lambda s + (psi^T A_hat) sigma_delta(s)] + H_N
//     which is phi^{-1}[... - f ...] with phi^{-1} = M_N, f = -M_N^{-1} H_N written
//     without forming M_N^{-1}; H_N = C_N dq + G_N + D_N(dq) from the nominal model.
//   adaptation (4.25) with (4.28): dA_hat/dt = Gamma psi chi_delta(s),
//     psi = [1, 1+|q|, 1+|dq|, 1+|dq|^2, 1+|de^g|, 1+|e^(g/(2-g))|, 1+|s|] (erratum 4).
//
// Discretization at the period dt of each update (explicit, causal):
//   I_k     = I_{k-1} + dt (alpha de_k^g + beta e_k^(g/(2-g)))   (rectangle rule, includes sample k)
//   s_k     = de_k + I_k
//   u_k     = law above with A_hat_k
//   A_hat_{k+1} = A_hat_k + dt Gamma psi_k chi_delta(s_k)        (explicit Euler)
// so s_k is the surface of (4.19) up to the rectangle-rule error, and A_hat is
// exactly constant at every cycle with |s_k| <= delta.
#include <limits>
#include <optional>
#include <string>

#include "ulel/control/controller.hpp"
#include "ulel/model/nominal_model.hpp"
#include "ulel/types.hpp"

namespace ulel::control {

inline constexpr int kAitsmcBounds = 7;  ///< length of psi and A_hat (4.22)
using AitsmcVec = Eigen::Matrix<double, kAitsmcBounds, 1>;

/// Signed fractional power |x|^a sign(x) (erratum 3); 0 at x = 0, never NaN for finite x. RT-safe.
[[nodiscard]] double signedPower(double x, double a) noexcept;
/// Element-wise signedPower. RT-safe.
[[nodiscard]] Vec3 signedPower(const Vec3& x, double a) noexcept;
/// sigma_delta(s) of (4.27): s/|s| if |s| > delta, s/delta otherwise. RT-safe.
[[nodiscard]] Vec3 boundaryLayerDirection(const Vec3& s, double delta) noexcept;
/// chi_delta(s) of (4.28): |s| + mu if |s| > delta, 0 otherwise. RT-safe.
[[nodiscard]] double boundaryLayerAdaptationRate(const Vec3& s, double delta, double mu) noexcept;

/// Gains of §4.5.1 with the model card's errata as defaults. All matrices are diagonal
/// and stored as their diagonals.
struct AitsmcGains {
  /// gamma = q/p of (4.19), 0 < gamma < 1; the position exponent is gamma/(2-gamma) = q/(2p-q)
  /// (Lemma 4.1). Default 7/9 (erratum 2), giving 7/11.
  double gamma = 7.0 / 9.0;
  Vec3 alpha = Vec3::Constant(3.0);                    ///< alpha = 3 I (1/s^(2-gamma) scale), > 0
  Vec3 beta = Vec3::Constant(1.0);                     ///< beta = I, > 0
  Vec3 lambda = Vec3(100.0, 300.0, 3000.0);            ///< lambda = 10^3 diag(0.1, 0.3, 3) (1/s), > 0
  AitsmcVec gamma_adapt = AitsmcVec::Constant(100.0);  ///< Gamma = 10^2 I, >= 0
  AitsmcVec a_hat0 = AitsmcVec::Zero();                ///< A_hat(0) = 0, >= 0
  double delta = 0.2;                                  ///< boundary-layer width of (4.27), (4.28), > 0
  double mu = 0.1;                                     ///< mu of (4.28), > 0
  /// Coulomb part of D_N in H_N: 0 uses the exact sign(dq) of eq. 2.20; > 0 uses the
  /// smooth Fc tanh(dq / width) (rad/s), which does not flip on velocity noise.
  double friction_sign_width_radps = 0.01;
  /// Upper bound on each A_hat_i (projection after each adaptation step). Infinity
  /// (default, the thesis's law) leaves A_hat unbounded; a finite value guards against
  /// drift when noise keeps |s| outside the boundary layer.
  double a_hat_max = std::numeric_limits<double>::infinity();

  /// Gains with the wrist gain retuned for a nominal model that includes the reflected
  /// inertia: lambda_3 = 300 so that lambda_3 h M_N,33/M_33 ~ 0.3 << 2 at h = 1 ms.
  static AitsmcGains withReflectedInertiaModel() {
    AitsmcGains g;
    g.lambda = Vec3(100.0, 300.0, 300.0);
    return g;
  }
};

/// nullopt if usable, otherwise a message naming the field (e.g. "AitsmcGains.lambda[2] must be positive").
[[nodiscard]] std::optional<std::string> validate(const AitsmcGains& gains);

class AitsmcController final : public Controller {
 public:
  /// Throws std::invalid_argument (message names the field) for invalid gains or a
  /// nominal model with non-finite entries.
  explicit AitsmcController(const model::NominalModel& nominal, const AitsmcGains& gains = AitsmcGains{});

  /// Clears the surface integral, sets A_hat = a_hat0. Not RT.
  void reset(const Vec3& q0_rad) noexcept override;
  /// One control period: (4.19), (4.24), (4.25) with (4.27)/(4.28). RT-safe: no heap,
  /// lock, I/O or exception. Non-finite input or dt <= 0: returns zero torque and
  /// leaves the internal state untouched (state_ok() then reports false).
  [[nodiscard]] Vec3 update(const ControlInput& in) noexcept override;
  [[nodiscard]] const char* name() const noexcept override { return "aitsmc"; }

  // Telemetry of the last update (RT-safe accessors).
  [[nodiscard]] const AitsmcVec& adaptiveBounds() const noexcept { return a_hat_; }  ///< A_hat for the next cycle
  [[nodiscard]] const AitsmcVec& psi() const noexcept { return psi_; }               ///< psi of the last cycle
  [[nodiscard]] const Vec3& surface() const noexcept { return s_; }                  ///< s of the last cycle
  [[nodiscard]] const Vec3& surfaceIntegral() const noexcept { return integral_; }   ///< I of the last cycle
  [[nodiscard]] double switchingGain() const noexcept { return switching_gain_; }    ///< psi^T A_hat used
  [[nodiscard]] bool lastInputValid() const noexcept { return last_input_valid_; }
  [[nodiscard]] const AitsmcGains& gains() const noexcept { return gains_; }
  [[nodiscard]] const model::NominalModel& nominalModel() const noexcept { return nominal_; }

 private:
  model::NominalModel nominal_;
  AitsmcGains gains_;
  double position_exponent_;  ///< gamma / (2 - gamma)
  Vec3 integral_ = Vec3::Zero();
  Vec3 s_ = Vec3::Zero();
  AitsmcVec a_hat_ = AitsmcVec::Zero();
  AitsmcVec psi_ = AitsmcVec::Zero();
  double switching_gain_ = 0.0;
  bool last_input_valid_ = true;
};

}  // namespace ulel::control
