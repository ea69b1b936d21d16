#pragma once
// What a front end asks the SessionService for: who runs which protocol for which
// patient, on which backend, in which clock mode, recorded how. Plain data, built
// by the CLI from its options or by the GUI from its dialogs; the service
// validates all of it (session_service.hpp).
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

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

/// The robot a session drives. One alternative today; a CANopen robot is the next one.
using BackendChoice = std::variant<SimulatedArmBackend>;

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
};

}  // namespace ulel::app
