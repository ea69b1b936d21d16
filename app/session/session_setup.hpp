#pragma once
// Everything one therapy session needs, wired together from a patient, a stored
// protocol and the run options: the simulated robot (the real one is the
// service's: session_service.hpp), the controller and
// observer the protocol names, the protocol trajectory from where the arm is,
// the safety configuration (device and patient ranges), and the plan. Building
// it validates everything; nothing is stored until it succeeds.
//
// A clinical session always runs an interaction observer: a protocol whose
// observer is "none" gets the device's default_observer (device configuration),
// since spasm protection and the passive-resistance fit need tau_h. The spasm
// rule is always on, with the patient's sensitivity and the expected arm torque
// from the patient's height and mass (SAFETY.md).
#include <memory>
#include <optional>
#include <string>

#include "session/session_request.hpp"
#include "ulel/control/controller.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/hardware/simulated_robot.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/observe/observer.hpp"
#include "ulel/protocols/prescription.hpp"
#include "ulel/protocols/trajectory.hpp"
#include "ulel/session/safety_supervisor.hpp"
#include "ulel/session/session_plan.hpp"
#include "ulel/sim/human_arm.hpp"

namespace ulel::app {

/// How far the measured arm may pass the range of motion before the range rule trips (1°, in rad):
/// the sessions' SafetyConfig::rom_tolerance_rad. The reference itself gets none.
inline constexpr double kRomTrackingTolerance_rad = 0.017453292519943295;

struct SessionOptions {
  model::DeviceConfig device = model::defaultDeviceConfig();
  /// The simulated arm. nullopt: use the patient's height and mass if both are known.
  std::optional<std::string> subject;
  double spasticity_gain_Nmsprad = 0.0;  ///< stretch-reflex gain of the simulated arm (all joints)
  std::optional<Vec3> start_pose_rad;    ///< where the simulated arm starts; default: the rest pose
  std::uint64_t seed = 1;
  sim::SpasmSchedule spasms;     ///< spasms the simulated arm makes (--spasm)
  bool fail_activation = false;  ///< fault injection: the simulated drives refuse to activate
};

/// The options of a request's simulated arm on `device` (the service and the GUI's pre-check build
/// the same session from them).
[[nodiscard]] SessionOptions simulatedOptions(const SimulatedArmBackend& arm, const model::DeviceConfig& device);

struct SessionSetup {
  protocols::Prescription prescription;
  std::optional<sim::HumanArmConfig> simulated_arm;  ///< what the plant carries
  std::optional<Chi> expected_arm_chi;               ///< what the clinic knows (patient anthropometry)
  std::unique_ptr<session::RobotBackend> robot;  ///< the simulated robot (buildSimulatedSession); the real one: nullptr
  std::unique_ptr<control::Controller> controller;
  std::unique_ptr<observe::InteractionObserver> observer;
  std::string observer_name;        ///< the observer that runs (the protocol's, or the device default)
  bool observer_defaulted = false;  ///< the protocol names none: the device's default_observer runs
  std::unique_ptr<protocols::ProtocolTrajectory> trajectory;
  session::SafetyConfig safety;
  session::SessionPlan plan;
  Vec3 fit_reference_rad = Vec3::Zero();  ///< q0 of the passive-resistance fit (centre of each motion)
};

/// Throws SessionRequestError naming the problem (an archived patient, protocol outside the device or
/// patient range, bad subject, ...). Nothing is written anywhere.
[[nodiscard]] SessionSetup buildSimulatedSession(const database::Patient& patient,
                                                 const protocols::Prescription& prescription,
                                                 const SessionOptions& options);

/// The real robot's session, without the robot and the trajectory: the protocol checked against the
/// device and the patient, controller, observer (at the drives' encoder resolution), safety with the
/// real drive's deadline watchdog. The trajectory starts where the robot is: planFromPose() with the
/// pose it measures once active. Throws SessionRequestError. Nothing is written anywhere.
[[nodiscard]] SessionSetup buildRobotSession(const database::Patient& patient,
                                             const protocols::Prescription& prescription,
                                             const model::DeviceConfig& device, double encoder_counts_per_rev);

/// The protocol trajectory from q0_rad (the simulated arm's start pose, or the pose the real robot
/// measured), its plan and the passive-resistance fit reference. Throws SessionRequestError when the pose is
/// outside what the session may use (device range less the safety margin, the patient's range) or the
/// session would exceed the device's maximum length.
void planFromPose(SessionSetup& setup, const database::Patient& patient, const model::DeviceConfig& device,
                  const Vec3& q0_rad);

}  // namespace ulel::app
