#pragma once
// Audit log: who did what, when, to which object. Append-only and hash-chained.
//
// Each row stores prev_hash (the previous row's hash; 64 zeros for the first row) and
// hash = auditEntryHash(prev_hash, at, therapist_id, action, subject, details), a
// BLAKE2b-256 (libsodium crypto_generichash) in lowercase hex. The single row of
// audit_head records the last id, the last hash and the number of entries. Triggers
// refuse UPDATE and DELETE on audit_log and accept an INSERT only if it extends the
// chain (the check calls the SQL function ulel_audit_hash, registered on every
// Database connection; other SQLite clients cannot append at all).
//
// verify() recomputes the chain and reports, for changes made with the triggers
// dropped: an edited row (its content no longer matches its hash), inserted rows
// (a row's prev_hash skips back to an earlier row), missing rows (a row's prev_hash
// names a row that is gone, or a rewritten row whose hash was recomputed), and rows
// deleted or appended at the end (audit_head disagrees). Someone able to rewrite the
// whole file can recompute every hash and the head; against that, keep the head hash
// that `ulel audit verify` prints (and each export records) somewhere else.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ulel::database {

class Database;

/// The action names every front end writes (one place, so reports and filters agree).
namespace audit_action {
inline constexpr const char* kLoginOk = "login.ok";
inline constexpr const char* kLoginFailed = "login.failed";
inline constexpr const char* kLoginLocked =
    "login.locked";  ///< attempt on a locked account, or the attempt that locks it
inline constexpr const char* kAccessDenied = "access.denied";
inline constexpr const char* kAccountCreate = "therapist.create";
inline constexpr const char* kAccountDisable = "therapist.disable";
inline constexpr const char* kAccountEnable = "therapist.enable";
inline constexpr const char* kAccountPassword = "therapist.password";
inline constexpr const char* kAccountRehash = "therapist.rehash";  ///< stored hash upgraded to the current cost
inline constexpr const char* kAccountUnlock = "therapist.unlock";
inline constexpr const char* kAccountPolicy = "account.policy";
inline constexpr const char* kPatientCreate = "patient.create";
inline constexpr const char* kPatientEdit = "patient.edit";
inline constexpr const char* kPatientArchive = "patient.archive";
inline constexpr const char* kPatientRestore = "patient.restore";  ///< an archived patient made active again
inline constexpr const char* kProtocolCreate = "protocol.add";
inline constexpr const char* kProtocolImport = "protocol.import";
inline constexpr const char* kProtocolExport = "protocol.export";
inline constexpr const char* kProtocolAssign = "protocol.assign";      ///< a protocol assigned to a patient
inline constexpr const char* kProtocolUnassign = "protocol.unassign";  ///< an assignment removed
inline constexpr const char* kSessionStart = "session.start";
inline constexpr const char* kSessionPause = "session.pause";
inline constexpr const char* kSessionResume = "session.resume";
inline constexpr const char* kSessionStop = "session.stop";
inline constexpr const char* kSessionEmergencyStop = "session.estop";
inline constexpr const char* kSessionCompleted = "session.completed";
inline constexpr const char* kSessionStopped = "session.stopped";
inline constexpr const char* kSessionFaulted = "session.faulted";
inline constexpr const char* kSessionNote = "session.note";  ///< a therapist's note on a session (a new version)
inline constexpr const char* kSafetyTrip = "safety.trip";
inline constexpr const char* kReportExport = "report.export";
inline constexpr const char* kAuditExport = "audit.export";
inline constexpr const char* kClinicSet = "clinic.set";  ///< the clinic's identity (report header) set
inline constexpr const char* kDeviceConfigApprove =
    "device_config.approve";  ///< a device configuration approved for sessions (device_approvals.hpp)
}  // namespace audit_action

struct AuditEntry {
  std::int64_t id = 0;
  std::string at;                            ///< ISO-8601 UTC, e.g. "2026-12-13T12:20:53.123Z"
  std::optional<std::int64_t> therapist_id;  ///< who (nullopt: system, or an unproven identity such as a failed login)
  std::optional<std::string> actor;          ///< that therapist's username
  std::string action;                        ///< audit_action::*, e.g. "patient.create"
  std::string subject;                       ///< the object and its id, e.g. "patient:P-001", "session:12"
  std::string details;
  std::string prev_hash;  ///< hex
  std::string hash;       ///< hex
};

struct AuditFilter {
  /// Entries at or after this time: "YYYY-MM-DD" or an ISO-8601 UTC time prefix ("2026-12-13T12:20").
  std::optional<std::string> since;
  std::optional<std::string> actor;  ///< username of the acting therapist
};

enum class AuditProblemKind {
  EditedRow,     ///< the row's content does not match its own hash
  InsertedRows,  ///< rows between two chained rows are not part of the chain
  MissingRows,   ///< the chain names a row that is gone (deleted, or rewritten with a recomputed hash)
  TailMismatch,  ///< audit_head disagrees with the last row: rows deleted or appended at the end
};

struct AuditProblem {
  AuditProblemKind kind = AuditProblemKind::EditedRow;
  std::int64_t row_id = 0;  ///< the row where it shows (for TailMismatch: the last row, 0 if none)
  std::string description;  ///< English, names the rows
};

struct AuditVerification {
  [[nodiscard]] bool intact() const noexcept { return problems.empty(); }
  std::int64_t entries = 0;  ///< rows in audit_log
  std::string head_hash;     ///< hash of the last row (what an external record should hold)
  std::vector<AuditProblem> problems;
};

[[nodiscard]] const char* toText(AuditProblemKind kind) noexcept;

/// The chain's hash of one row (lowercase hex of BLAKE2b-256); exposed for verification tools and tests.
[[nodiscard]] std::string auditEntryHash(std::string_view prev_hash, std::string_view at,
                                         std::optional<std::int64_t> therapist_id, std::string_view action,
                                         std::string_view subject, std::string_view details);
/// prev_hash of the first row.
[[nodiscard]] std::string auditGenesisHash();

class AuditLog {
 public:
  explicit AuditLog(Database& db) : db_(db) {}
  /// Appends one row (one statement: atomic against other connections). Returns the entry id.
  /// Throws ValidationError on an empty action, ConstraintError on an unknown therapist.
  std::int64_t record(std::optional<std::int64_t> therapist_id, const std::string& action,
                      const std::string& subject = "", const std::string& details = "");
  /// Newest first, at most limit entries.
  [[nodiscard]] std::vector<AuditEntry> recent(int limit = 100) const;
  /// Oldest first. Throws ValidationError on a malformed since.
  [[nodiscard]] std::vector<AuditEntry> list(const AuditFilter& filter = {}) const;
  /// Recomputes the whole chain (read-only).
  [[nodiscard]] AuditVerification verify() const;

 private:
  Database& db_;
};

}  // namespace ulel::database
