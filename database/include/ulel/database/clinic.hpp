#pragma once
// The clinic's identity: what the header of every progress report shows (the GUI's PDF and
// `ulel report --pdf` alike), stored in the database so that every front end on it prints the
// same header. One row; none until an admin sets it. Front ends check who may set it (admins,
// app/access); the repository validates and audits ('clinic.set').
//
//   name     one line, 1..kMaxClinicNameCharacters characters (Unicode code points), valid
//            UTF-8, no control characters, no white space at either end.
//   contact  one line (address, phone), 0..kMaxClinicContactCharacters characters, same rules.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace ulel::database {

class Database;

inline constexpr std::size_t kMaxClinicNameCharacters = 120;
inline constexpr std::size_t kMaxClinicContactCharacters = 200;

struct ClinicIdentity {
  std::string name;
  std::string contact;  ///< address, phone ("" for none)
};

struct StoredClinicIdentity {
  ClinicIdentity identity;
  std::string updated_at;                  ///< ISO-8601 UTC
  std::optional<std::int64_t> updated_by;  ///< therapist id (nullopt: setup mode)
};

class ClinicRepository {
 public:
  explicit ClinicRepository(Database& db) : db_(db) {}

  /// nullopt until set.
  [[nodiscard]] std::optional<StoredClinicIdentity> get() const;
  /// Validates (codes "clinic.name.invalid" and "clinic.contact.invalid" {problem}: "empty", "not_utf8",
  /// "too_long", "control_character", "edge_space"), then stores
  /// and audits 'clinic.set' by `actor` in one transaction. Nothing changes on a refusal.
  void set(const ClinicIdentity& identity, std::optional<std::int64_t> actor);

 private:
  Database& db_;
};

}  // namespace ulel::database
