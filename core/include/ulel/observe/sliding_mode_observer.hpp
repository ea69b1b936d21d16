#pragma once
// Third-order sliding mode observer of thesis ch. 5 (eqs. 5.6-5.8, gains 5.16),
// read as in erratum 8 of the model card: v1 = x2^ + z1 and v2 the right-hand
// side of the second equation, so that per joint
//   z1 = K1 |e|^{2/3} sign(e),  e = q - q^
//   z2 = K2 |z1|^{1/2} sign(z1) = K2 K1^{1/2} |e|^{1/3} sign(e)
//   z3 = K3 sign(z2)            = K3 sign(e)
//   dq^/dt   = dq^ + z1
//   ddq^/dt  = M^{-1}(q) (tau_cmd + tau_h^ - C(q, dq^) dq^ - G(q) - D(dq^)) + z2
//   dtau_h^/dt = M(q) z3
// i.e. Levant's recursive robust exact differentiator of order 2 driven by the
// nominal model; in the coordinate x3^ = f + g tau_h^ the three channels of
// each joint decouple. Gains: K1 = 3 xi^{1/3}, K2 = 1.5 xi^{1/2}, K3 = 1.1 xi.
//
// Discretization (why the default is ImplicitTaylor)
// ---------------------------------------------------
// ExplicitEuler is the literal forward Euler of (5.6) with the measurement of
// the state's own sample (optionally with substeps, measurement held). The
// sign term moves tau_h^ by h M_ii K3 every step, whatever the error: 0.48 N·m
// per step at the shoulder with Ia (M11 ~ 4.4 kg·m², K3 = 110) -- a limit cycle
// of the order of 15 % of the 3 N·m external torque, plus O(h) biases of the
// Euler recursion on the derivative channels.
//
// ImplicitTaylor (default) follows the implicit discretization of set-valued
// differentiators (Acary & Brogliato; Mojallizadeh, Brogliato & Polyakov; the
// implicit homogeneous differentiator of Carvajal-Rubio et al.): the model part
// is predicted explicitly with its Taylor terms,
//   p1 = q^ + h dq^ + h²/2 a,  p2 = dq^ + h a,  a = f(q_k-1, dq^, u) + g tau_h^,
// and the corrections are evaluated at the NEW output error e+ = q_k - q^+ by
// implicit Euler of the correction chain:
//   r = q_k - p1 = e+ + h K1 |e+|^{2/3}s + h² K2 K1^{1/2} |e+|^{1/3}s + h³ K3 Sign(e+).
// The right-hand side is maximal monotone in e+, so r has exactly one
// pre-image: |r| <= h³K3 gives e+ = 0 and the selection Sign = r/(h³K3) in
// [-1, 1] (no chattering once the error is inside that band), otherwise
// e+ = sign(r) s³ with s > 0 the root of s³ + h K1 s² + h² K2 K1^{1/2} s + h³ K3 = |r|
// (monotone convex cubic; Newton from the upper bound |r|^{1/3}). Then
//   q^+ = q_k - e+,  dq^+ = p2 + h z2 + h² z3,  tau_h^+ = tau_h^ + h M z3.
// The Taylor prediction makes the scheme exact (no correction at all) for a
// model that is exact over the step, which removes the O(h) biases too.
// Measured on E3 (experiments/thesis_e3.hpp: sim::Plant, noise-free, 1 ms,
// window 6-30 s; tests ObserverSmoDiscretization.*, SlowObserverE3.*):
//                     RMS tau error (N·m)        RMS per-step change of tau_h^ (N·m)
//   ExplicitEuler     0.424  0.080  0.0030       0.605   0.118   3.6e-3
//   ImplicitTaylor    0.0027 0.0022 0.0004       2.1e-3  1.4e-3  8.4e-5
// (the true torque itself changes by 2.1e-3 / 1.4e-3 N·m per step RMS: the
// implicit estimate moves no more than the signal). With 40 dB position noise
// both schemes chatter alike (the noise keeps |r| far above h³K3) and their
// errors are equal (~1.7 / 0.6 N·m): noise, not discretization, then limits.
// ExplicitEuler with 8 substeps halves the chattering but keeps the bias.
//
// Measurement noise (options, both off by default = the thesis observer)
// ---------------------------------------------------------------------
// The differentiator's error under position noise eps grows like
// xi^{2/3} eps^{1/3} in x3, times M in torque; with E3's 40 dB noise (3.5e-4 /
// 7.3e-3 rad at shoulder / elbow) the thesis observer's torque error is
// 1.7 / 0.6 N·m RMS. Two remedies, measured on E3 at 40 dB (xi = 100):
// - boundary_layer_rad ~ 3 sigma: linear corrections for |e| below it
//   (continuous with (5.7) outside; implicit: one division inside). Shoulder
//   1.73 -> 0.42 N·m. Costs exactness noise-free (finite linear bandwidth).
// - model_velocity = Measured: f evaluated at the measured velocity, so the
//   friction model (Fv dq, steep tanh) no longer sees the noisy dq^. Together
//   with the layer: 0.43 / 0.21 N·m (14 % / 11 %).
#include "ulel/model/nominal_model.hpp"
#include "ulel/observe/observer.hpp"

namespace ulel::observe {

enum class SmoDiscretization {
  ExplicitEuler,   ///< forward Euler of (5.6), `euler_substeps` substeps per period
  ImplicitTaylor,  ///< implicit set-valued correction + Taylor model prediction (default)
};

/// Which velocity the model term f(x1, ., u) is evaluated at.
enum class SmoModelVelocity {
  Estimated,  ///< dq^, as in (5.6): the observer needs positions only (default)
  Measured,   ///< the measured velocity input (when the device measures it, as in §5.6's set-up)
};

struct SlidingModeObserverConfig {
  Vec3 xi_bar = Vec3::Constant(100.0);  ///< bound on |xi(t)| (5.15) per joint, rad/s³
  double k1_factor = 3.0;               ///< K1 = k1_factor xi^{1/3}  (5.16)
  double k2_factor = 1.5;               ///< K2 = k2_factor xi^{1/2}
  double k3_factor = 1.1;               ///< K3 = k3_factor xi
  SmoDiscretization discretization = SmoDiscretization::ImplicitTaylor;
  int euler_substeps = 1;             ///< ExplicitEuler only; >= 1
  double friction_width_radps = 0.0;  ///< 0: exact-sign Coulomb (nominal); > 0: Fc tanh(dq / width)
  SmoModelVelocity model_velocity = SmoModelVelocity::Estimated;
  /// Per joint, rad: for |e| below it the corrections are linear, continuous with
  /// (5.7) outside (a boundary layer against measurement noise, of the order of
  /// 3 sigma of the position noise). 0: the exact set-valued laws (default).
  Vec3 boundary_layer_rad = Vec3::Zero();
};

class SlidingModeObserver final : public InteractionObserver {
 public:
  /// Throws std::invalid_argument naming the field if xi_bar, a gain factor or
  /// euler_substeps is not positive.
  SlidingModeObserver(const model::NominalModel& model, const SlidingModeObserverConfig& config = {});

  void reset(const Vec3& q0_rad, const Vec3& dq0_radps) noexcept override;
  /// One step; uses in.q_rad and in.tau_cmd_Nm (in.dq_radps only with SmoModelVelocity::Measured).
  /// RT-safe: no allocation, no exception, fixed-size Eigen only. dt_s <= 0 is ignored.
  const ObserverEstimate& update(const ObserverInput& in) noexcept override;
  [[nodiscard]] const ObserverEstimate& estimate() const noexcept override { return est_; }
  [[nodiscard]] const char* name() const noexcept override { return "smo"; }

  [[nodiscard]] const SlidingModeObserverConfig& config() const noexcept { return config_; }
  [[nodiscard]] const Vec3& gainK1() const noexcept { return k1_; }
  [[nodiscard]] const Vec3& gainK2() const noexcept { return k2_; }
  [[nodiscard]] const Vec3& gainK3() const noexcept { return k3_; }

 private:
  void stepExplicit(double h, const Vec3& u) noexcept;
  void stepImplicit(double h, const Vec3& q_meas, const Vec3& u) noexcept;
  /// Nominal M(q) (with Ia) and a = M^{-1}(u + tau_h^ - h(q, v) - D(v)), v per model_velocity.
  void modelAcceleration(const Vec3& q, const Vec3& u, Mat3& M, Vec3& a) const noexcept;

  model::NominalModel model_;
  SlidingModeObserverConfig config_;
  Vec3 k1_, k2_, k3_;
  Vec3 q_prev_meas_ = Vec3::Zero();   ///< measurement at the state's sample (model term and explicit error)
  Vec3 dq_prev_meas_ = Vec3::Zero();  ///< measured velocity at the state's sample (Measured model velocity)
  ObserverEstimate est_;
};

}  // namespace ulel::observe
