#include "ulel/database/audit.hpp"

#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/statement.hpp"

namespace ulel::database {

std::int64_t AuditLog::record(std::optional<std::int64_t> therapist_id, const std::string& action,
                              const std::string& subject, const std::string& details) {
  if (action.empty()) throw ValidationError("audit action must not be empty");
  Statement ins(db_, "INSERT INTO audit_log (therapist_id, action, subject, details) VALUES (?1, ?2, ?3, ?4)");
  try {
    ins.bindOptionalInt64(1, therapist_id).bindText(2, action).bindText(3, subject).bindText(4, details).run();
  } catch (const ConstraintError& e) {
    throw ConstraintError(
        "audit entry refers to unknown therapist id " + std::to_string(therapist_id.value_or(0)) + ": " + e.what(),
        e.code());
  }
  return db_.lastInsertRowId();
}

std::vector<AuditEntry> AuditLog::recent(int limit) const {
  Statement q(db_, "SELECT id, at, therapist_id, action, subject, details FROM audit_log ORDER BY id DESC LIMIT ?1");
  q.bindInt64(1, limit);
  std::vector<AuditEntry> out;
  while (q.step()) {
    out.push_back({q.columnInt64(0), q.columnText(1), q.columnOptionalInt64(2), q.columnText(3), q.columnText(4),
                   q.columnText(5)});
  }
  return out;
}

}  // namespace ulel::database
