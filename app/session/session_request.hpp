#pragma once
// What a front end asks the SessionService for: who runs which protocol for which
// patient, on which backend, in which clock mode, recorded how. Plain data, built
// by the CLI from its options or by the GUI from its dialogs; the service
// validates all of it (session_service.hpp).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <variant>

#include "ulel/database/record_clock.hpp"
#include "ulel/hardware/can/socketcan_transport.hpp"
#include "ulel/hardware/can_device_config_file.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/session/session_engine.hpp"
#include "ulel/sim/spasm_injection.hpp"
#include "ulel/types.hpp"

namespace ulel::app {

/// The simulated robot carrying a simulated arm (hardware::SimulatedRobot around the core plant).
struct SimulatedArmBackend {
  /// The simulated arm: "none", "A", "B" or "H,M" (height m, mass kg). nullopt: the patient's
  /// height and mass if both are known, else no arm.
  std::optional<std::string> subject;
  double spasticity_gain_Nmsprad = 0.0;  ///< stretch-reflex gain of the simulated arm (all joints); 0: none
  std::optional<Vec3> start_pose_rad;    ///< where the simulated arm starts; default: the protocol's rest pose
  std::uint64_t seed = 1;                ///< seed of the simulated plant
  sim::SpasmSchedule spasms;             ///< spasms the simulated arm makes
  /// Fault injection (tests, training): the simulated drives refuse to activate.
  bool fail_activation = false;
};

/// The real robot: three CiA 402 drives over SocketCAN (hardware::CanopenRobot, canopen_robot_factory.hpp).
/// The session's device configuration (SessionRequest::device, or the default) replaces can.robot.device:
/// one device description drives the model, the safety limits and the drives' scaling.
struct CanRobotBackend {
  hardware::CanDeviceConfig can;  ///< interface, period, nodes, profiles, timeouts (the file's "can" object)
  /// The drives on the bus step their plant per SYNC (`ulel drives simulate --sync-clock`, or
  /// SimulatedDrivesConfig::sync_clock): only then may the session run in ClockMode::Lockstep. Real
  /// drives run on their own clock and need ClockMode::WallClock (the service refuses Lockstep).
  bool drives_on_sync_clock = false;
  /// The therapist has placed the exoskeleton at the device's reference pose (can.robot.reference_pose_rad)
  /// and confirms it: the service references the drives (homing on the current position) before the session.
  /// false: the drives must be referenced already (robot_referencing.hpp), or the session is refused.
  bool confirm_reference_pose = false;
  /// Opens the bus the master uses. Empty: SocketCAN on can.interface with the master's COB-ID filter
  /// (openCanopenRobot). Tests hand over one end of a socketpair here.
  std::function<hardware::can::SocketCanTransport()> open_bus;
};

/// The robot a session drives.
using BackendChoice = std::variant<SimulatedArmBackend, CanRobotBackend>;

/// How the session's time series is stored.
struct RecordingOptions {
  bool lossless = false;  ///< every 1 kHz sample (default: every 10th, 100 Hz)
  bool float64 = false;   ///< bit-exact float64 samples (default float32)
};

struct SessionRequest {
  std::string patient_identifier;  ///< as typed (normalized by the service)
  std::string protocol_id;
  BackendChoice backend = SimulatedArmBackend{};
  /// Lockstep: as fast as the CPU allows, deterministic. WallClock: paced at 1 kHz.
  session::ClockMode clock = session::ClockMode::Lockstep;
  RecordingOptions recording;
  /// A device configuration other than the built-in default (needs ManageDeviceConfig).
  std::optional<model::DeviceConfig> device;
  /// The wall clock of the stored started_at and ended_at (database/record_clock.hpp); empty: the
  /// system clock. The session itself runs now, in full, whatever this says: the demo clinic's
  /// history uses a clock that runs weeks behind. Never ahead of the system clock (refused).
  database::RecordClock record_clock;
};

}  // namespace ulel::app
