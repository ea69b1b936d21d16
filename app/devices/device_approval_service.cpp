#include "devices/device_approval_service.hpp"

#include "session/device_document.hpp"
#include "session/session_request.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/statement.hpp"

namespace ulel::app {

std::string DeviceApprovalService::approveStationRobot(const Actor& by, const CanBackendChoice& choice) {
  access_.require(by, Permission::ManageDeviceConfig);
  SessionRequest probe;
  applyCanBackendChoice(choice, probe);
  const std::string document = deviceDocumentOf(probe);
  if (!document.empty()) access_.approveDeviceConfig(by, document);
  return document;
}

void DeviceApprovalService::approve(const Actor& by, const std::string& document) {
  access_.approveDeviceConfig(by, document);
}

std::vector<DeviceApproval> DeviceApprovalService::approvals(const Actor& by) {
  access_.require(by, Permission::ManageDeviceConfig);
  return database::DeviceApprovals(db_).list();
}

std::vector<DeviceConfigSessions> DeviceApprovalService::sessionsByConfig(const Actor& by) {
  access_.require(by, Permission::ManageDeviceConfig);
  std::vector<DeviceConfigSessions> rows;
  database::Statement q(db_,
                        "SELECT device_config_json, COUNT(*), MIN(started_at), MAX(started_at) FROM sessions "
                        "GROUP BY device_config_json ORDER BY MIN(started_at)");
  while (q.step()) {
    DeviceConfigSessions r;
    r.json = q.columnText(0);
    r.sessions = q.columnInt64(1);
    r.first_used = QString::fromStdString(q.columnText(2));
    r.last_used = QString::fromStdString(q.columnText(3));
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace ulel::app
