#pragma once
// What the CAN robot (canopen_robot.hpp) is configured with, and its validation.
#include <array>
#include <cstdint>

#include "ulel/hardware/canopen/drive_profile.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/types.hpp"

namespace ulel::hardware {

struct CanopenRobotConfig {
  std::array<std::uint8_t, kJoints> nodes{1, 2, 3};
  model::DeviceConfig device = model::defaultDeviceConfig();
  double counts_per_rev = 16384.0;  ///< motor encoder increments per revolution
  std::array<canopen::DriveProfile, kJoints> profiles{canopen::DriveProfile::Epos4Cst, canopen::DriveProfile::Epos4Cst,
                                                      canopen::DriveProfile::Epos4Cst};
  std::array<int, kJoints> directions{1, 1, 1};
  Vec3 offsets_rad = Vec3::Zero();  ///< joint position at increment 0
  double period_s = 1e-3;
  double bitrate_bps =
      1'000'000.0;  ///< for the bus budget: a configuration whose worst-case load exceeds 80 % is refused
  std::uint8_t master_node = 0x7F;         ///< node id the master's heartbeat uses
  std::uint16_t master_heartbeat_ms = 20;  ///< master producer period
  std::uint16_t drive_heartbeat_ms = 20;   ///< 0x1017 on each drive
  std::uint16_t drive_consumer_ms = 100;   ///< 0x1016 sub 1 on each drive: master timeout
  std::uint16_t master_consumer_ms = 100;  ///< the master's timeout for a drive's heartbeat
  std::int16_t quick_stop_option = 2;      ///< 0x605A
  /// 0x605A = 5..8 leave a drive in Quick stop active after its ramp (powered, brake released). A quick-stopped
  /// drive whose brake the engine then commands engaged is sent Disable voltage (transition 12, the brake function
  /// engages in Switch on disabled) once it has been in Quick stop active this long: at least the drive's ramp,
  /// well inside the engine's brake_engage_timeout_s. (With 1..4 the drive goes there itself after its ramp.)
  std::int64_t quick_stop_hold_ns = 100'000'000;
  std::int16_t abort_connection_option = 3;  ///< 0x6007: quick stop when the master is lost
  std::int64_t sdo_timeout_ns = 200'000'000;
  std::int64_t lifecycle_timeout_ns = 2'000'000'000;  ///< boot-up, NMT start, CiA 402 transitions
  std::int64_t tpdo_wait_ns = 0;                      ///< read(): longest wait for missing TPDOs
  int max_missed_cycles = 3;
  int max_tx_dropped_cycles = 3;  ///< consecutive write()s with dropped frames before the safe stop (TX stall)
  double velocity_filter_cutoff_hz = 50.0;
  /// The device's reference pose, rad: where the therapist places the exoskeleton to confirm the
  /// reference (referenceAtConfirmedPose()). Each angle must lie within the joint's q_min..q_max.
  Vec3 reference_pose_rad = Vec3(0.3, 1.0, 0.0);
};

/// Throws std::invalid_argument naming the field: a period outside 0.001..0.1 s, an invalid device, non-positive
/// counts or heartbeats, consumer times that do not exceed the producers', options out of range, a bad node id or
/// direction, an EPOS2 joint without a torque constant, a reference pose outside the range, a bus load over budget.
void validateCanopenRobotConfig(const CanopenRobotConfig& config);

}  // namespace ulel::hardware
