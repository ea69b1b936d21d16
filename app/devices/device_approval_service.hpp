#pragma once
// The device configurations of the station as a service for every front end: approving the
// station's robot's device file (Settings), the approvals, and which configurations the
// recorded sessions ran on (the device configurations page). Every call needs
// ManageDeviceConfig; refusals are AccessDenied (audited), the session layer's error for a
// device file that does not load or a period that is not 1, 2, 5 or 10 ms, or
// database::DatabaseError. Nothing is written on any refusal.
#include <QString>
#include <cstdint>
#include <string>
#include <vector>

#include "access/access_control.hpp"
#include "session/can_backend_choice.hpp"
#include "ulel/database/device_approvals.hpp"

namespace ulel::database {
class Database;
}

namespace ulel::app {

using DeviceApproval = database::DeviceApproval;

/// The sessions recorded on one device configuration.
struct DeviceConfigSessions {
  std::string json;  ///< the configuration as stored with the sessions
  std::int64_t sessions = 0;
  QString first_used;  ///< ISO-8601 UTC
  QString last_used;
};

class DeviceApprovalService {
 public:
  DeviceApprovalService(database::Database& db, AccessControl& access) : db_(db), access_(access) {}

  /// Loads the station's robot's device file as a session will (applyCanBackendChoice: the
  /// failing field named, the period checked) and approves its document for every account that
  /// may run sessions ('device_config.approve' when new). A choice without a device file
  /// approves nothing. Returns the approved document ("" for none).
  std::string approveStationRobot(const Actor& by, const CanBackendChoice& choice);
  /// Approves a device file's canonical document (hardware::CanDeviceConfig::document).
  void approve(const Actor& by, const std::string& document);
  /// Every approval, oldest first.
  [[nodiscard]] std::vector<DeviceApproval> approvals(const Actor& by);
  /// The configurations the sessions ran on, by first use.
  [[nodiscard]] std::vector<DeviceConfigSessions> sessionsByConfig(const Actor& by);

 private:
  database::Database& db_;
  AccessControl& access_;
};

}  // namespace ulel::app
