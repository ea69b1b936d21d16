#include "ulel/session/safety_supervisor.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ulel::session {

namespace {

bool finite(const Vec3& v) noexcept { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

/// Records a trip: sets the flag and keeps the first trip of the most severe action.
void trip(SafetyVerdict& v, SafetyRule rule, SafetyAction action, int joint, double value, double limit) noexcept {
  v.flags |= bit(rule);
  if (action > v.action) {
    v.action = action;
    v.rule = rule;
    v.joint = static_cast<std::int8_t>(joint);
    v.value = value;
    v.limit = limit;
  }
}

}  // namespace

SafetyConfig SafetyConfig::fromDevice(const model::DeviceConfig& device, double margin_rad) {
  SafetyConfig c;
  const double interaction[kJoints] = {5.0, 3.0, 1.0};
  for (int j = 0; j < kJoints; ++j) {
    const auto& s = device.joints[static_cast<std::size_t>(j)];
    auto& l = c.joints[static_cast<std::size_t>(j)];
    l.device_min_rad = s.q_min_rad + margin_rad;
    l.device_max_rad = s.q_max_rad - margin_rad;
    l.patient_min_rad = l.device_min_rad;
    l.patient_max_rad = l.device_max_rad;
    l.max_speed_radps = s.nominal_speed_radps;
    l.max_torque_Nm = s.nominal_torque_Nm;
    l.max_tracking_error_rad = 0.2;
    l.max_interaction_Nm = interaction[j];
  }
  return c;
}

std::optional<std::string> validate(const SafetyConfig& c) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  for (int j = 0; j < kJoints; ++j) {
    const auto& l = c.joints[static_cast<std::size_t>(j)];
    std::ostringstream p;
    p << "joints[" << j << "].";
    if (!(std::isfinite(l.device_min_rad) && std::isfinite(l.device_max_rad) && l.device_max_rad > l.device_min_rad))
      return p.str() + "device_max_rad must be finite and exceed device_min_rad";
    if (!(std::isfinite(l.patient_min_rad) && std::isfinite(l.patient_max_rad) &&
          l.patient_max_rad > l.patient_min_rad))
      return p.str() + "patient_max_rad must be finite and exceed patient_min_rad";
    if (l.patient_min_rad < l.device_min_rad || l.patient_max_rad > l.device_max_rad) {
      std::ostringstream m;
      m << p.str() << "patient ROM [" << l.patient_min_rad << ", " << l.patient_max_rad
        << "] rad is outside the device ROM [" << l.device_min_rad << ", " << l.device_max_rad << "] rad";
      return m.str();
    }
    if (!positive(l.max_speed_radps)) return p.str() + "max_speed_radps must be positive";
    if (!positive(l.max_torque_Nm)) return p.str() + "max_torque_Nm must be positive";
    if (!positive(l.max_tracking_error_rad)) return p.str() + "max_tracking_error_rad must be positive";
    if (!positive(l.max_interaction_Nm)) return p.str() + "max_interaction_Nm must be positive";
  }
  if (!(std::isfinite(c.rom_tolerance_rad) && c.rom_tolerance_rad >= 0.0))
    return "rom_tolerance_rad must be finite and >= 0";
  if (!(std::isfinite(c.reverse_s) && c.reverse_s >= 0.0)) return "reverse_s must be finite and >= 0";
  if (!positive(c.max_lateness_s)) return "max_lateness_s must be positive";
  if (c.max_consecutive_overruns == 0) return "max_consecutive_overruns must be at least 1";
  if (c.spasm.enabled) {
    if (auto e = validate(c.spasm)) return e;
  }
  return std::nullopt;
}

SafetySupervisor::SafetySupervisor(const SafetyConfig& config) : config_(config) {
  if (auto error = validate(config)) throw std::invalid_argument("SafetyConfig: " + *error);
}

JointRangeOfMotion SafetySupervisor::rangeOfMotion(int j) const noexcept {
  const auto& l = config_.joints[static_cast<std::size_t>(j)];
  const double lo = std::fmax(l.device_min_rad, l.patient_min_rad);
  return {lo, std::fmax(lo, std::fmin(l.device_max_rad, l.patient_max_rad))};
}

bool SafetySupervisor::insideRangeOfMotion(const Vec3& q, double tol) const noexcept {
  for (int j = 0; j < kJoints; ++j) {
    const JointRangeOfMotion r = rangeOfMotion(j);
    if (!(q[j] >= r.lo_rad - tol && q[j] <= r.hi_rad + tol)) return false;
  }
  return true;
}

SafetyVerdict SafetySupervisor::check(const SafetyInput& in) const noexcept {
  SafetyVerdict v;
  v.u_Nm = in.u_Nm;
  if (in.measured == nullptr || in.reference == nullptr) {
    trip(v, SafetyRule::NonFinite, SafetyAction::SafeStop, -1, 0.0, 0.0);
    v.u_Nm.setZero();
    return v;
  }
  const JointState& m = *in.measured;
  const trajectory::ReferenceSample& r = *in.reference;

  // Non-finite values anywhere.
  const bool tau_h_finite = in.tau_h_hat_Nm == nullptr || finite(*in.tau_h_hat_Nm);
  if (!finite(m.q_rad) || !finite(m.dq_radps) || !finite(r.q_rad) || !finite(r.dq_radps) || !finite(r.ddq_radps2) ||
      !finite(in.u_Nm) || !tau_h_finite) {
    int joint = -1;
    for (int j = 0; j < kJoints && joint < 0; ++j) {
      if (!std::isfinite(m.q_rad[j]) || !std::isfinite(m.dq_radps[j]) || !std::isfinite(in.u_Nm[j])) joint = j;
    }
    trip(v, SafetyRule::NonFinite, SafetyAction::SafeStop, joint, 0.0, 0.0);
  }

  // Backend health. A drive fault first, so that the trip names the joint and the drive's error code
  // (value; the first trip of an action is the one kept).
  for (int j = 0; j < kJoints; ++j) {
    const JointHealth& h = m.joints[static_cast<std::size_t>(j)];
    if (h.drive_fault)
      trip(v, SafetyRule::BackendHealth, SafetyAction::SafeStop, j, static_cast<double>(h.fault_code), 0.0);
  }
  if (!in.backend_ok || m.comm_timeout) trip(v, SafetyRule::BackendHealth, SafetyAction::SafeStop, -1, 0.0, 0.0);
  if (in.consecutive_late_samples > config_.max_consecutive_late_samples)
    trip(v, SafetyRule::BackendHealth, SafetyAction::SafeStop, -1, static_cast<double>(in.consecutive_late_samples),
         static_cast<double>(config_.max_consecutive_late_samples));
  for (int j = 0; j < kJoints; ++j) {
    const JointHealth& h = m.joints[static_cast<std::size_t>(j)];
    if (h.limit_switch_low || h.limit_switch_high)
      trip(v, SafetyRule::LimitSwitch, SafetyAction::SafeStop, j, m.q_rad[j], 0.0);
  }

  // Deadline watchdog.
  if (config_.watchdog_enabled) {
    if (in.lateness_s > config_.max_lateness_s)
      trip(v, SafetyRule::DeadlineWatchdog, SafetyAction::SafeStop, -1, in.lateness_s, config_.max_lateness_s);
    if (in.consecutive_overruns >= config_.max_consecutive_overruns)
      trip(v, SafetyRule::DeadlineWatchdog, SafetyAction::SafeStop, -1, static_cast<double>(in.consecutive_overruns),
           static_cast<double>(config_.max_consecutive_overruns));
  }

  const bool moving = in.scope != SupervisionScope::Passive;
  for (int j = 0; moving && j < kJoints; ++j) {
    const auto& l = config_.joints[static_cast<std::size_t>(j)];
    // Range of motion (measured, and the reference while tracking).
    if (in.scope != SupervisionScope::Braking) {
      const JointRangeOfMotion rom = rangeOfMotion(j);
      const double lo = rom.lo_rad, hi = rom.hi_rad;
      const double tol = config_.rom_tolerance_rad;
      if (m.q_rad[j] < lo - tol) trip(v, SafetyRule::RangeOfMotion, SafetyAction::ControlledStop, j, m.q_rad[j], lo);
      if (m.q_rad[j] > hi + tol) trip(v, SafetyRule::RangeOfMotion, SafetyAction::ControlledStop, j, m.q_rad[j], hi);
      if (in.scope == SupervisionScope::Tracking &&
          (r.q_rad[j] < lo - kRangeRounding_rad || r.q_rad[j] > hi + kRangeRounding_rad))
        trip(v, SafetyRule::RangeOfMotion, SafetyAction::ControlledStop, j, r.q_rad[j], r.q_rad[j] < lo ? lo : hi);
    }
    // Velocity (not while braking: the controlled stop is what takes the speed out).
    if (in.scope != SupervisionScope::Braking && std::fabs(m.dq_radps[j]) > l.max_speed_radps)
      trip(v, SafetyRule::Velocity, SafetyAction::ControlledStop, j, m.dq_radps[j], l.max_speed_radps);
    // Tracking error.
    const double e = r.q_rad[j] - m.q_rad[j];
    if (std::fabs(e) > l.max_tracking_error_rad)
      trip(v, SafetyRule::TrackingError, SafetyAction::SafeStop, j, e, l.max_tracking_error_rad);
    // Interaction torque (observer).
    if (in.scope == SupervisionScope::Tracking && in.tau_h_hat_Nm != nullptr &&
        std::fabs((*in.tau_h_hat_Nm)[j]) > l.max_interaction_Nm)
      trip(v, SafetyRule::InteractionTorque, SafetyAction::Hold, j, (*in.tau_h_hat_Nm)[j], l.max_interaction_Nm);
  }

  // Torque limit: saturate and record.
  for (int j = 0; j < kJoints; ++j) {
    const double lim = config_.joints[static_cast<std::size_t>(j)].max_torque_Nm;
    if (std::fabs(in.u_Nm[j]) > lim) {
      trip(v, SafetyRule::TorqueLimit, SafetyAction::Saturate, j, in.u_Nm[j], lim);
      v.u_Nm[j] = std::copysign(lim, in.u_Nm[j]);
    }
  }
  if (v.action == SafetyAction::SafeStop || !finite(v.u_Nm)) v.u_Nm.setZero();
  return v;
}

}  // namespace ulel::session
