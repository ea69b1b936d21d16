#include "session/session_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cli/cli_support.hpp"
#include "cli/controller_factory.hpp"
#include "ulel/angles.hpp"
#include "ulel/joints.hpp"
#include "ulel/model/dynamics.hpp"
#include "ulel/model/nominal_model.hpp"
#include "ulel/protocols/protocol_error.hpp"
#include "ulel/protocols/validation.hpp"

namespace ulel::app {
namespace {

protocols::PatientRange patientRange(const database::Patient& patient) {
  protocols::PatientRange r;
  for (size_t j = 0; j < kJoints; ++j) {
    const auto& pr = patient.data.prescribed_range[j];
    if (pr) r.joints[j] = protocols::JointRange{pr->min_rad, pr->max_rad};
  }
  return r;
}

/// Largest |G_arm(q)| per joint over the device's range (a coarse grid is enough: G is smooth).
Vec3 peakArmGravity(const model::DeviceConfig& device, const Chi& arm_chi) {
  Vec3 peak = Vec3::Zero();
  constexpr int n = 12;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b)
      for (int c = 0; c <= n; ++c) {
        const int idx[3] = {a, b, c};
        Vec3 q;
        for (size_t j = 0; j < kJoints; ++j) {
          const auto& s = device.joints[j];
          q[static_cast<int>(j)] = s.q_min_rad + (s.q_max_rad - s.q_min_rad) * idx[j] / n;
        }
        peak = peak.cwiseMax(model::gravityVector(device.geometry, arm_chi, q).cwiseAbs());
      }
  return peak;
}

/// The spasm rule for this patient: thresholds from the sensitivity, the expected arm
/// torque from the anthropometry; without it, no expected torque and every threshold
/// raised by the peak arm gravity of a large patient (1.95 m, 110 kg).
session::SpasmDetectionConfig spasmDetection(const model::DeviceConfig& device, session::SpasmSensitivity sensitivity,
                                             const std::optional<Chi>& expected_arm_chi) {
  session::SpasmDetectionConfig c;
  c.enabled = true;
  c.geometry = device.geometry;
  c.threshold_Nm = session::spasmThresholds_Nm(sensitivity);
  if (expected_arm_chi) {
    c.arm_chi = *expected_arm_chi;
  } else {
    const Chi large = sim::armBaseParameters(device.geometry, sim::HumanArmConfig::fromAnthropometry(1.95, 110.0));
    c.threshold_Nm += peakArmGravity(device, large);
  }
  return c;
}

/// The arm must start where the supervisor lets the session move it: inside the limit
/// switches less the safety margin, and inside the patient's prescribed range.
void checkStartPose(const Vec3& q0_rad, const model::DeviceConfig& device, const database::PatientData& d) {
  const session::SafetyConfig rom = session::SafetyConfig::fromDevice(device);
  for (size_t j = 0; j < kJoints; ++j) {
    double lo = rom.joints[j].device_min_rad, hi = rom.joints[j].device_max_rad;
    const auto& pr = d.prescribed_range[j];
    if (pr) {
      lo = std::max(lo, pr->min_rad);
      hi = std::min(hi, pr->max_rad);
    }
    const double q = q0_rad[static_cast<int>(j)];
    if (!(q >= lo && q <= hi)) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "the arm's start pose: %s %.1f° is outside %.1f° to %.1f°, the range the session may use (the "
                    "limit switches %.1f° to %.1f° less the safety margin%s)",
                    kJointNames[j].data(), radToDeg(q), radToDeg(lo), radToDeg(hi),
                    radToDeg(device.joints[j].q_min_rad), radToDeg(device.joints[j].q_max_rad),
                    pr ? ", and the patient's prescribed range" : "");
      throw UsageError(buf);
    }
  }
}
}  // namespace

SessionSetup buildSimulatedSession(const database::Patient& patient, const protocols::Prescription& prescription,
                                   const SessionOptions& options) {
  if (patient.archived()) {  // the schema refuses the session row too; this says why, before anything is built
    throw UsageError("patient " + patient.data.identifier + " is archived (since " + *patient.archived_at +
                     "): no session can be started; 'ulel patient restore --patient " + patient.data.identifier +
                     "' makes the patient active again");
  }
  SessionSetup s;
  s.prescription = prescription;
  const protocols::PatientRange range = patientRange(patient);
  const auto issues = protocols::validate(prescription, options.device, range);
  if (!issues.empty()) {
    std::string msg =
        "protocol \"" + prescription.id + "\" is not acceptable for patient " + patient.data.identifier + ":";
    for (const auto& i : issues) msg += "\n  " + i.message;
    throw UsageError(msg);
  }

  // The arm the clinic expects (patient data) and the arm the plant simulates.
  const auto& d = patient.data;
  std::optional<sim::HumanArmConfig> expected;
  if (d.height_m && d.mass_kg) {
    try {
      expected = sim::HumanArmConfig::fromAnthropometry(*d.height_m, *d.mass_kg);
    } catch (const std::invalid_argument&) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "patient %s (%.2f m, %.1f kg) is outside what the simulated arm models (height 1.0 to 2.5 m, "
                    "mass 20 to 250 kg); give --subject to simulate another arm",
                    d.identifier.c_str(), *d.height_m, *d.mass_kg);
      throw UsageError(buf);
    }
  }
  if (options.subject) {
    try {
      s.simulated_arm = sim::parseSubject(*options.subject);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--subject: ") + e.what());
    }
  } else {
    s.simulated_arm = expected;
  }
  if (options.spasticity_gain_Nmsprad != 0.0) {
    if (!(options.spasticity_gain_Nmsprad > 0.0) || !std::isfinite(options.spasticity_gain_Nmsprad))
      throw UsageError("--spasticity must be a positive gain in N·m·s/rad");
    if (!s.simulated_arm)
      throw UsageError("--spasticity needs a simulated arm (--subject, or the patient's height and mass)");
    s.simulated_arm->reflex_gain_Nmsprad = Vec3::Constant(options.spasticity_gain_Nmsprad);
  }
  if (expected) s.expected_arm_chi = sim::armBaseParameters(options.device.geometry, *expected);

  // The simulated robot, parked where the arm starts.
  hardware::SimulatedRobotConfig rc;
  rc.plant.device = options.device;
  rc.plant.arm = s.simulated_arm;
  rc.plant.seed = options.seed;
  rc.plant.spasms = options.spasms;
  rc.fail_activation = options.fail_activation;
  if (options.spasms.count > 0 && !s.simulated_arm)
    throw UsageError("--spasm needs a simulated arm (--subject, or the patient's height and mass)");
  rc.q0_rad = options.start_pose_rad.value_or(prescription.rest_pose_rad);
  checkStartPose(rc.q0_rad, options.device, d);
  try {
    s.robot = std::make_unique<hardware::SimulatedRobot>(rc);
    s.trajectory = std::make_unique<protocols::ProtocolTrajectory>(prescription, rc.q0_rad, options.device, range);
  } catch (const protocols::ProtocolError& e) {
    throw UsageError(e);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }

  s.controller = makeController(prescription.controller, model::NominalModel::fromDevice(options.device));
  s.observer_defaulted = prescription.observer == "none";
  s.observer_name = s.observer_defaulted ? options.device.default_observer : prescription.observer;
  s.observer = makeObserver(s.observer_name, options.device, rc.plant.encoder_counts_per_rev);
  if (!s.observer) throw UsageError("the device's default_observer must name an observer, not \"none\"");

  // Safety: device ROM, the patient's own range, and an interaction limit above the
  // expected weight of the patient's arm (the observer sees that weight too).
  s.safety = session::SafetyConfig::fromDevice(options.device);
  const Vec3 arm_load = s.expected_arm_chi ? peakArmGravity(options.device, *s.expected_arm_chi) : Vec3::Zero();
  for (size_t j = 0; j < kJoints; ++j) {
    auto& lim = s.safety.joints[j];
    if (const auto& pr = d.prescribed_range[j]) {
      lim.patient_min_rad = std::max(lim.device_min_rad, pr->min_rad);
      lim.patient_max_rad = std::min(lim.device_max_rad, pr->max_rad);
    }
    lim.max_interaction_Nm += arm_load[static_cast<int>(j)];
  }
  // The simulated robot advances one period per write, in step with the engine, so a late
  // wake-up only delays the simulation: its deadline watchdog allows 50 ms (or 100 overruns
  // in a row) instead of the 5 ms a real drive needs. Machines like CI's virtual ones see
  // wake-ups several milliseconds late.
  s.safety.spasm = spasmDetection(options.device, d.spasm_sensitivity, s.expected_arm_chi);
  s.safety.max_lateness_s = 0.05;
  s.safety.max_consecutive_overruns = 100;
  if (auto problem = session::validate(s.safety)) throw UsageError("safety configuration: " + *problem);

  // The device's longest session, ramps and pre-checks included (the engine enforces it again).
  if (const double total_s = s.trajectory->duration(); !(total_s <= options.device.max_session_s)) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "protocol \"%s\" would last %.0f s (%.1f min) from this start pose, longer than the device's "
                  "maximum session length of %.0f s (%.1f min)",
                  prescription.id.c_str(), total_s, total_s / 60.0, options.device.max_session_s,
                  options.device.max_session_s / 60.0);
    throw UsageError(buf);
  }
  s.plan = session::SessionPlan::fromProtocol(*s.trajectory);
  for (size_t j = 0; j < kJoints; ++j) {
    const auto& m = prescription.joints[j];
    s.fit_reference_rad[static_cast<int>(j)] =
        m ? 0.5 * (m->min_rad + m->max_rad) : prescription.rest_pose_rad[static_cast<int>(j)];
  }
  return s;
}

}  // namespace ulel::app
