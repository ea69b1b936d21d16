#include "ulel/database/therapists.hpp"

#include <sodium.h>

#include <array>

#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/database/transaction.hpp"

namespace ulel::database {
namespace {

constexpr const char* kColumns = "id, username, display_name, role, active, created_at";

Therapist readTherapist(const Statement& q) {
  Therapist t;
  t.id = q.columnInt64(0);
  t.username = q.columnText(1);
  t.display_name = q.columnText(2);
  t.role = q.columnText(3) == "admin" ? Role::Admin : Role::Therapist;
  t.active = q.columnInt64(4) != 0;
  t.created_at = q.columnText(5);
  return t;
}

void validatePassword(const std::string& password) {
  if (password.size() < 8) throw ValidationError("therapist password must have at least 8 characters");
  if (password.size() > 1024) throw ValidationError("therapist password must have at most 1024 characters");
}

}  // namespace

const char* toText(Role role) noexcept { return role == Role::Admin ? "admin" : "therapist"; }

TherapistRepository::TherapistRepository(Database& db, PasswordCost cost) : db_(db), cost_(cost) {
  if (sodium_init() < 0) throw DatabaseError("libsodium initialisation failed");
}

std::string TherapistRepository::hash(const std::string& password) const {
  std::array<char, crypto_pwhash_STRBYTES> out{};
  const bool interactive = cost_ == PasswordCost::Interactive;
  const auto ops = interactive ? crypto_pwhash_OPSLIMIT_INTERACTIVE : crypto_pwhash_OPSLIMIT_MIN;
  const auto mem = interactive ? crypto_pwhash_MEMLIMIT_INTERACTIVE : crypto_pwhash_MEMLIMIT_MIN;
  if (crypto_pwhash_str(out.data(), password.data(), password.size(), ops, mem) != 0) {
    throw DatabaseError("password hashing failed (out of memory)");
  }
  return std::string(out.data());
}

std::int64_t TherapistRepository::create(const std::string& username, const std::string& display_name,
                                         const std::string& password, Role role) {
  if (username.empty() || username.size() > 64) throw ValidationError("therapist username must be 1..64 characters");
  for (char c : username) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
    if (!ok) throw ValidationError("therapist username '" + username + "' may only contain a-z 0-9 . _ -");
  }
  if (display_name.empty()) throw ValidationError("therapist display name must not be empty");
  validatePassword(password);
  const std::string h = hash(password);
  Transaction tx(db_);
  {
    Statement dup(db_, "SELECT 1 FROM therapists WHERE username = ?1");
    if (dup.bindText(1, username).step()) {
      throw ConstraintError("a therapist with username '" + username + "' already exists");
    }
  }
  Statement ins(db_, "INSERT INTO therapists (username, display_name, password_hash, role) VALUES (?1, ?2, ?3, ?4)");
  ins.bindText(1, username).bindText(2, display_name).bindText(3, h).bindText(4, toText(role)).run();
  const std::int64_t id = db_.lastInsertRowId();
  AuditLog(db_).record(std::nullopt, "therapist.create", "therapist:" + username, toText(role));
  tx.commit();
  return id;
}

Therapist TherapistRepository::get(std::int64_t id) const {
  Statement q(db_, std::string("SELECT ") + kColumns + " FROM therapists WHERE id = ?1");
  if (!q.bindInt64(1, id).step()) throw NotFoundError("no therapist with id " + std::to_string(id));
  return readTherapist(q);
}

Therapist TherapistRepository::getByUsername(const std::string& username) const {
  Statement q(db_, std::string("SELECT ") + kColumns + " FROM therapists WHERE username = ?1");
  if (!q.bindText(1, username).step()) throw NotFoundError("no therapist with username '" + username + "'");
  return readTherapist(q);
}

std::vector<Therapist> TherapistRepository::list() const {
  Statement q(db_, std::string("SELECT ") + kColumns + " FROM therapists ORDER BY username");
  std::vector<Therapist> out;
  while (q.step()) out.push_back(readTherapist(q));
  return out;
}

std::optional<Therapist> TherapistRepository::authenticate(const std::string& username, const std::string& password) {
  std::optional<Therapist> found;
  std::string stored_hash;
  {
    Statement q(db_, std::string("SELECT ") + kColumns + ", password_hash FROM therapists WHERE username = ?1");
    if (q.bindText(1, username).step()) {
      found = readTherapist(q);
      stored_hash = q.columnText(6);
    }
  }
  const bool ok =
      found && found->active && crypto_pwhash_str_verify(stored_hash.c_str(), password.data(), password.size()) == 0;
  AuditLog(db_).record(ok ? std::optional<std::int64_t>(found->id) : std::nullopt, ok ? "login.ok" : "login.failed",
                       "therapist:" + username, "");
  if (!ok) return std::nullopt;
  return found;
}

void TherapistRepository::changePassword(std::int64_t id, const std::string& new_password) {
  validatePassword(new_password);
  const Therapist t = get(id);
  const std::string h = hash(new_password);
  Transaction tx(db_);
  Statement upd(db_, "UPDATE therapists SET password_hash = ?2 WHERE id = ?1");
  upd.bindInt64(1, id).bindText(2, h).run();
  AuditLog(db_).record(id, "therapist.password", "therapist:" + t.username, "");
  tx.commit();
}

}  // namespace ulel::database
