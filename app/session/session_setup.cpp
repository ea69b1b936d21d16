#include "session/session_setup.hpp"

#include <QLocale>
#include <algorithm>
#include <cmath>

#include "session/controller_factory.hpp"
#include "session/session_request_error.hpp"
#include "text/error_text.hpp"
#include "text/joint_text.hpp"
#include "text/local_format.hpp"
#include "ulel/angles.hpp"
#include "ulel/joints.hpp"
#include "ulel/model/dynamics.hpp"
#include "ulel/model/nominal_model.hpp"
#include "ulel/protocols/protocol_error.hpp"
#include "ulel/protocols/validation.hpp"

namespace ulel::app {
namespace {

protocols::PatientRange patientRange(const database::Patient& patient) {
  return protocols::patientRangeFrom(patient.data.prescribed_range);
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
      throw SessionRequestError(
          SessionField::StartPose, "session.start_pose.outside_range",
          pr ? QT_TRANSLATE_NOOP("ulel::session",
                                 "the arm's start pose: %1 %2° is outside %3° to %4°, the range the session may use "
                                 "(the limit switches %5° to %6° less the safety margin, and the "
                                 "patient's prescribed range)")
             : QT_TRANSLATE_NOOP("ulel::session",
                                 "the arm's start pose: %1 %2° is outside %3° to %4°, the range the session may use "
                                 "(the limit switches %5° to %6° less the safety margin)"),
          {jointLabel(static_cast<int>(j)), degreesText(q), degreesText(lo), degreesText(hi),
           degreesText(device.joints[j].q_min_rad), degreesText(device.joints[j].q_max_rad)});
    }
  }
}
[[noreturn]] void throwCannotBuild(const std::invalid_argument& e) {
  throw SessionRequestError(SessionField::None, "session.build.invalid",
                            QT_TRANSLATE_NOOP("ulel::session", "the session cannot be built: %1"),
                            {QString::fromUtf8(e.what())});
}

[[noreturn]] void throwUnsafe(const std::string& problem) {
  throw SessionRequestError(SessionField::None, "session.safety.invalid",
                            QT_TRANSLATE_NOOP("ulel::session", "safety configuration: %1"),
                            {QString::fromStdString(problem)});
}

void refuseArchived(const database::Patient& patient) {
  if (patient.archived()) {  // the schema refuses the session row too; this says why, before anything is built
    throw SessionRequestError(SessionField::Patient, "session.patient.archived",
                              QT_TRANSLATE_NOOP("ulel::session",
                                                "patient %1 is archived (since %2): no session can be started "
                                                "until the patient is restored"),
                              {QString::fromStdString(patient.data.identifier), localDateTime(*patient.archived_at)});
  }
}

void validateProtocol(const protocols::Prescription& prescription, const model::DeviceConfig& device,
                      const database::Patient& patient) {
  const auto issues = protocols::validate(prescription, device, patientRange(patient));
  if (!issues.empty()) {
    QString details;  // each issue in the user's language (its code), as text/error_text.hpp shows it
    for (const auto& i : issues) details += QStringLiteral("\n  ") + errorText(i.code, i.params, i.message);
    throw SessionRequestError(
        SessionField::Protocol, "session.protocol.not_acceptable",
        QT_TRANSLATE_NOOP("ulel::session", "protocol \"%1\" is not acceptable for patient %2:%3"),
        {QString::fromStdString(prescription.id), QString::fromStdString(patient.data.identifier), details});
  }
}

/// The arm the clinic expects, from the patient's height and mass (nullopt when either is unknown).
std::optional<sim::HumanArmConfig> expectedArm(const database::PatientData& d) {
  if (!(d.height_m && d.mass_kg)) return std::nullopt;
  try {
    return sim::HumanArmConfig::fromAnthropometry(*d.height_m, *d.mass_kg);
  } catch (const std::invalid_argument&) {
    const QLocale locale;
    throw SessionRequestError(
        SessionField::Subject, "session.subject.patient_outside_model",
        QT_TRANSLATE_NOOP("ulel::session",
                          "patient %1 (%2 m, %3 kg) is outside what the simulated arm models (height 1.0 to "
                          "2.5 m, mass 20 to 250 kg); choose another simulated arm"),
        {QString::fromStdString(d.identifier), locale.toString(*d.height_m, 'f', 2),
         locale.toString(*d.mass_kg, 'f', 1)});
  }
}

/// Controller, observer and safety configuration: what does not depend on the robot or the start pose.
void buildControl(SessionSetup& s, const database::Patient& patient, const model::DeviceConfig& device,
                  double encoder_counts_per_rev) {
  const auto& d = patient.data;
  s.controller = makeController(s.prescription.controller, model::NominalModel::fromDevice(device));
  s.observer_defaulted = s.prescription.observer == "none";
  s.observer_name = s.observer_defaulted ? device.default_observer : s.prescription.observer;
  s.observer = makeObserver(s.observer_name, device, encoder_counts_per_rev);
  if (!s.observer)
    throw SessionRequestError(
        SessionField::DeviceConfig, "session.device.default_observer_none",
        QT_TRANSLATE_NOOP("ulel::session", "the device's default_observer must name an observer, not \"none\""));

  // Safety: device ROM, the patient's own range, and an interaction limit above the
  // expected weight of the patient's arm (the observer sees that weight too).
  s.safety = session::SafetyConfig::fromDevice(device);
  // The reference never leaves the range (the plan is validated inside it, and a stop decelerates
  // inside it); the measured arm lags or leads the reference by a fraction of a degree (tracking at a
  // turning point, the sag as the brakes release), so the range-of-motion rule trips only once the
  // measured arm is kRomTrackingTolerance_rad past the edge (SAFETY.md, Range of motion).
  s.safety.rom_tolerance_rad = kRomTrackingTolerance_rad;
  const Vec3 arm_load = s.expected_arm_chi ? peakArmGravity(device, *s.expected_arm_chi) : Vec3::Zero();
  for (size_t j = 0; j < kJoints; ++j) {
    auto& lim = s.safety.joints[j];
    if (const auto& pr = d.prescribed_range[j]) {
      lim.patient_min_rad = std::max(lim.device_min_rad, pr->min_rad);
      lim.patient_max_rad = std::min(lim.device_max_rad, pr->max_rad);
    }
    lim.max_interaction_Nm += arm_load[static_cast<int>(j)];
  }
  s.safety.spasm = spasmDetection(device, d.spasm_sensitivity, s.expected_arm_chi);
}

}  // namespace

void planFromPose(SessionSetup& s, const database::Patient& patient, const model::DeviceConfig& device,
                  const Vec3& q0_rad) {
  checkStartPose(q0_rad, device, patient.data);
  try {
    s.trajectory =
        std::make_unique<protocols::ProtocolTrajectory>(s.prescription, q0_rad, device, patientRange(patient));
  } catch (const protocols::ProtocolError& e) {
    throw SessionRequestError(SessionField::Protocol, e);
  } catch (const std::invalid_argument& e) {  // the core's English detail
    throwCannotBuild(e);
  }
  // The device's longest session, ramps and pre-checks included (the engine enforces it again).
  if (const double total_s = s.trajectory->duration(); !(total_s <= device.max_session_s)) {
    const QLocale locale;
    throw SessionRequestError(
        SessionField::Protocol, "session.protocol.too_long",
        QT_TRANSLATE_NOOP("ulel::session",
                          "protocol \"%1\" would last %2 s (%3 min) from this start pose, longer than the device's "
                          "maximum session length of %4 s (%5 min)"),
        {QString::fromStdString(s.prescription.id), locale.toString(total_s, 'f', 0),
         locale.toString(total_s / 60.0, 'f', 1), locale.toString(device.max_session_s, 'f', 0),
         locale.toString(device.max_session_s / 60.0, 'f', 1)});
  }
  s.plan = session::SessionPlan::fromProtocol(*s.trajectory);
  for (size_t j = 0; j < kJoints; ++j) {
    const auto& m = s.prescription.joints[j];
    s.fit_reference_rad[static_cast<int>(j)] =
        m ? 0.5 * (m->min_rad + m->max_rad) : s.prescription.rest_pose_rad[static_cast<int>(j)];
  }
}

SessionSetup buildSimulatedSession(const database::Patient& patient, const protocols::Prescription& prescription,
                                   const SessionOptions& options) {
  refuseArchived(patient);
  SessionSetup s;
  s.prescription = prescription;
  validateProtocol(prescription, options.device, patient);

  // The arm the clinic expects (patient data) and the arm the plant simulates.
  const std::optional<sim::HumanArmConfig> expected = expectedArm(patient.data);
  if (options.subject) {
    try {
      s.simulated_arm = sim::parseSubject(*options.subject);
    } catch (const std::invalid_argument& e) {
      throw SessionRequestError(SessionField::Subject, "session.subject.invalid",
                                QT_TRANSLATE_NOOP("ulel::session", "the simulated arm: %1"),
                                {QString::fromUtf8(e.what())});
    }
  } else {
    s.simulated_arm = expected;
  }
  if (options.spasticity_gain_Nmsprad != 0.0) {
    if (!(options.spasticity_gain_Nmsprad > 0.0) || !std::isfinite(options.spasticity_gain_Nmsprad))
      throw SessionRequestError(SessionField::Spasticity, "session.spasticity.not_positive",
                                QT_TRANSLATE_NOOP("ulel::session", "the spasticity gain must be positive (N·m·s/rad)"));
    if (!s.simulated_arm)
      throw SessionRequestError(
          SessionField::Spasticity, "session.spasticity.needs_arm",
          QT_TRANSLATE_NOOP(
              "ulel::session",
              "the spasticity gain needs a simulated arm (one chosen, or the patient's height and mass)"));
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
    throw SessionRequestError(
        SessionField::Spasms, "session.spasms.needs_arm",
        QT_TRANSLATE_NOOP("ulel::session",
                          "spasms need a simulated arm (one chosen, or the patient's height and mass)"));
  rc.q0_rad = options.start_pose_rad.value_or(prescription.rest_pose_rad);
  planFromPose(s, patient, options.device, rc.q0_rad);
  try {
    s.robot = std::make_unique<hardware::SimulatedRobot>(rc);
  } catch (const std::invalid_argument& e) {  // the core's English detail
    throwCannotBuild(e);
  }
  buildControl(s, patient, options.device, rc.plant.encoder_counts_per_rev);
  // The simulated robot advances one period per write, in step with the engine, so a late
  // wake-up only delays the simulation: its deadline watchdog allows 50 ms (or 100 overruns
  // in a row) instead of the 5 ms a real drive needs. Machines like CI's virtual ones see
  // wake-ups several milliseconds late.
  s.safety.max_lateness_s = 0.05;
  s.safety.max_consecutive_overruns = 100;
  if (auto problem = session::validate(s.safety)) throwUnsafe(*problem);
  return s;
}

SessionSetup buildRobotSession(const database::Patient& patient, const protocols::Prescription& prescription,
                               const model::DeviceConfig& device, double encoder_counts_per_rev) {
  refuseArchived(patient);
  SessionSetup s;
  s.prescription = prescription;
  validateProtocol(prescription, device, patient);
  if (const auto expected = expectedArm(patient.data))
    s.expected_arm_chi = sim::armBaseParameters(device.geometry, *expected);
  buildControl(s, patient, device, encoder_counts_per_rev);
  // A real drive holds the last command over a late cycle: the default watchdog (5 ms, 10 overruns).
  if (auto problem = session::validate(s.safety)) throwUnsafe(*problem);
  return s;
}

SessionOptions simulatedOptions(const SimulatedArmBackend& arm, const model::DeviceConfig& device) {
  SessionOptions o;
  o.device = device;
  o.subject = arm.subject;
  o.spasticity_gain_Nmsprad = arm.spasticity_gain_Nmsprad;
  o.start_pose_rad = arm.start_pose_rad;
  o.seed = arm.seed;
  o.spasms = arm.spasms;
  o.fail_activation = arm.fail_activation;
  return o;
}

}  // namespace ulel::app
