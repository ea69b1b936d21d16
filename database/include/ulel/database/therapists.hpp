#pragma once
// Therapist accounts. Passwords are stored only as libsodium crypto_pwhash_str
// hashes (Argon2id, salt and limits inside the string). Authentication attempts
// are written to the audit log ('login.ok' / 'login.failed').
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ulel::database {

class Database;

enum class Role { Therapist, Admin };

/// Argon2id cost. Interactive (crypto_pwhash_*_INTERACTIVE) for real accounts;
/// Minimum (crypto_pwhash_*_MIN) only to keep tests fast.
enum class PasswordCost { Interactive, Minimum };

struct Therapist {
  std::int64_t id = 0;
  std::string username;
  std::string display_name;
  Role role = Role::Therapist;
  bool active = true;
  std::string created_at;
};

class TherapistRepository {
 public:
  /// Throws DatabaseError if libsodium cannot be initialised.
  explicit TherapistRepository(Database& db, PasswordCost cost = PasswordCost::Interactive);

  /// username: 1..64 of [a-z0-9._-]; password: at least 8 characters. Returns the id.
  std::int64_t create(const std::string& username, const std::string& display_name, const std::string& password,
                      Role role = Role::Therapist);
  [[nodiscard]] Therapist get(std::int64_t id) const;
  [[nodiscard]] Therapist getByUsername(const std::string& username) const;
  [[nodiscard]] std::vector<Therapist> list() const;
  /// The account if the password matches an active account, otherwise nullopt.
  std::optional<Therapist> authenticate(const std::string& username, const std::string& password);
  void changePassword(std::int64_t id, const std::string& new_password);

 private:
  [[nodiscard]] std::string hash(const std::string& password) const;

  Database& db_;
  PasswordCost cost_;
};

[[nodiscard]] const char* toText(Role role) noexcept;

}  // namespace ulel::database
