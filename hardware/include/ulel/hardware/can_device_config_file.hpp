#pragma once
// The CAN side of a device configuration file: its optional "can" object. The
// rest of the file (geometry, chi, joints with the gear ratio N, K_c, torques
// and limits) is read by device_config_file.hpp and becomes the backend's
// model::DeviceConfig.
//
//   "can": {
//     "interface": "can0", "bitrate_bps": 1000000, "period_ms": 1,    // 1, 2, 5 or 10
//     "master_node": 127,
//     "heartbeat_ms": {"master": 20, "drives": 20},                   // producers
//     "timeouts_ms": {"drive_consumer": 100,  // 0x1016 on the drives: the master's heartbeat timeout
//                     "master_consumer": 100, // the master's timeout for a drive's heartbeat
//                     "sdo": 200, "lifecycle": 2000},
//     "max_missed_cycles": 3,
//     "joints": [ {"node": 1, "profile": "epos4", "direction": 1, "offset_rad": 0.0,
//                  "counts_per_rev": 16384,
//                  "reference_rad": 0.3},   // the reference pose's angle (referencing), in q_min..q_max
//                 {...}, {...} ]                                     // shoulder, elbow, wrist
//   }
//
// Every field is optional and defaults to CanopenRobotConfig's; unknown fields, wrong types and
// out-of-range values are refused with DeviceConfigError naming the field ("can.joints[1].profile ...").
// Not RT.
#include <algorithm>
#include <array>
#include <string>

#include "ulel/hardware/canopen_robot.hpp"
#include "ulel/hardware/device_config_file.hpp"

namespace ulel::hardware {

/// The control periods the CAN robot runs at, ms: the one list (device files, session requests, settings).
inline constexpr std::array<int, 4> kCanPeriodsMs{1, 2, 5, 10};
[[nodiscard]] constexpr bool isSupportedCanPeriodMs(long long ms) noexcept {
  return std::find(kCanPeriodsMs.begin(), kCanPeriodsMs.end(), ms) != kCanPeriodsMs.end();
}

struct CanDeviceConfig {
  std::string interface = "can0";
  CanopenRobotConfig robot{};  ///< robot.device: the file's device configuration
  /// The parsed file's JSON in one canonical form (keys sorted, no white space): equal for two files that say the
  /// same, whatever their layout. What an administrator approves for the therapists' sessions
  /// (database/device_approvals.hpp). Empty for the built-in default (no file).
  std::string document;
};

/// Parses the whole file's JSON text (the device part and the "can" object). Throws DeviceConfigError.
[[nodiscard]] CanDeviceConfig parseCanDeviceConfig(const std::string& json_text);
/// Reads and parses a file. Throws DeviceConfigError (with the path) on failure.
[[nodiscard]] CanDeviceConfig loadCanDeviceConfig(const std::string& path);

}  // namespace ulel::hardware
