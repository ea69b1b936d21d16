#pragma once
// One call from a CAN interface name to the CANopen backend: opens the raw CAN
// socket with exactly the COB-IDs the master receives (each drive's SDO
// response, TPDO1, heartbeat and EMCY) and the default error-frame classes, and
// builds the CanopenRobot on it. What a CAN session and the vcan tests use.
// Not RT.
#include <memory>
#include <string>

#include "ulel/hardware/can_device_config_file.hpp"
#include "ulel/hardware/canopen_robot.hpp"

namespace ulel::hardware {

/// The COB-IDs the master receives for `config.nodes`.
[[nodiscard]] std::vector<std::uint32_t> masterCobIds(const CanopenRobotConfig& config);

/// Throws can::CanTransportError naming the step ("AF_CAN is not available in this kernel", "no CAN
/// interface 'can0'", ...) or std::invalid_argument naming the configuration field (bus budget, ...).
[[nodiscard]] std::unique_ptr<CanopenRobot> openCanopenRobot(const std::string& interface,
                                                             const CanopenRobotConfig& config);

/// The same from a device configuration file's contents (can_device_config_file.hpp): its interface,
/// unless `interface_override` is not empty, and its period, unless `period_override_s` > 0.
[[nodiscard]] std::unique_ptr<CanopenRobot> openCanopenRobot(const CanDeviceConfig& file,
                                                             const std::string& interface_override = {},
                                                             double period_override_s = 0.0);

}  // namespace ulel::hardware
