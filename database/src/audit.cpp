#include "ulel/database/audit.hpp"

#include <sodium.h>
#include <sqlite3.h>

#include <array>
#include <cstring>
#include <map>

#include "audit_sql.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/statement.hpp"

namespace ulel::database {
namespace {

constexpr std::string_view kDomain = "ulel-audit-v1";

void absorb(crypto_generichash_state& st, std::string_view field) {
  // Length-prefixed, so no two different field lists hash the same byte string.
  std::array<unsigned char, 8> len{};
  std::uint64_t n = field.size();
  for (auto& b : len) {
    b = static_cast<unsigned char>(n & 0xffU);
    n >>= 8U;
  }
  crypto_generichash_update(&st, len.data(), len.size());
  crypto_generichash_update(&st, reinterpret_cast<const unsigned char*>(field.data()), field.size());
}

std::string text(sqlite3_value* v) {
  const unsigned char* t = sqlite3_value_text(v);
  return t != nullptr ? std::string(reinterpret_cast<const char*>(t), static_cast<size_t>(sqlite3_value_bytes(v)))
                      : std::string();
}

/// ulel_audit_hash(prev_hash, at, therapist_id, action, subject, details) -> hex text (NULL if prev_hash is NULL).
void sqlAuditHash(sqlite3_context* ctx, int argc, sqlite3_value** argv) {
  if (argc != 6 || sqlite3_value_type(argv[0]) == SQLITE_NULL) {
    sqlite3_result_null(ctx);
    return;
  }
  const std::optional<std::int64_t> therapist = sqlite3_value_type(argv[2]) == SQLITE_NULL
                                                    ? std::nullopt
                                                    : std::optional<std::int64_t>(sqlite3_value_int64(argv[2]));
  const std::string h =
      auditEntryHash(text(argv[0]), text(argv[1]), therapist, text(argv[3]), text(argv[4]), text(argv[5]));
  sqlite3_result_text(ctx, h.c_str(), static_cast<int>(h.size()), SQLITE_TRANSIENT);
}

AuditEntry readEntry(const Statement& q) {
  AuditEntry e;
  e.id = q.columnInt64(0);
  e.at = q.columnText(1);
  e.therapist_id = q.columnOptionalInt64(2);
  e.actor = q.columnOptionalText(3);
  e.action = q.columnText(4);
  e.subject = q.columnText(5);
  e.details = q.columnText(6);
  e.prev_hash = q.columnText(7);
  e.hash = q.columnText(8);
  return e;
}

constexpr const char* kSelect =
    "SELECT a.id, a.at, a.therapist_id, t.username, a.action, a.subject, a.details, a.prev_hash, a.hash "
    "FROM audit_log a LEFT JOIN therapists t ON t.id = a.therapist_id ";

bool validSince(const std::string& s) {
  // YYYY-MM-DD, optionally followed by T and more of the time.
  if (s.size() < 10) return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (i == 4 || i == 7) {
      if (c != '-') return false;
    } else if (i < 10 && (c < '0' || c > '9')) {
      return false;
    }
  }
  return s.size() == 10 || s[10] == 'T';
}

}  // namespace

namespace detail {
void registerAuditFunctions(sqlite3* db) {
  if (sodium_init() < 0) throw DatabaseError("libsodium initialisation failed");
  checkSqlite(
      db,
      sqlite3_create_function_v2(db, "ulel_audit_hash", 6, SQLITE_UTF8 | SQLITE_DETERMINISTIC | SQLITE_INNOCUOUS,
                                 nullptr, &sqlAuditHash, nullptr, nullptr, nullptr),
      "registering ulel_audit_hash");
}
}  // namespace detail

const char* toText(AuditProblemKind kind) noexcept {
  switch (kind) {
    case AuditProblemKind::EditedRow:
      return "edited";
    case AuditProblemKind::InsertedRows:
      return "inserted";
    case AuditProblemKind::MissingRows:
      return "missing";
    case AuditProblemKind::TailMismatch:
      return "tail";
  }
  return "unknown";
}

std::string auditGenesisHash() { return std::string(2 * crypto_generichash_BYTES, '0'); }

std::string auditEntryHash(std::string_view prev_hash, std::string_view at, std::optional<std::int64_t> therapist_id,
                           std::string_view action, std::string_view subject, std::string_view details) {
  static_assert(crypto_generichash_BYTES == 32);
  crypto_generichash_state st;
  crypto_generichash_init(&st, nullptr, 0, crypto_generichash_BYTES);
  absorb(st, kDomain);
  absorb(st, prev_hash);
  absorb(st, at);
  absorb(st, therapist_id ? std::to_string(*therapist_id) : std::string("null"));
  absorb(st, action);
  absorb(st, subject);
  absorb(st, details);
  std::array<unsigned char, crypto_generichash_BYTES> out{};
  crypto_generichash_final(&st, out.data(), out.size());
  std::array<char, 2 * crypto_generichash_BYTES + 1> hex{};
  sodium_bin2hex(hex.data(), hex.size(), out.data(), out.size());
  return std::string(hex.data());
}

std::int64_t AuditLog::record(std::optional<std::int64_t> therapist_id, const std::string& action,
                              const std::string& subject, const std::string& details) {
  if (action.empty()) throw ValidationError("audit action must not be empty");
  // One statement: SQLite takes the write lock before reading the head, so two connections
  // cannot both extend the same row.
  Statement ins(db_,
                "INSERT INTO audit_log (id, at, therapist_id, action, subject, details, prev_hash, hash) "
                "SELECT h.last_id + 1, t.at, ?1, ?2, ?3, ?4, h.last_hash, "
                "ulel_audit_hash(h.last_hash, t.at, ?1, ?2, ?3, ?4) "
                "FROM audit_head h, (SELECT strftime('%Y-%m-%dT%H:%M:%fZ', 'now') AS at) t");
  try {
    ins.bindOptionalInt64(1, therapist_id).bindText(2, action).bindText(3, subject).bindText(4, details).run();
  } catch (const ConstraintError& e) {
    throw ConstraintError(
        "audit entry refers to unknown therapist id " + std::to_string(therapist_id.value_or(0)) + ": " + e.what(),
        e.sqliteCode());
  }
  if (db_.changes() != 1) throw DatabaseError("audit_head is missing: the audit log cannot be extended");
  return db_.lastInsertRowId();
}

std::vector<AuditEntry> AuditLog::recent(int limit) const {
  Statement q(db_, std::string(kSelect) + "ORDER BY a.id DESC LIMIT ?1");
  q.bindInt64(1, limit);
  std::vector<AuditEntry> out;
  while (q.step()) out.push_back(readEntry(q));
  return out;
}

std::vector<AuditEntry> AuditLog::list(const AuditFilter& filter) const {
  if (filter.since && !validSince(*filter.since)) {
    throw ValidationError("audit filter: since must be YYYY-MM-DD or an ISO-8601 UTC time, got '" + *filter.since +
                          "'");
  }
  Statement q(db_, std::string(kSelect) + "WHERE (?1 IS NULL OR a.at >= ?1) AND (?2 IS NULL OR t.username = ?2) " +
                       "ORDER BY a.id");
  q.bindOptionalText(1, filter.since).bindOptionalText(2, filter.actor);
  std::vector<AuditEntry> out;
  while (q.step()) out.push_back(readEntry(q));
  return out;
}

AuditVerification AuditLog::verify() const {
  AuditVerification v;
  std::map<std::string, std::int64_t> seen;  // hash -> id of the rows read so far
  std::string expected_prev = auditGenesisHash();
  std::int64_t last_id = 0;
  seen.emplace(expected_prev, 0);
  Statement q(db_, std::string(kSelect) + "ORDER BY a.id");
  while (q.step()) {
    const AuditEntry e = readEntry(q);
    ++v.entries;
    const bool self_ok = auditEntryHash(e.prev_hash, e.at, e.therapist_id, e.action, e.subject, e.details) == e.hash;
    if (!self_ok) {
      v.problems.push_back({AuditProblemKind::EditedRow, e.id,
                            "row " + std::to_string(e.id) + " (" + e.action + ") does not match its hash: edited"});
    }
    if (e.prev_hash != expected_prev) {
      const auto back = seen.find(e.prev_hash);
      if (back != seen.end()) {
        // Rows after `back` up to this one are not in the chain: inserted. Their own
        // hash mismatch is part of the same finding.
        std::erase_if(v.problems, [&](const AuditProblem& p) {
          return p.kind == AuditProblemKind::EditedRow && p.row_id > back->second && p.row_id < e.id;
        });
        v.problems.push_back({AuditProblemKind::InsertedRows, e.id,
                              "rows after id " + std::to_string(back->second) + " and before id " +
                                  std::to_string(e.id) + " are not part of the chain: inserted"});
      } else {
        v.problems.push_back({AuditProblemKind::MissingRows, e.id,
                              "the row that row " + std::to_string(e.id) +
                                  " follows is gone: rows deleted before it (after id " + std::to_string(last_id) +
                                  "), or row " + std::to_string(last_id) + " rewritten"});
      }
    }
    seen.emplace(e.hash, e.id);
    expected_prev = e.hash;
    last_id = e.id;
  }
  v.head_hash = expected_prev;
  Statement h(db_, "SELECT last_id, last_hash, entries FROM audit_head WHERE id = 1");
  if (!h.step()) {
    v.problems.push_back({AuditProblemKind::TailMismatch, last_id, "audit_head is missing"});
    return v;
  }
  const std::int64_t head_id = h.columnInt64(0);
  const std::string head_hash = h.columnText(1);
  const std::int64_t head_entries = h.columnInt64(2);
  if (head_id > last_id || head_entries > v.entries) {
    v.problems.push_back({AuditProblemKind::TailMismatch, last_id,
                          "the chain ends at id " + std::to_string(last_id) + " but its head records id " +
                              std::to_string(head_id) + " (" + std::to_string(head_entries) +
                              " entries): rows deleted at the end"});
  } else if (head_id < last_id || head_entries < v.entries) {
    v.problems.push_back({AuditProblemKind::TailMismatch, last_id,
                          "rows after id " + std::to_string(head_id) + " (up to id " + std::to_string(last_id) +
                              ") were appended outside the chain"});
  } else if (head_hash != expected_prev) {
    v.problems.push_back(
        {AuditProblemKind::TailMismatch, last_id,
         "the last row's hash differs from the one its head records: row " + std::to_string(last_id) + " rewritten"});
  }
  return v;
}

}  // namespace ulel::database
