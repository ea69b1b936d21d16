#include "audit/audit_service.hpp"

#include "ulel/database/database.hpp"

namespace ulel::app {

std::vector<AuditEntry> AuditService::list(const Actor& by, const AuditFilter& filter) {
  access_.require(by, Permission::ViewAudit);
  return database::AuditLog(db_).list(filter);
}

AuditVerification AuditService::verify(const Actor& by) {
  access_.require(by, Permission::ViewAudit);
  return database::AuditLog(db_).verify();
}

void AuditService::recordExport(const Actor& by, std::size_t entries, const std::string& where) {
  access_.require(by, Permission::ViewAudit);
  if (db_.readOnly()) return;
  database::AuditLog(db_).record(by.therapistId(), database::audit_action::kAuditExport, "audit",
                                 std::to_string(entries) + " entries to " + where);
}

void AuditService::record(const Actor& by, const std::string& action, const std::string& subject,
                          const std::string& details) {
  if (db_.readOnly()) return;
  database::AuditLog(db_).record(by.therapistId(), action, subject, details);
}

}  // namespace ulel::app
