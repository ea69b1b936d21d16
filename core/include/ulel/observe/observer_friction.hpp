#pragma once
// The friction law an observer assumes: D(dq) = Fc s(dq) + Fv dq with s the
// exact sign (width 0, the nominal model of eq. 2.20) or tanh(dq / width), the
// smooth Coulomb law the simulated plant uses by default. With the exact sign,
// a velocity estimate hovering around zero flips the model torque by ±2 Fc.
#include <cmath>

#include "ulel/model/dynamics.hpp"
#include "ulel/types.hpp"

namespace ulel::observe {

/// RT-safe.
[[nodiscard]] inline Vec3 observerFriction(const Chi& chi, const Vec3& dq, double width_radps) noexcept {
  if (!(width_radps > 0.0)) return model::frictionVector(chi, dq);
  Vec3 D;
  for (int i = 0; i < kJoints; ++i) D[i] = chi[13 + i] * std::tanh(dq[i] / width_radps) + chi[16 + i] * dq[i];
  return D;
}

/// dD/ddq_i of the law above (viscous part only for the exact sign). RT-safe.
[[nodiscard]] inline Vec3 observerFrictionSlope(const Chi& chi, const Vec3& dq, double width_radps) noexcept {
  Vec3 s;
  for (int i = 0; i < kJoints; ++i) {
    s[i] = chi[16 + i];
    if (width_radps > 0.0) {
      const double th = std::tanh(dq[i] / width_radps);
      s[i] += chi[13 + i] * (1.0 - th * th) / width_radps;
    }
  }
  return s;
}

}  // namespace ulel::observe
