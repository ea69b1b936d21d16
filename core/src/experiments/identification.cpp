#include "ulel/experiments/identification.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "ulel/control/pd_gravity.hpp"
#include "ulel/experiments/excitation_trajectories.hpp"
#include "ulel/identify/filtered_regressor.hpp"
#include "ulel/identify/identified_device.hpp"
#include "ulel/identify/online_estimator.hpp"
#include "ulel/identify/state_variable_filter.hpp"
#include "ulel/model/dynamics.hpp"
#include "ulel/model/nominal_model.hpp"
#include "ulel/sim/plant.hpp"

namespace ulel::experiments {
namespace {

constexpr double kWarmup_s = 1.0;  // SVF transients are not fed to the identifiers

sim::PlantConfig plantConfig(const IdentificationOptions& o, const Vec3& signal_rms) {
  sim::PlantConfig c;
  c.device = o.device;
  c.parameter_perturbation = o.parameter_perturbation;
  c.arm = o.subject;
  c.position_snr_db = o.position_snr_db;
  c.position_signal_rms_rad = signal_rms;
  c.seed = o.seed;
  return c;
}

/// RMS (DC included) of a reference over [0, T], the "signal" of the SNR.
Vec3 signalRms(const trajectory::ReferenceTrajectory& r, double T) {
  Vec3 s = Vec3::Zero();
  const int n = 2000;
  for (int k = 0; k < n; ++k) s += r.sample(T * k / n).q_rad.cwiseAbs2();
  return (s / n).cwiseSqrt();
}

/// Friction of one joint from constant-velocity sweeps (§2.6.1, eq. 2.26).
identify::FrictionFit frictionFromSweeps(const IdentificationOptions& o, int j) {
  const auto& spec = o.device.joints[static_cast<size_t>(j)];
  const double lo = spec.q_min_rad + 0.1, hi = spec.q_max_rad - 0.1;
  Vec3 pose(0.25 * std::numbers::pi, std::numbers::pi / 3.0, 0.0);  // others held here
  pose[j] = lo;
  const model::NominalModel cad = model::NominalModel::fromDevice(o.device);
  std::vector<double> v, tau;
  for (double speed : {0.1, 0.2, 0.3, 0.45, 0.6}) {
    for (int dir = 0; dir < 2; ++dir) {
      Vec3 from = pose;
      from[j] = dir == 0 ? lo : hi;
      const ConstantVelocitySweep sweep(from, j, dir == 0 ? hi : lo, speed);
      sim::Plant plant(plantConfig(o, Vec3::Constant(std::abs(lo) + std::abs(hi)) * 0.5));
      plant.reset(from);
      control::PdGravityController pd(cad);
      pd.reset(plant.measurement().q_rad);
      identify::StateVariableFilter fv(o.pd_velocity_filter_hz);
      fv.reset(plant.measurement().q_rad);
      const double dt = plant.config().control_period_s;
      const double band_lo = lo + 0.3 * (hi - lo), band_hi = hi - 0.3 * (hi - lo);
      double sum_t = 0.0, sum_v = 0.0;
      long n = 0;
      const long steps = std::lround(sweep.duration() / dt);
      for (long k = 0; k < steps; ++k) {
        control::ControlInput in;
        in.t_s = static_cast<double>(k) * dt;
        in.dt_s = dt;
        in.q_rad = plant.measurement().q_rad;
        if (k > 0) fv.update(in.q_rad, dt);
        in.dq_radps = fv.rate();
        in.ref = sweep.sample(in.t_s);
        const Vec3 u = pd.update(in);
        const bool cruising = in.t_s > sweep.cruiseStart() && in.t_s < sweep.cruiseEnd();
        if (cruising && in.ref.q_rad[j] > band_lo && in.ref.q_rad[j] < band_hi) {
          sum_t += u[j] - model::gravityVector(cad.geometry, cad.chi, in.q_rad)[j];
          sum_v += in.dq_radps[j];
          ++n;
        }
        plant.step(u);
      }
      if (n > 0) {
        v.push_back(sum_v / static_cast<double>(n));
        tau.push_back(sum_t / static_cast<double>(n));
      }
    }
  }
  return identify::fitFriction(v, tau);
}

}  // namespace

IdentificationMethod parseIdentificationMethod(const std::string& text) {
  if (text == "online") return IdentificationMethod::Online;
  if (text == "ls") return IdentificationMethod::LeastSquares;
  throw std::invalid_argument("identification method must be \"online\" or \"ls\", got \"" + text + "\"");
}

IdentificationResult runIdentification(const IdentificationOptions& o) {
  if (!(o.duration_s > kWarmup_s + o.evaluation_window_s) || !(o.evaluation_window_s > 0.0))
    throw std::invalid_argument("IdentificationOptions.duration_s must exceed evaluation_window_s + 1 s warm-up");
  if (const auto problem = model::validate(o.device))
    throw std::invalid_argument("IdentificationOptions.device: " + *problem);

  IdentificationResult r;
  r.method = o.method;
  const model::NominalModel cad = model::NominalModel::fromDevice(o.device);

  // Step 1 (ls): friction from sweeps; it fixes the friction entries of step 2.
  Chi prior = o.device.chi;
  if (o.method == IdentificationMethod::LeastSquares) {
    std::array<identify::FrictionFit, kJoints> fits{};
    for (int j = 0; j < kJoints; ++j) {
      fits[static_cast<size_t>(j)] = frictionFromSweeps(o, j);
      prior[13 + j] = std::max(0.0, fits[static_cast<size_t>(j)].coulomb_Nm);
      prior[16 + j] = std::max(0.0, fits[static_cast<size_t>(j)].viscous_Nmsprad);
    }
    r.friction = fits;
  }

  // Step 2: exciting trajectory.
  const FourierExcitation traj(o.device, o.excitation_period_s);
  sim::Plant plant(plantConfig(o, signalRms(traj, o.excitation_period_s)));
  const trajectory::ReferenceSample r0 = traj.sample(0.0);
  plant.reset(r0.q_rad, r0.dq_radps);
  r.chi_true = plant.trueExoskeletonChi() + plant.armChi();
  const Vec3 Ia = plant.reflectedInertia();
  control::PdGravityController pd(cad);
  pd.reset(plant.measurement().q_rad);

  identify::OnlineEstimatorConfig ecfg;
  ecfg.alpha_per_s = o.online_alpha_per_s;
  ecfg.k0 = o.online_k0;
  ecfg.k_max = o.online_k_max;
  ecfg.integral_term = true;
  identify::OnlineEstimator est(ecfg, Chi::Zero());
  identify::LeastSquaresAccumulator acc;
  identify::FilteredRegressor freg(o.filter_cutoff_hz, Ia);
  identify::StateVariableFilter fv(o.pd_velocity_filter_hz);
  fv.reset(plant.measurement().q_rad);

  struct Row {
    Regressor Wf, Wtrue;
    Vec3 tau;
  };
  std::vector<Row> window;
  const double dt = plant.config().control_period_s;
  const long steps = std::lround(o.duration_s / dt);
  window.reserve(static_cast<size_t>(o.evaluation_window_s / dt) + 2);
  Vec3 u_prev = Vec3::Zero();
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    control::ControlInput in;
    in.t_s = t;
    in.dt_s = dt;
    in.q_rad = plant.measurement().q_rad;
    if (k > 0) fv.update(in.q_rad, dt);
    in.dq_radps = k > 0 ? fv.rate() : r0.dq_radps;
    in.ref = traj.sample(t);
    const Vec3 u = pd.update(in);
    if (k == 0)
      freg.reset(in.q_rad, u);
    else
      freg.update(cad.geometry, in.q_rad, in.dq_radps, u_prev, dt);
    if (t >= kWarmup_s) {
      const Regressor& Wf = freg.regressor();
      const Vec3& tau_id = freg.torque();
      if (o.method == IdentificationMethod::Online)
        est.update(Wf, tau_id, dt);
      else
        acc.add(Wf, tau_id);
      if (t >= o.duration_s - o.evaluation_window_s) {
        const auto& s = plant.state();
        window.push_back({Wf, model::regressor(cad.geometry, s.q_rad, s.dq_radps, s.ddq_radps2), tau_id});
      }
    }
    plant.step(u);
    u_prev = u;
  }

  if (o.method == IdentificationMethod::Online) {
    r.chi_estimated = est.chi();
  } else {
    identify::ParameterBounds box = identify::cadBounds(o.device.chi, o.ls_min_half_width);
    for (int i = 13; i < kParams; ++i) box.lower[i] = box.upper[i] = prior[i];
    r.chi_estimated = identify::boundedLeastSquares(acc, box, prior, o.ls_ridge).chi;
  }

  double num = 0.0, den = 0.0, mnum = 0.0, mden = 0.0, tnum = 0.0;
  for (const Row& row : window) {
    tnum += (row.tau - row.Wf * r.chi_true).squaredNorm();
    num += (row.tau - row.Wf * r.chi_estimated).squaredNorm();
    den += row.tau.squaredNorm();
    mnum += (row.Wtrue * (r.chi_true - r.chi_estimated)).squaredNorm();
    mden += (row.Wtrue * r.chi_true).squaredNorm();
  }
  r.relative_torque_error = den > 0.0 ? std::sqrt(num / den) : 0.0;
  r.relative_torque_error_true_chi = den > 0.0 ? std::sqrt(tnum / den) : 0.0;
  r.relative_model_error = mden > 0.0 ? std::sqrt(mnum / mden) : 0.0;
  r.abs_error = (r.chi_estimated - r.chi_true).cwiseAbs();
  for (int i = 0; i < kParams; ++i)
    r.rel_error[i] = r.chi_true[i] != 0.0 ? r.abs_error[i] / std::abs(r.chi_true[i]) : std::nan("");
  try {
    r.identified_device = identify::identifiedDeviceConfig(o.device, r.chi_estimated);
  } catch (const std::invalid_argument& e) {
    r.device_problem = e.what();
  }
  return r;
}

}  // namespace ulel::experiments
