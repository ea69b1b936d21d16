#pragma once
// A few-line exact-model simulation for the observer tests: the nominal model
// itself (chi_nom, Ia, friction law of observer_friction.hpp) integrated by RK4 with 4 substeps
// per period, command and external torque held over the period. The observers
// see the true q (and dq) at each sample and the command; the true tau_h is the
// external torque held over the period.
#include <cmath>
#include <functional>
#include <vector>

#include "ulel/model/dynamics.hpp"
#include "ulel/model/nominal_model.hpp"
#include "ulel/observe/observer.hpp"
#include "ulel/observe/observer_friction.hpp"

namespace ulel::test {

struct ExactSimTrace {
  std::vector<double> t_s;
  std::vector<Vec3> tau_true_Nm, tau_hat_Nm, dq_true_radps, dq_hat_radps;
};

class ExactModelSim {
 public:
  ExactModelSim(const model::NominalModel& m, double friction_width) : m_(m), width_(friction_width) {}

  void step(const Vec3& tau_cmd, const Vec3& tau_ext, double h) {
    const int n = 4;
    const double hs = h / 4.0;
    const Vec3 tau = tau_cmd + tau_ext;
    auto acc = [&](const Vec3& qq, const Vec3& vv) {
      Mat3 M;
      Vec3 b;
      model::massAndBias(m_.geometry, m_.chi, qq, vv, M, b);
      M.diagonal() += m_.reflected_inertia_kgm2;
      return model::solveSpd3(M, tau - b - observe::observerFriction(m_.chi, vv, width_));
    };
    for (int k = 0; k < n; ++k) {
      const Vec3 k1q = dq, k1v = acc(q, dq);
      const Vec3 k2q = dq + 0.5 * hs * k1v, k2v = acc(q + 0.5 * hs * k1q, k2q);
      const Vec3 k3q = dq + 0.5 * hs * k2v, k3v = acc(q + 0.5 * hs * k2q, k3q);
      const Vec3 k4q = dq + hs * k3v, k4v = acc(q + hs * k3q, k4q);
      q += hs / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
      dq += hs / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
  }

  Vec3 q = Vec3::Zero();
  Vec3 dq = Vec3::Zero();

 private:
  model::NominalModel m_;
  double width_;
};

/// E3's open-loop command (thesis eq. 5.19).
inline Vec3 thesisOpenLoopCommand(double t) {
  return {3.0 * std::sin(t), 2.0 * std::sin(t + 1.5707963267948966), std::sin(t)};
}

/// Runs `observer` on the exact-model simulation for duration_s with the
/// open-loop command and tau_ext(t) (evaluated at the start of each period).
inline ExactSimTrace runExact(const model::NominalModel& m, observe::InteractionObserver& obs, double duration_s,
                              const std::function<Vec3(double)>& tau_ext, double friction_width = 0.0,
                              double h = 1e-3) {
  ExactModelSim sim(m, friction_width);
  obs.reset(sim.q, sim.dq);
  ExactSimTrace tr;
  const long n = static_cast<long>(duration_s / h + 0.5);
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * h;
    const Vec3 u = thesisOpenLoopCommand(t);
    const Vec3 ext = tau_ext(t);
    sim.step(u, ext, h);
    observe::ObserverInput in;
    in.dt_s = h;
    in.q_rad = sim.q;
    in.dq_radps = sim.dq;
    in.tau_cmd_Nm = u;
    const auto& est = obs.update(in);
    tr.t_s.push_back(t + h);
    tr.tau_true_Nm.push_back(ext);
    tr.tau_hat_Nm.push_back(est.tau_h_Nm);
    tr.dq_true_radps.push_back(sim.dq);
    tr.dq_hat_radps.push_back(est.dq_radps);
  }
  return tr;
}

/// Per-joint RMS and peak of (hat - true) over [from, to].
inline void windowErrors(const ExactSimTrace& tr, double from, double to, Vec3& rms, Vec3& peak) {
  rms.setZero();
  peak.setZero();
  long n = 0;
  for (std::size_t k = 0; k < tr.t_s.size(); ++k) {
    if (tr.t_s[k] < from || tr.t_s[k] > to) continue;
    const Vec3 e = tr.tau_hat_Nm[k] - tr.tau_true_Nm[k];
    rms += e.cwiseAbs2();
    peak = peak.cwiseMax(e.cwiseAbs());
    ++n;
  }
  rms = (rms / static_cast<double>(n > 0 ? n : 1)).cwiseSqrt();
}

}  // namespace ulel::test
