#pragma once
// Filtered regressor for identification without the acceleration: W_f and tau_f
// such that tau_f ~= W_f chi, both through the same identify::StateVariableFilter.
//  * Rigid-body columns: W(q_f, dq_f, ddq_f) from the SVF of the measured position.
//  * Coulomb columns: the SVF of sign(v), v a low-lag velocity estimate, instead of
//    sign(dq_f). Friction is linear in chi, so filtering its regressor column is
//    exact, whereas sign(dq_f) of the filtered velocity switches later and sharper
//    than the filtered friction torque and biases Fc (and Fv).
//  * tau_f: the SVF of the applied torque, minus the known reflected rotor inertia
//    diag(Ia) ddq_f (Ia is not part of chi).
// update() is RT-safe (fixed-size, no heap, no exceptions).
#include "ulel/identify/state_variable_filter.hpp"
#include "ulel/model/geometry.hpp"
#include "ulel/types.hpp"

namespace ulel::identify {

class FilteredRegressor {
 public:
  /// Throws std::invalid_argument (from StateVariableFilter) for a bad cutoff.
  explicit FilteredRegressor(double cutoff_hz = 4.0, const Vec3& reflected_inertia_kgm2 = Vec3::Zero());

  /// At rest at q0 with torque tau0. RT-safe.
  void reset(const Vec3& q0_rad, const Vec3& tau0_Nm) noexcept;
  /// One period: measured position, low-lag velocity estimate (for the Coulomb
  /// columns) and the torque applied over the period. RT-safe.
  void update(const model::Geometry& geo, const Vec3& q_rad, const Vec3& v_radps, const Vec3& tau_Nm,
              double dt_s) noexcept;

  [[nodiscard]] const Regressor& regressor() const noexcept { return W_; }
  /// tau_f - diag(Ia) ddq_f.
  [[nodiscard]] const Vec3& torque() const noexcept { return tau_; }
  [[nodiscard]] const StateVariableFilter& position() const noexcept { return fq_; }

 private:
  StateVariableFilter fq_, ft_, fs_;
  Vec3 Ia_;
  Regressor W_ = Regressor::Zero();
  Vec3 tau_ = Vec3::Zero();
};

}  // namespace ulel::identify
