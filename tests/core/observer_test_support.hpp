#pragma once
// Shared set-up for the observer tests: the exact nominal model (chi_nom + Ia,
// smooth Coulomb friction of width 0.01 rad/s on both sides) and the external
// torques the tests apply.
#include <cmath>

#include "observer_exact_sim.hpp"
#include "ulel/model/device_config.hpp"

namespace ulel::test {

inline constexpr double kFrictionWidth = 0.01;  ///< rad/s, same law in the simulation and the observers

inline model::NominalModel exactNominalModel() {
  const auto dev = model::defaultDeviceConfig();
  model::NominalModel m;
  m.geometry = dev.geometry;
  m.chi = dev.chi;
  m.reflected_inertia_kgm2 = dev.reflectedInertia();
  return m;
}

/// Thesis eq. 5.18: [3, 2, 0.1] sin(t - 5) from t = 5 s.
inline Vec3 thesisExternalTorque(double t) {
  return t >= 5.0 ? Vec3(Vec3(3.0, 2.0, 0.1) * std::sin(t - 5.0)) : Vec3(Vec3::Zero());
}

/// A constant torque switched on at t = 1 s.
inline Vec3 constantExternalTorque(double t) { return t >= 1.0 ? Vec3(1.0, -0.5, 0.05) : Vec3(Vec3::Zero()); }

/// RMS over [from, to] of the per-step increment of the torque estimate.
inline Vec3 incrementRms(const ExactSimTrace& tr, double from, double to) {
  Vec3 acc = Vec3::Zero();
  long n = 0;
  for (std::size_t k = 1; k < tr.t_s.size(); ++k) {
    if (tr.t_s[k] < from || tr.t_s[k] > to) continue;
    acc += (tr.tau_hat_Nm[k] - tr.tau_hat_Nm[k - 1]).cwiseAbs2();
    ++n;
  }
  return (acc / static_cast<double>(n > 0 ? n : 1)).cwiseSqrt();
}

}  // namespace ulel::test
