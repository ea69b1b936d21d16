#include "ulel/database/therapists.hpp"

#include <sodium.h>

#include <array>
#include <cctype>
#include <ctime>

#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/database/transaction.hpp"

namespace ulel::database {
namespace {

constexpr const char* kColumns =
    "id, username, display_name, role, active, created_at, can_login, failed_logins, locked_until";
constexpr int kHashColumn = 9;  // password_hash, selected after kColumns

Therapist readTherapist(const Statement& q) {
  Therapist t;
  t.id = q.columnInt64(0);
  t.username = q.columnText(1);
  t.display_name = q.columnText(2);
  t.role = q.columnText(3) == "admin" ? Role::Admin : Role::Therapist;
  t.active = q.columnInt64(4) != 0;
  t.created_at = q.columnText(5);
  t.can_login = q.columnInt64(6) != 0;
  t.failed_logins = static_cast<int>(q.columnInt64(7));
  t.locked_until = q.columnOptionalText(8);
  return t;
}

void validateUsername(const std::string& username) {
  if (username.empty() || username.size() > 64) throw ValidationError("therapist username must be 1..64 characters");
  for (char c : username) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
    if (!ok) throw ValidationError("therapist username '" + username + "' may only contain a-z 0-9 . _ -");
  }
}

std::size_t codePoints(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0U) != 0x80U ? 1 : 0;
  return n;
}

std::string lowered(const std::string& s) {
  std::string out = s;
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

struct Limits {
  unsigned long long ops;
  std::size_t mem;
};

Limits limits(PasswordCost cost) {
  return cost == PasswordCost::Interactive
             ? Limits{crypto_pwhash_OPSLIMIT_INTERACTIVE, crypto_pwhash_MEMLIMIT_INTERACTIVE}
             : Limits{crypto_pwhash_OPSLIMIT_MIN, crypto_pwhash_MEMLIMIT_MIN};
}

std::string base64(const unsigned char* bytes, std::size_t n) {
  std::vector<char> out(sodium_base64_ENCODED_LEN(n, sodium_base64_VARIANT_ORIGINAL_NO_PADDING));
  sodium_bin2base64(out.data(), out.size(), bytes, n, sodium_base64_VARIANT_ORIGINAL_NO_PADDING);
  return std::string(out.data());
}

/// A well-formed Argon2id string with the given cost and random salt and digest: verifying
/// any password against it costs exactly one Argon2id computation and always fails.
std::string makeDummyHash(Limits l) {
  std::array<unsigned char, crypto_pwhash_SALTBYTES> salt{};
  std::array<unsigned char, 32> digest{};
  randombytes_buf(salt.data(), salt.size());
  randombytes_buf(digest.data(), digest.size());
  return "$argon2id$v=19$m=" + std::to_string(l.mem / 1024U) + ",t=" + std::to_string(l.ops) + ",p=1$" +
         base64(salt.data(), salt.size()) + "$" + base64(digest.data(), digest.size());
}

bool verifyHash(const std::string& stored, const std::string& password) {
  return crypto_pwhash_str_verify(stored.c_str(), password.data(), password.size()) == 0;
}

std::string subjectOf(const std::string& username) { return "therapist:" + username; }

}  // namespace

const char* toText(Role role) noexcept { return role == Role::Admin ? "admin" : "therapist"; }

std::optional<Role> roleFromText(const std::string& text) noexcept {
  if (text == "admin") return Role::Admin;
  if (text == "therapist") return Role::Therapist;
  return std::nullopt;
}

TherapistRepository::TherapistRepository(Database& db, PasswordCost cost, Clock clock)
    : db_(db), cost_(cost), clock_(clock ? std::move(clock) : Clock(&std::chrono::system_clock::now)) {
  if (sodium_init() < 0) throw DatabaseError("libsodium initialisation failed");
  dummy_hash_ = makeDummyHash(limits(cost_));
}

void TherapistRepository::validatePassword(const std::string& username, const std::string& password) {
  if (codePoints(password) < kMinPasswordLength)
    throw ValidationError("password must have at least " + std::to_string(kMinPasswordLength) + " characters");
  if (password.size() > 1024) throw ValidationError("password must have at most 1024 bytes");
  if (!username.empty() && lowered(password) == lowered(username))
    throw ValidationError("password must not be the username");
}

std::string TherapistRepository::hash(const std::string& password) const {
  std::array<char, crypto_pwhash_STRBYTES> out{};
  const Limits l = limits(cost_);
  if (crypto_pwhash_str(out.data(), password.data(), password.size(), l.ops, l.mem) != 0) {
    throw DatabaseError("password hashing failed (out of memory)");
  }
  return std::string(out.data());
}

std::string TherapistRepository::timeText(std::chrono::system_clock::time_point t) const {
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(t.time_since_epoch()).count();
  const std::time_t secs = static_cast<std::time_t>(ms / 1000);
  std::tm tm{};
  gmtime_r(&secs, &tm);
  std::array<char, 32> buf{};
  const std::size_t n = std::strftime(buf.data(), buf.size(), "%Y-%m-%dT%H:%M:%S", &tm);
  std::array<char, 8> frac{};
  std::snprintf(frac.data(), frac.size(), ".%03dZ", static_cast<int>(ms % 1000));
  return std::string(buf.data(), n) + frac.data();
}

std::string TherapistRepository::nowText() const { return timeText(clock_()); }

std::int64_t TherapistRepository::create(const std::string& username, const std::string& display_name,
                                         const std::string& password, Role role, std::optional<std::int64_t> actor) {
  validateUsername(username);
  if (display_name.empty()) throw ValidationError("therapist display name must not be empty");
  validatePassword(username, password);
  const std::string h = hash(password);
  Transaction tx(db_);
  if (findByUsername(username)) throw ConstraintError("a therapist with username '" + username + "' already exists");
  Statement ins(db_, "INSERT INTO therapists (username, display_name, password_hash, role) VALUES (?1, ?2, ?3, ?4)");
  ins.bindText(1, username).bindText(2, display_name).bindText(3, h).bindText(4, toText(role)).run();
  const std::int64_t id = db_.lastInsertRowId();
  AuditLog(db_).record(actor, audit_action::kAccountCreate, subjectOf(username), toText(role));
  tx.commit();
  return id;
}

std::int64_t TherapistRepository::createSystemAccount(const std::string& username, const std::string& display_name,
                                                      Role role, std::optional<std::int64_t> actor) {
  validateUsername(username);
  if (display_name.empty()) throw ValidationError("therapist display name must not be empty");
  Transaction tx(db_);
  if (findByUsername(username)) throw ConstraintError("a therapist with username '" + username + "' already exists");
  // '!' is not a crypto_pwhash string: nothing verifies against it (and login() never tries).
  Statement ins(db_,
                "INSERT INTO therapists (username, display_name, password_hash, role, can_login) "
                "VALUES (?1, ?2, '!', ?3, 0)");
  ins.bindText(1, username).bindText(2, display_name).bindText(3, toText(role)).run();
  const std::int64_t id = db_.lastInsertRowId();
  AuditLog(db_).record(actor, audit_action::kAccountCreate, subjectOf(username),
                       std::string(toText(role)) + ", system account without login");
  tx.commit();
  return id;
}

Therapist TherapistRepository::get(std::int64_t id) const {
  Statement q(db_, std::string("SELECT ") + kColumns + " FROM therapists WHERE id = ?1");
  if (!q.bindInt64(1, id).step())
    throw NotFoundError("database.not_found.therapist", {{"id", id}}, "no therapist with id " + std::to_string(id));
  return readTherapist(q);
}

std::optional<Therapist> TherapistRepository::findByUsername(const std::string& username) const {
  Statement q(db_, std::string("SELECT ") + kColumns + " FROM therapists WHERE username = ?1");
  if (!q.bindText(1, username).step()) return std::nullopt;
  return readTherapist(q);
}

Therapist TherapistRepository::getByUsername(const std::string& username) const {
  auto t = findByUsername(username);
  if (!t)
    throw NotFoundError("database.not_found.username", {{"username", username}},
                        "no therapist with username '" + username + "'");
  return *t;
}

std::vector<Therapist> TherapistRepository::list() const {
  Statement q(db_, std::string("SELECT ") + kColumns + " FROM therapists ORDER BY username");
  std::vector<Therapist> out;
  while (q.step()) out.push_back(readTherapist(q));
  return out;
}

bool TherapistRepository::loginAccountsExist() const {
  Statement q(db_, "SELECT 1 FROM therapists WHERE can_login = 1 LIMIT 1");
  return q.step();
}

AccountPolicy TherapistRepository::policy() const {
  Statement q(db_, "SELECT max_failed_logins, lockout_s FROM account_policy WHERE id = 1");
  if (!q.step()) return AccountPolicy{};
  return AccountPolicy{static_cast<int>(q.columnInt64(0)), std::chrono::seconds(q.columnInt64(1))};
}

void TherapistRepository::setPolicy(const AccountPolicy& p, std::optional<std::int64_t> actor) {
  if (p.max_failed_logins < 1 || p.max_failed_logins > 100)
    throw ValidationError("max failed logins must be in 1..100");
  if (p.lockout.count() < 1 || p.lockout.count() > 86400) throw ValidationError("lockout must be 1 s .. 24 h");
  Transaction tx(db_);
  Statement upd(db_,
                "INSERT INTO account_policy (id, max_failed_logins, lockout_s) VALUES (1, ?1, ?2) "
                "ON CONFLICT (id) DO UPDATE SET max_failed_logins = excluded.max_failed_logins, "
                "lockout_s = excluded.lockout_s");
  upd.bindInt64(1, p.max_failed_logins).bindInt64(2, p.lockout.count()).run();
  AuditLog(db_).record(actor, audit_action::kAccountPolicy, "account_policy",
                       "lock after " + std::to_string(p.max_failed_logins) + " failed logins for " +
                           std::to_string(p.lockout.count()) + " s");
  tx.commit();
}

LoginOutcome TherapistRepository::login(const std::string& username, const std::string& password) {
  std::optional<Therapist> found;
  std::string stored_hash;
  {
    Statement q(db_, std::string("SELECT ") + kColumns + ", password_hash FROM therapists WHERE username = ?1");
    if (q.bindText(1, username).step()) {
      found = readTherapist(q);
      stored_hash = q.columnText(kHashColumn);
    }
  }
  const bool real_account = found && found->can_login;
  // Exactly one Argon2id computation whatever the account's state, and outside the write lock.
  const bool password_ok = verifyHash(real_account ? stored_hash : dummy_hash_, password) && real_account;
  const Limits l = limits(cost_);
  std::optional<std::string> rehashed;
  if (password_ok && crypto_pwhash_str_needs_rehash(stored_hash.c_str(), l.ops, l.mem) != 0) rehashed = hash(password);

  const auto now = clock_();
  const std::string now_text = timeText(now);
  const AccountPolicy pol = policy();
  const std::string subject = subjectOf(username);
  Transaction tx(db_);
  AuditLog audit(db_);
  if (!real_account) {
    audit.record(std::nullopt, audit_action::kLoginFailed, subject, found ? "system account" : "unknown user");
    tx.commit();
    return {};
  }
  // Re-read the lock state inside the write lock: concurrent attempts count one by one.
  Therapist current = get(found->id);
  const bool locked = current.locked_until && *current.locked_until > now_text;
  if (locked) {
    audit.record(std::nullopt, audit_action::kLoginLocked, subject, "locked until " + *current.locked_until);
    tx.commit();
    return {LoginResult::Locked, std::nullopt};
  }
  if (!current.active) {
    audit.record(std::nullopt, audit_action::kLoginFailed, subject, "account disabled");
    tx.commit();
    return {};
  }
  if (!password_ok) {
    // A lock that has expired starts a fresh count.
    const int failures = (current.locked_until ? 0 : current.failed_logins) + 1;
    if (failures >= pol.max_failed_logins) {
      const std::string until = timeText(now + pol.lockout);
      Statement upd(db_, "UPDATE therapists SET failed_logins = 0, locked_until = ?2 WHERE id = ?1");
      upd.bindInt64(1, current.id).bindText(2, until).run();
      audit.record(std::nullopt, audit_action::kLoginLocked, subject,
                   std::to_string(failures) + " wrong passwords: locked until " + until);
    } else {
      Statement upd(db_, "UPDATE therapists SET failed_logins = ?2, locked_until = NULL WHERE id = ?1");
      upd.bindInt64(1, current.id).bindInt64(2, failures).run();
      audit.record(
          std::nullopt, audit_action::kLoginFailed, subject,
          "wrong password (" + std::to_string(failures) + " of " + std::to_string(pol.max_failed_logins) + ")");
    }
    tx.commit();
    return {};
  }
  {
    Statement upd(db_, "UPDATE therapists SET failed_logins = 0, locked_until = NULL WHERE id = ?1");
    upd.bindInt64(1, current.id).run();
  }
  if (rehashed) {
    Statement upd(db_, "UPDATE therapists SET password_hash = ?2 WHERE id = ?1");
    upd.bindInt64(1, current.id).bindText(2, *rehashed).run();
    audit.record(current.id, audit_action::kAccountRehash, subject, "password hash upgraded to the current cost");
  }
  audit.record(current.id, audit_action::kLoginOk, subject, "");
  tx.commit();
  current.failed_logins = 0;
  current.locked_until.reset();
  return {LoginResult::Ok, current};
}

std::optional<Therapist> TherapistRepository::authenticate(const std::string& username, const std::string& password) {
  LoginOutcome o = login(username, password);
  return o.result == LoginResult::Ok ? o.account : std::nullopt;
}

void TherapistRepository::changePassword(std::int64_t id, const std::string& new_password,
                                         std::optional<std::int64_t> actor) {
  const Therapist t = get(id);
  if (!t.can_login) throw ValidationError("'" + t.username + "' is a system account and has no password");
  validatePassword(t.username, new_password);
  const std::string h = hash(new_password);
  Transaction tx(db_);
  Statement upd(db_, "UPDATE therapists SET password_hash = ?2, failed_logins = 0, locked_until = NULL WHERE id = ?1");
  upd.bindInt64(1, id).bindText(2, h).run();
  AuditLog(db_).record(actor ? actor : std::optional<std::int64_t>(id), audit_action::kAccountPassword,
                       subjectOf(t.username), actor && *actor != id ? "reset by an admin" : "changed by the user");
  tx.commit();
}

void TherapistRepository::setActive(std::int64_t id, bool active, std::optional<std::int64_t> actor) {
  const Therapist t = get(id);
  Transaction tx(db_);
  Statement upd(db_, active ? "UPDATE therapists SET active = 1, failed_logins = 0, locked_until = NULL WHERE id = ?1"
                            : "UPDATE therapists SET active = 0 WHERE id = ?1");
  upd.bindInt64(1, id).run();
  AuditLog(db_).record(actor, active ? audit_action::kAccountEnable : audit_action::kAccountDisable,
                       subjectOf(t.username), "");
  tx.commit();
}

}  // namespace ulel::database
