#include "ulel/experiments/thesis_e1.hpp"

#include <cmath>

#include "ulel/control/adaptive_controller.hpp"
#include "ulel/experiments/excitation_trajectories.hpp"
#include "ulel/metrics/tracking_metrics.hpp"

namespace ulel::experiments {

ThesisE1Column thesisTable31(bool with_estimator) noexcept {
  ThesisE1Column c;
  if (with_estimator) {
    c.rte_percent = Vec3(0.79, 0.24, 0.05);
    c.max_tau_Nm = Vec3(50.69, 21.98, 4.52);
    c.max_abs_error_rad = Vec3(0.0098, 0.0076, 0.0009);  // §3.5.2 text
  } else {
    c.rte_percent = Vec3(4.20, 1.20, 1.48);
    c.max_tau_Nm = Vec3(79.67, 32.34, 4.89);
    c.max_abs_error_rad = Vec3::Constant(std::nan(""));  // not published
  }
  return c;
}

ThesisE1Column runThesisE1Trial(double gamma, const ThesisE1Options& o) {
  const E1Trajectory traj(o.move_s, o.hold_s);
  sim::PlantConfig pc = o.plant;
  pc.arm = o.subject;
  pc.position_snr_db = o.position_snr_db;
  pc.velocity_filter_cutoff_hz = o.velocity_filter_cutoff_hz;
  {  // SNR reference: RMS of each joint's E1 motion (DC included)
    Vec3 s = Vec3::Zero();
    const int n = 4000;
    for (int k = 0; k < n; ++k) s += traj.sample(traj.duration() * k / n).q_rad.cwiseAbs2();
    pc.position_signal_rms_rad = (s / n).cwiseSqrt();
  }
  sim::Plant plant(pc);
  plant.reset(Vec3::Zero());

  model::DeviceConfig device = pc.device;
  device.nominal_model_includes_reflected_inertia = o.controller_knows_reflected_inertia;
  auto cfg = control::thesisE1AdaptiveConfig(model::NominalModel::fromDevice(device), gamma);
  cfg.filter_cutoff_hz = o.estimator_filter_cutoff_hz;
  control::AdaptiveController ctrl(cfg);
  ctrl.reset(plant.measurement().q_rad);

  metrics::TrackingMetrics m;
  const double dt = pc.control_period_s;
  const long steps = std::lround(traj.duration() / dt);
  control::ControlInput in;
  in.dt_s = dt;
  for (long k = 0; k < steps; ++k) {
    in.t_s = static_cast<double>(k) * dt;
    in.q_rad = plant.measurement().q_rad;
    in.dq_radps = plant.measurement().dq_radps;
    in.ref = traj.sample(in.t_s);
    const Vec3 u = ctrl.update(in);
    m.add(in.t_s, plant.state().q_rad, in.ref.q_rad, u);
    plant.step(u);
  }
  const auto s = m.summary();
  ThesisE1Column c;
  c.rte_percent = s.rte_percent;
  c.max_tau_Nm = s.mcv_Nm;
  c.max_abs_error_rad = s.max_abs_error_rad;
  c.cycles = s.samples;
  return c;
}

ThesisE1Result runThesisE1(const ThesisE1Options& o) {
  ThesisE1Result r;
  r.without_estimator = runThesisE1Trial(0.0, o);
  r.with_estimator = runThesisE1Trial(o.gamma, o);
  r.thesis_without_estimator = thesisTable31(false);
  r.thesis_with_estimator = thesisTable31(true);
  r.estimator_better_on_every_joint =
      (r.with_estimator.rte_percent.array() < r.without_estimator.rte_percent.array()).all();
  return r;
}

}  // namespace ulel::experiments
