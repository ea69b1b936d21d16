#pragma once
// Audit log: who did what, when. Append-only.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ulel::database {

class Database;

struct AuditEntry {
  std::int64_t id = 0;
  std::string at;                            ///< ISO-8601 UTC
  std::optional<std::int64_t> therapist_id;  ///< who (nullopt: system / unknown user)
  std::string action;                        ///< e.g. "patient.create", "session.start", "login.failed"
  std::string subject;                       ///< e.g. "patient:P-001"
  std::string details;
};

class AuditLog {
 public:
  explicit AuditLog(Database& db) : db_(db) {}
  /// Returns the entry id. Throws ValidationError on an empty action, ConstraintError on an unknown therapist.
  std::int64_t record(std::optional<std::int64_t> therapist_id, const std::string& action,
                      const std::string& subject = "", const std::string& details = "");
  /// Newest first, at most limit entries.
  [[nodiscard]] std::vector<AuditEntry> recent(int limit = 100) const;

 private:
  Database& db_;
};

}  // namespace ulel::database
