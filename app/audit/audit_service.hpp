#pragma once
// The audit trail as a service for every front end: list, verify the hash chain, record an
// export, and the rows the front ends write themselves (a discarded draft at a log-off, a
// report viewed). Reading needs ViewAudit; refusals are AccessDenied (audited as
// 'access.denied'), or database::ValidationError for a malformed filter.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "access/access_control.hpp"
#include "ulel/database/audit.hpp"

namespace ulel::database {
class Database;
}

namespace ulel::app {

// The audit records, for the front ends (which include no ulel/database/ header).
using AuditEntry = database::AuditEntry;
using AuditFilter = database::AuditFilter;
using AuditVerification = database::AuditVerification;
namespace audit_action = database::audit_action;

class AuditService {
 public:
  AuditService(database::Database& db, AccessControl& access) : db_(db), access_(access) {}

  /// The entries of `filter`, oldest first (ViewAudit).
  [[nodiscard]] std::vector<AuditEntry> list(const Actor& by, const AuditFilter& filter = {});
  /// Recomputes the hash chain (ViewAudit).
  [[nodiscard]] AuditVerification verify(const Actor& by);
  /// Records that `by` exported `entries` rows to `where` ('audit.export'; ViewAudit). Nothing
  /// is recorded on a read-only database (opened so only while it has no accounts).
  void recordExport(const Actor& by, std::size_t entries, const std::string& where);
  /// Writes one row of `action` on `subject` by `by` (what a front end did that the trail keeps:
  /// a draft discarded at a log-off, a protocol exported). No permission: it records, it reveals
  /// nothing. Nothing is recorded on a read-only database (opened so only while it has no accounts).
  void record(const Actor& by, const std::string& action, const std::string& subject, const std::string& details);

 private:
  database::Database& db_;
  AccessControl& access_;
};

}  // namespace ulel::app
