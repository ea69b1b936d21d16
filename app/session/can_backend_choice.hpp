#pragma once
// The real robot a front end chose, as typed: the CAN interface, the device configuration file and
// the control period, each optional. One function turns it into the SessionRequest's CanRobotBackend
// (and its device), for every front end: the CLI's `session run --backend canopen --interface IF
// --device-config FILE --period-ms N` (cli/session_can_options.cpp) and the GUI's station robot
// (gui/station.hpp, StationRobot). Not RT.
#include <optional>
#include <string>

#include "session/session_request.hpp"

namespace ulel::app {

struct CanBackendChoice {
  std::optional<std::string> interface;           ///< default: the device file's "can.interface", else can0
  std::optional<std::string> device_config_path;  ///< a device configuration file with its "can" object
  std::optional<long long> period_ms;             ///< 1, 2, 5 or 10; default: the file's, else 1
  bool drives_on_sync_clock = false;              ///< CanRobotBackend::drives_on_sync_clock
};

/// Fills request.backend (CanRobotBackend) and, with a device file, request.device (the service then
/// checks ManageDeviceConfig). Throws SessionRequestError: an empty interface, a period other than 1, 2, 5,
/// 10 ms, a device file that does not load (the failing field named). `request` is unchanged then.
void applyCanBackendChoice(const CanBackendChoice& choice, SessionRequest& request);

}  // namespace ulel::app
