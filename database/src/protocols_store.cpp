#include "ulel/database/protocols_store.hpp"

#include <nlohmann/json.hpp>

#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/database/transaction.hpp"

namespace ulel::database {
namespace {

constexpr const char* kColumns = "id, name, document_json, created_at, created_by";

StoredProtocol readProtocol(const Statement& q) {
  return {q.columnText(0), q.columnText(1), q.columnText(2), q.columnText(3), q.columnOptionalInt64(4)};
}

}  // namespace

void ProtocolStore::add(const std::string& id, const std::string& name, const std::string& document_json,
                        std::optional<std::int64_t> created_by, ProtocolOrigin origin) {
  if (id.empty() || id.size() > 128) throw ValidationError("protocol id must be 1..128 characters");
  if (name.empty()) throw ValidationError("protocol '" + id + "': name must not be empty");
  try {
    if (!nlohmann::json::parse(document_json).is_object()) {
      throw ValidationError("protocol '" + id + "': document must be a JSON object");
    }
  } catch (const nlohmann::json::parse_error& e) {
    throw ValidationError("protocol '" + id + "': document is not valid JSON: " + e.what());
  }
  Transaction tx(db_);
  {
    Statement dup(db_, "SELECT 1 FROM protocols WHERE id = ?1");
    if (dup.bindText(1, id).step()) throw ConstraintError("a protocol with id '" + id + "' already exists");
  }
  Statement ins(db_, "INSERT INTO protocols (id, name, document_json, created_by) VALUES (?1, ?2, ?3, ?4)");
  try {
    ins.bindText(1, id).bindText(2, name).bindText(3, document_json).bindOptionalInt64(4, created_by).run();
  } catch (const ConstraintError& e) {
    throw ConstraintError("protocol '" + id + "': created_by refers to unknown therapist id " +
                              std::to_string(created_by.value_or(0)) + " (" + e.what() + ")",
                          e.sqliteCode());
  }
  AuditLog(db_).record(
      created_by, origin == ProtocolOrigin::Imported ? audit_action::kProtocolImport : audit_action::kProtocolCreate,
      "protocol:" + id, name);
  tx.commit();
}

StoredProtocol ProtocolStore::get(const std::string& id) const {
  Statement q(db_, std::string("SELECT ") + kColumns + " FROM protocols WHERE id = ?1");
  if (!q.bindText(1, id).step())
    throw NotFoundError("database.not_found.protocol", {{"id", id}}, "no protocol with id '" + id + "'");
  return readProtocol(q);
}

std::vector<StoredProtocol> ProtocolStore::list() const {
  Statement q(db_, std::string("SELECT ") + kColumns + " FROM protocols ORDER BY id");
  std::vector<StoredProtocol> out;
  while (q.step()) out.push_back(readProtocol(q));
  return out;
}

std::string ProtocolStore::exportJson(const std::string& id) const { return get(id).document_json; }

}  // namespace ulel::database
