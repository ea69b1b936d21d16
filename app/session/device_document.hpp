#pragma once
// The device file behind a session request, for the approval rule (AccessControl::requireDeviceConfig):
// a therapist may run sessions on a device file an administrator approved, and only on that one.
#include <string>

#include "session/session_request.hpp"

namespace ulel::app {

/// The canonical document of the device file request.device came from (hardware::CanDeviceConfig::document of
/// the CAN backend) when that document describes exactly request.device; "" otherwise: no device, a device given
/// without a file's document (the simulated arm's --config), or one that differs from its document.
[[nodiscard]] std::string deviceDocumentOf(const SessionRequest& request);

}  // namespace ulel::app
