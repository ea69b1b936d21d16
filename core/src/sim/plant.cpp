#include "ulel/sim/plant.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/plant_dynamics.hpp"
#include "ulel/model/dynamics.hpp"
#include "ulel/sim/encoder_step.hpp"

namespace ulel::sim {
namespace {

[[noreturn]] void fail(const std::string& field, const std::string& why) {
  throw std::invalid_argument("plant config: " + field + " " + why);
}

void validateConfig(const PlantConfig& c) {
  if (auto err = model::validate(c.device)) fail("device", *err);
  if (!std::isfinite(c.parameter_perturbation) || c.parameter_perturbation < 0.0 || c.parameter_perturbation > 0.5)
    fail("parameter_perturbation", "must lie in [0, 0.5]");
  if (c.friction != FrictionModel::None && !(c.friction_width_radps > 0.0 && std::isfinite(c.friction_width_radps)))
    fail("friction_width_radps", "must be positive");
  if (!(c.stiction_ratio >= 1.0 && std::isfinite(c.stiction_ratio))) fail("stiction_ratio", "must be >= 1");
  if (!(c.current_loop_time_constant_s >= 0.0 && std::isfinite(c.current_loop_time_constant_s)))
    fail("current_loop_time_constant_s", "must be >= 0");
  if (!(c.encoder_counts_per_rev >= 0.0 && std::isfinite(c.encoder_counts_per_rev)))
    fail("encoder_counts_per_rev", "must be >= 0");
  if (c.position_snr_db && !std::isfinite(*c.position_snr_db)) fail("position_snr_db", "must be finite");
  if (!(c.position_signal_rms_rad.array() > 0.0).all() || !c.position_signal_rms_rad.allFinite())
    fail("position_signal_rms_rad", "must be positive");
  if (!(c.velocity_filter_cutoff_hz >= 0.0 && std::isfinite(c.velocity_filter_cutoff_hz)))
    fail("velocity_filter_cutoff_hz", "must be >= 0");
  if (!(c.control_period_s > 0.0 && c.control_period_s <= 0.1)) fail("control_period_s", "must lie in (0, 0.1] s");
  if (c.substeps < 1 || c.substeps > Plant::kMaxSubsteps)
    fail("substeps", "must lie in [1, " + std::to_string(Plant::kMaxSubsteps) + "]");
  if (!c.external.amplitude_Nm.allFinite() || !std::isfinite(c.external.start_s) ||
      !std::isfinite(c.external.angular_frequency_radps))
    fail("external", "must be finite");
  if (auto problem = c.spasms.problem()) fail("spasms", *problem);
  if (c.arm) {
    const HumanArmConfig& a = *c.arm;
    for (int i = 0; i < kJoints; ++i) {
      const SegmentParameters& s = a.segments[static_cast<std::size_t>(i)];
      if (!(s.mass_kg >= 0.0) || !(s.com_from_proximal_m >= 0.0) || !(s.gyration_sagittal_m >= 0.0) ||
          !(s.gyration_transverse_m >= 0.0) || !(s.gyration_longitudinal_m >= 0.0))
        fail("arm.segments[" + std::to_string(i) + "]", "must have non-negative, finite mass, COM and gyration radii");
    }
    if (!(a.stiffness_Nmprad.array() >= 0.0).all()) fail("arm.stiffness_Nmprad", "must be >= 0");
    if (!(a.damping_Nmsprad.array() >= 0.0).all()) fail("arm.damping_Nmsprad", "must be >= 0");
    if (!a.neutral_rad.allFinite()) fail("arm.neutral_rad", "must be finite");
    if (!(a.reflex_gain_Nmsprad.array() >= 0.0).all()) fail("arm.reflex_gain_Nmsprad", "must be >= 0");
    if (!(a.reflex_threshold_radps.array() >= 0.0).all()) fail("arm.reflex_threshold_radps", "must be >= 0");
  }
}

inline double signum(double x) noexcept { return static_cast<double>((x > 0.0) - (x < 0.0)); }

}  // namespace

Vec3 ExternalTorque::at(double t_s) const noexcept {
  if (!enabled || t_s < start_s) return Vec3::Zero();
  return amplitude_Nm * std::sin(angular_frequency_radps * (t_s - start_s));
}

Plant::Plant(const PlantConfig& config) : config_(config) {
  validateConfig(config_);
  const model::DeviceConfig& dev = config_.device;
  // True parameters: every chi entry and each Ia scaled by (1 + p n), n ~ N(0, 1)
  // from a generator derived from the seed (independent of the noise stream);
  // factors clipped at 0 so no mass, inertia or friction turns negative.
  std::mt19937_64 prng(config_.seed ^ 0x9E3779B97F4A7C15ULL);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double p = config_.parameter_perturbation;
  chi_exo_ = dev.chi;
  Vec3 Ia = config_.include_reflected_inertia ? dev.reflectedInertia() : Vec3::Zero();
  if (p > 0.0) {
    for (int i = 0; i < kParams; ++i) chi_exo_[i] *= std::max(0.0, 1.0 + p * n01(prng));
    for (int i = 0; i < kJoints; ++i) Ia[i] *= std::max(0.0, 1.0 + p * n01(prng));
  }
  Ia_ = Ia;
  fc_ = chi_exo_.segment<3>(13);
  fv_ = chi_exo_.segment<3>(16);
  fs_ = config_.stiction_ratio * fc_;
  inv_width_ = config_.friction_width_radps > 0.0 ? 1.0 / config_.friction_width_radps : 0.0;

  has_arm_ = config_.arm.has_value();
  if (has_arm_) {
    const HumanArmConfig& a = *config_.arm;
    chi_arm_ = armBaseParameters(dev.geometry, a);
    arm_k_ = a.stiffness_Nmprad;
    arm_b_ = a.damping_Nmsprad;
    arm_q0_ = a.neutral_rad;
    reflex_gain_ = a.reflex_gain_Nmsprad;
    reflex_threshold_ = a.reflex_threshold_radps;
  }
  chi_rigid_ = chi_exo_ + chi_arm_;
  chi_rigid_.segment<6>(13).setZero();
  static_assert(detail::kPlantCoefficients <= kCoefficients, "enlarge Plant::kCoefficients");
  detail::plantCoefficients(dev.geometry, chi_rigid_, k_rigid_.data());
  detail::plantCoefficients(dev.geometry, chi_arm_, k_arm_.data());

  // The combined rigid body must stay positive definite (a large perturbation could break it).
  for (double q2 : {0.0, 0.8, 1.6, 2.4}) {
    for (double q3 : {-1.0, 0.0, 1.0}) {
      Mat3 M = model::inertiaMatrix(dev.geometry, chi_rigid_, Vec3(0.0, q2, q3));
      M.diagonal() += Ia_;
      if (M(0, 0) <= 0.0 || M.determinant() <= 0.0 || M.topLeftCorner<2, 2>().determinant() <= 0.0)
        fail("parameter_perturbation", "made the true inertia matrix indefinite; use a smaller value or another seed");
    }
  }

  for (int i = 0; i < kJoints; ++i) {
    const model::JointSpec& j = dev.joints[static_cast<std::size_t>(i)];
    peak_[i] = j.peak_torque_Nm;
    quant_step_[i] = encoderStep_rad(config_.encoder_counts_per_rev, j.transmission_ratio);
  }
  if (config_.position_snr_db)
    noise_sigma_rad_ = config_.position_signal_rms_rad * std::pow(10.0, -*config_.position_snr_db / 20.0);
  const double dt = config_.control_period_s;
  velocity_alpha_ = config_.velocity_filter_cutoff_hz > 0.0
                        ? 1.0 - std::exp(-2.0 * std::numbers::pi * config_.velocity_filter_cutoff_hz * dt)
                        : 1.0;
  h_ = dt / config_.substeps;
  lag_decay_.fill(0.0);
  const double T = config_.current_loop_time_constant_s;
  if (T > 0.0) {
    for (std::size_t j = 0; j < lag_decay_.size(); ++j)
      lag_decay_[j] = std::exp(-static_cast<double>(j) * 0.5 * h_ / T);
  }
  for (int j = 0; j <= 2 * config_.substeps; ++j) {
    const double a = static_cast<double>(j) * 0.5 * h_ * config_.external.angular_frequency_radps;
    ext_cos_[static_cast<std::size_t>(j)] = std::cos(a);
    ext_sin_[static_cast<std::size_t>(j)] = std::sin(a);
  }
  reset(Vec3::Zero());
}

void Plant::reset(const Vec3& q0_rad, const Vec3& dq0_radps) {
  if (!q0_rad.allFinite() || !dq0_radps.allFinite()) throw std::invalid_argument("plant reset: q0/dq0 must be finite");
  state_ = PlantState{};
  state_.q_rad = q0_rad;
  state_.dq_radps = dq0_radps;
  tau_delayed_.setZero();
  steps_ = 0;
  rng_.seed(config_.seed);
  normal_.reset();
  spasm_sign_.fill(0.0);
  state_.tau_spasm_Nm = spasmAt(0.0);
  state_.tau_ext_Nm = externalAt(0.0) + state_.tau_spasm_Nm;
  updateAccelerationAndTauH();
  measure();
  q_meas_prev_ = meas_.q_rad;
  meas_.dq_radps = dq0_radps;
}

Vec3 Plant::armPassiveTorque(const Vec3& q, const Vec3& dq) const noexcept {
  Vec3 tau = -arm_k_.cwiseProduct(q - arm_q0_) - arm_b_.cwiseProduct(dq);
  for (int i = 0; i < kJoints; ++i) {
    const double excess = std::abs(dq[i]) - reflex_threshold_[i];
    if (reflex_gain_[i] > 0.0 && excess > 0.0) tau[i] -= reflex_gain_[i] * excess * signum(dq[i]);
  }
  return tau;
}

Vec3 Plant::frictionAcceleration(const Mat3& M, const Vec3& b, const Vec3& dq) const noexcept {
  // b: every torque but friction, minus the bias h. Returns ddq.
  switch (config_.friction) {
    case FrictionModel::None:
      return detail::solveSpd3(M, b);
    case FrictionModel::SmoothCoulomb: {
      Vec3 f;
      for (int i = 0; i < kJoints; ++i) f[i] = fc_[i] * detail::tanhFriction(dq[i] * inv_width_) + fv_[i] * dq[i];
      return detail::solveSpd3(M, b - f);
    }
    case FrictionModel::StickSlip:
      break;
  }
  // Karnopp, multi-joint: stuck joints (|dq| < width) get ddq = 0 while the torque
  // needed to hold them, b_S - M_SF ddq_F, stays within Fs; otherwise they slip.
  bool stuck[kJoints];
  Vec3 f = Vec3::Zero();
  for (int i = 0; i < kJoints; ++i) {
    stuck[i] = std::abs(dq[i]) < config_.friction_width_radps;
    if (!stuck[i]) f[i] = fc_[i] * signum(dq[i]) + fv_[i] * dq[i];
  }
  Vec3 ddq = Vec3::Zero();
  for (int iter = 0; iter <= kJoints; ++iter) {
    Mat3 Mr = M;
    Vec3 r = b - f;
    for (int i = 0; i < kJoints; ++i) {
      if (!stuck[i]) continue;
      Mr.row(i).setZero();
      Mr.col(i).setZero();
      Mr(i, i) = 1.0;
      r[i] = 0.0;
    }
    ddq = detail::solveSpd3(Mr, r);
    const Vec3 hold = b - M * ddq;  // friction torque needed on stuck joints
    bool changed = false;
    for (int i = 0; i < kJoints; ++i) {
      if (stuck[i] && std::abs(hold[i]) > fs_[i]) {
        stuck[i] = false;
        f[i] = fc_[i] * signum(hold[i]) + fv_[i] * dq[i];
        changed = true;
      }
    }
    if (!changed) break;
  }
  return ddq;
}

Vec3 Plant::externalAt(double t_s) const noexcept {
  const ExternalTorque& e = config_.external;
  if (!e.enabled || t_s < e.start_s) return Vec3::Zero();
  double sn, cs;
  detail::sinCos(e.angular_frequency_radps * (t_s - e.start_s), sn, cs);
  return e.amplitude_Nm * sn;
}

Vec3 Plant::spasmAt(double t_s) noexcept {
  Vec3 tau = Vec3::Zero();
  const SpasmSchedule& sch = config_.spasms;
  for (int i = 0; i < sch.count; ++i) {
    const SpasmInjection& s = sch.spasms[static_cast<std::size_t>(i)];
    const double eps = 1e-9;
    if (!(t_s + eps >= s.start_s && t_s + eps < s.start_s + s.duration_s)) continue;
    double& sign = spasm_sign_[static_cast<std::size_t>(i)];
    if (sign == 0.0) {
      const double v = state_.dq_radps[s.joint];
      sign = std::abs(v) < 1e-3 ? 1.0 : -signum(v);
    }
    tau[s.joint] += sign * s.torque_Nm;
  }
  return tau;
}

Vec3 Plant::rhs(const Vec3& q, const Vec3& dq, const Vec3& tau_in) const noexcept {
  Mat3 M;
  Vec3 h;
  detail::massAndBias(k_rigid_.data(), detail::trig(q), dq, M, h);
  M.diagonal() += Ia_;
  Vec3 b = tau_in - h;
  if (has_arm_) b += armPassiveTorque(q, dq);
  return frictionAcceleration(M, b, dq);
}

Vec3 Plant::acceleration(const Vec3& q, const Vec3& dq, const Vec3& tau_motor, double t_s) const noexcept {
  return rhs(q, dq, tau_motor + externalAt(t_s));
}

void Plant::updateAccelerationAndTauH() noexcept {
  const Vec3& q = state_.q_rad;
  const Vec3& dq = state_.dq_radps;
  const detail::Trig T = detail::trig(q);
  Mat3& M = M_end_;
  Vec3& h = h_end_;
  detail::massAndBias(k_rigid_.data(), T, dq, M, h);
  M.diagonal() += Ia_;
  const Vec3& passive = passive_end_ = has_arm_ ? armPassiveTorque(q, dq) : Vec3::Zero();
  state_.ddq_radps2 = frictionAcceleration(M, state_.tau_motor_Nm + state_.tau_ext_Nm + passive - h, dq);
  if (has_arm_) {
    Mat3 Ma;
    Vec3 ha;
    detail::massAndBias(k_arm_.data(), T, dq, Ma, ha);
    state_.tau_h_Nm = -(Ma * state_.ddq_radps2 + ha) + passive + state_.tau_ext_Nm;
  } else {
    state_.tau_h_Nm = state_.tau_ext_Nm;
  }
}

// flatten: inline the whole right-hand side (trig, closed form, friction, solve) into the RK4 loop.
[[gnu::flatten]] void Plant::step(const Vec3& tau_cmd_Nm) noexcept {
  Vec3 target = tau_cmd_Nm;
  if (config_.command_delay) {
    target = tau_delayed_;
    tau_delayed_ = tau_cmd_Nm;
  }
  if (config_.saturate_torque) target = target.cwiseMax(-peak_).cwiseMin(peak_);
  const Vec3 tau0 = state_.tau_motor_Nm;
  const Vec3 d0 = tau0 - target;
  const double t0 = state_.t_s;
  const double hh = 0.5 * h_;
  Vec3 q = state_.q_rad, dq = state_.dq_radps;
  const double* decay = lag_decay_.data();
  // tau_ext at the stage times t0 + j h/2: one sin/cos per step, then exact
  // rotations by the precomputed angles j w h/2.
  const ExternalTorque& ext = config_.external;
  double ext_s0 = 0.0, ext_c0 = 0.0;
  if (ext.enabled) detail::sinCos(ext.angular_frequency_radps * (t0 - ext.start_s), ext_s0, ext_c0);
  auto extAt = [&](int j) -> Vec3 {
    const auto u = static_cast<std::size_t>(j);
    if (!ext.enabled || t0 + j * hh < ext.start_s) return Vec3::Zero();
    return ext.amplitude_Nm * (ext_s0 * ext_cos_[u] + ext_c0 * ext_sin_[u]);
  };
  // Spasms: held over the period (zero-order hold, like the command).
  const Vec3 spasm = spasmAt(t0);
  Vec3 ext_a = extAt(0);
  for (int k = 0; k < config_.substeps; ++k) {
    const Vec3 ext_b = extAt(2 * k + 1);
    const Vec3 ext_c = extAt(2 * k + 2);
    const Vec3 tau_a = target + decay[2 * k] * d0 + ext_a + spasm;
    const Vec3 tau_b = target + decay[2 * k + 1] * d0 + ext_b + spasm;
    const Vec3 tau_c = target + decay[2 * k + 2] * d0 + ext_c + spasm;
    // First stage of the step: M, h and the passive torque at (q, dq) are those of
    // the end of the previous step (or reset); only the torque differs.
    const Vec3 a1 = k == 0 ? frictionAcceleration(M_end_, tau_a - h_end_ + passive_end_, dq) : rhs(q, dq, tau_a);
    const Vec3 v2 = dq + hh * a1;
    const Vec3 a2 = rhs(q + hh * dq, v2, tau_b);
    const Vec3 v3 = dq + hh * a2;
    const Vec3 a3 = rhs(q + hh * v2, v3, tau_b);
    const Vec3 v4 = dq + h_ * a3;
    const Vec3 a4 = rhs(q + h_ * v3, v4, tau_c);
    q += (h_ / 6.0) * (dq + 2.0 * v2 + 2.0 * v3 + v4);
    dq += (h_ / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    ext_a = ext_c;
  }
  state_.t_s = static_cast<double>(++steps_) * config_.control_period_s;
  state_.q_rad = q;
  state_.dq_radps = dq;
  state_.tau_motor_Nm = target + decay[2 * config_.substeps] * d0;
  state_.tau_spasm_Nm = spasmAt(state_.t_s);
  state_.tau_ext_Nm = ext_a + state_.tau_spasm_Nm;
  updateAccelerationAndTauH();
  measure();
}

void Plant::measure() noexcept {
  Vec3 qm = state_.q_rad;
  for (int i = 0; i < kJoints; ++i) {
    if (quant_step_[i] > 0.0) qm[i] = std::round(qm[i] / quant_step_[i]) * quant_step_[i];
    if (noise_sigma_rad_[i] > 0.0) qm[i] += noise_sigma_rad_[i] * normal_(rng_);
  }
  const Vec3 raw = (qm - q_meas_prev_) / config_.control_period_s;
  meas_.dq_radps += velocity_alpha_ * (raw - meas_.dq_radps);
  meas_.q_rad = qm;
  q_meas_prev_ = qm;
}

double Plant::mechanicalEnergy() const noexcept {
  const model::Geometry& geo = config_.device.geometry;
  const detail::Trig T = detail::trig(state_.q_rad);
  Mat3 M;
  Vec3 h;
  detail::massAndBias(k_rigid_.data(), T, state_.dq_radps, M, h);
  M.diagonal() += Ia_;
  // Kinetic energy of links, arm and rotors (1/2 Ia dq^2 through diag(Ia)), plus gravity.
  return 0.5 * state_.dq_radps.dot(M * state_.dq_radps) + detail::potentialEnergy(geo, chi_rigid_, T);
}

}  // namespace ulel::sim
