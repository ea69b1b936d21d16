#include "ulel/database/device_approvals.hpp"

#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/database/transaction.hpp"

namespace ulel::database {

bool DeviceApprovals::approve(const std::string& document, std::optional<std::int64_t> actor) {
  if (document.empty())
    throw ValidationError("device_config.document.invalid", {{"problem", std::string("empty")}},
                          "the device configuration to approve is empty");
  if (document.size() > kMaxDeviceDocumentBytes)
    throw ValidationError(
        "device_config.document.invalid", {{"problem", std::string("too_long")}},
        "the device configuration to approve is longer than " + std::to_string(kMaxDeviceDocumentBytes) + " bytes");
  Transaction tx(db_);
  Statement ins(db_,
                "INSERT INTO approved_device_configs (document, approved_by) VALUES (?1, ?2) "
                "ON CONFLICT (document) DO NOTHING");
  ins.bindText(1, document).bindOptionalInt64(2, actor).run();
  const bool added = db_.changes() > 0;
  if (added) {
    const std::int64_t id = db_.lastInsertRowId();
    AuditLog(db_).record(actor, audit_action::kDeviceConfigApprove, "device_config:" + std::to_string(id),
                         std::to_string(document.size()) + " bytes of canonical JSON");
  }
  tx.commit();
  return added;
}

bool DeviceApprovals::isApproved(const std::string& document) const {
  if (document.empty()) return false;
  Statement q(db_, "SELECT 1 FROM approved_device_configs WHERE document = ?1");
  q.bindText(1, document);
  return q.step();
}

std::vector<DeviceApproval> DeviceApprovals::list() const {
  std::vector<DeviceApproval> out;
  Statement q(db_, "SELECT id, document, approved_at, approved_by FROM approved_device_configs ORDER BY id");
  while (q.step()) {
    DeviceApproval a;
    a.id = q.columnInt64(0);
    a.document = q.columnText(1);
    a.approved_at = q.columnText(2);
    a.approved_by = q.columnOptionalInt64(3);
    out.push_back(std::move(a));
  }
  return out;
}

}  // namespace ulel::database
