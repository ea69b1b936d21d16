#include "session/device_document.hpp"

#include <variant>

#include "ulel/hardware/device_config_file.hpp"

namespace ulel::app {

std::string deviceDocumentOf(const SessionRequest& request) {
  if (!request.device) return {};
  const auto* can = std::get_if<CanRobotBackend>(&request.backend);
  if (can == nullptr || can->can.document.empty()) return {};
  try {
    // The model the document describes must be the one the session runs on (its CAN side travels with it).
    if (hardware::serializeDeviceConfig(hardware::parseDeviceConfig(can->can.document)) !=
        hardware::serializeDeviceConfig(*request.device))
      return {};
  } catch (const hardware::DeviceConfigError&) {
    return {};
  }
  return can->can.document;
}

}  // namespace ulel::app
