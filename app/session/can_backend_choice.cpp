#include "session/can_backend_choice.hpp"

#include "session/session_request_error.hpp"
#include "ulel/hardware/can_device_config_file.hpp"

namespace ulel::app {

void applyCanBackendChoice(const CanBackendChoice& choice, SessionRequest& request) {
  CanRobotBackend can;
  std::optional<model::DeviceConfig> device;
  if (choice.device_config_path) {
    try {
      can.can = hardware::loadCanDeviceConfig(*choice.device_config_path);
    } catch (const hardware::DeviceConfigError& e) {
      throw SessionRequestError(SessionField::DeviceConfig, e);
    }
    device = can.can.robot.device;
  }
  if (choice.interface) {
    if (choice.interface->empty())
      throw SessionRequestError(SessionField::Interface, "session.interface.empty",
                                QT_TRANSLATE_NOOP("ulel::session", "the CAN interface must be named"));
    can.can.interface = *choice.interface;
  }
  if (choice.period_ms) {
    if (!hardware::isSupportedCanPeriodMs(*choice.period_ms))
      throw SessionRequestError(SessionField::Period, "session.period.not_supported",
                                QT_TRANSLATE_NOOP("ulel::session", "the control period must be 1, 2, 5 or 10 ms"));
    can.can.robot.period_s = static_cast<double>(*choice.period_ms) * 1e-3;
  }
  can.drives_on_sync_clock = choice.drives_on_sync_clock;
  if (device) request.device = std::move(device);
  request.backend = std::move(can);
}

}  // namespace ulel::app
