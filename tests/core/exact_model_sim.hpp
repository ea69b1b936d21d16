#pragma once
// A few-line exact-model simulation for the ch. 3 tests (RK4 on
// model::forwardDynamics, torque held over the period). Independent of sim::Plant.
#include <cmath>

#include "ulel/model/dynamics.hpp"
#include "ulel/types.hpp"

namespace ulel::chsim {

struct ExactModelSim {
  model::Geometry geo{};
  Chi chi = Chi::Zero();
  Vec3 Ia = Vec3::Zero();
  Vec3 q = Vec3::Zero(), dq = Vec3::Zero(), ddq = Vec3::Zero();
  int substeps = 4;

  void step(const Vec3& tau, double dt) {
    const double h = dt / substeps;
    for (int k = 0; k < substeps; ++k) {
      const auto f = [&](const Vec3& qq, const Vec3& vv) { return model::forwardDynamics(geo, chi, Ia, qq, vv, tau); };
      const Vec3 a1 = f(q, dq);
      const Vec3 a2 = f(q + 0.5 * h * dq, dq + 0.5 * h * a1);
      const Vec3 a3 = f(q + 0.5 * h * (dq + 0.5 * h * a1), dq + 0.5 * h * a2);
      const Vec3 a4 = f(q + h * (dq + 0.5 * h * a2), dq + h * a3);
      q += h * dq + h * h / 6.0 * (a1 + a2 + a3);
      dq += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    }
    ddq = model::forwardDynamics(geo, chi, Ia, q, dq, tau);
  }
};

/// A sum of sinusoids inside the range of motion (exciting, smooth).
struct SumOfSines {
  Vec3 centre = Vec3(0.8, 1.0, 0.0);
  double t0 = 0.0;
  void sample(double t, Vec3& q, Vec3& dq, Vec3& ddq) const {
    static constexpr double amp[3][3] = {{0.35, 0.15, 0.08}, {0.35, 0.12, 0.08}, {0.35, 0.12, 0.08}};
    static constexpr double w[3][3] = {{0.9, 2.3, 4.1}, {1.3, 2.9, 5.3}, {1.7, 3.7, 6.1}};
    for (int i = 0; i < 3; ++i) {
      q[i] = centre[i];
      dq[i] = 0.0;
      ddq[i] = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double ph = w[i][k] * t + 0.7 * (i + 1) * (k + 1);
        q[i] += amp[i][k] * std::sin(ph);
        dq[i] += amp[i][k] * w[i][k] * std::cos(ph);
        ddq[i] -= amp[i][k] * w[i][k] * w[i][k] * std::sin(ph);
      }
    }
  }
};

}  // namespace ulel::chsim
