#include "ulel/database/clinic.hpp"

#include <optional>
#include <string_view>

#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/patient_identifier.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/database/transaction.hpp"

namespace ulel::database {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t'; }

struct Problem {
  const char* key;  ///< the error's {problem}: a stable key front ends translate
  std::string english;
};

/// Why `text` is not one clean line of at most `max` characters (nullopt: it is). Empty is the caller's rule.
std::optional<Problem> lineProblem(std::string_view text, std::size_t max) {
  const auto length = utf8Length(text);
  if (!length) return Problem{"not_utf8", "is not valid UTF-8 text"};
  if (*length > max) return Problem{"too_long", "is longer than " + std::to_string(max) + " characters"};
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) return Problem{"control_character", "contains a control character"};
  }
  if (!text.empty() && (isSpace(text.front()) || isSpace(text.back())))
    return Problem{"edge_space", "begins or ends with white space"};
  return std::nullopt;
}

}  // namespace

std::optional<StoredClinicIdentity> ClinicRepository::get() const {
  Statement q(db_, "SELECT name, contact, updated_at, updated_by FROM clinic WHERE id = 1");
  if (!q.step()) return std::nullopt;
  StoredClinicIdentity s;
  s.identity.name = q.columnText(0);
  s.identity.contact = q.columnText(1);
  s.updated_at = q.columnText(2);
  s.updated_by = q.columnOptionalInt64(3);
  return s;
}

void ClinicRepository::set(const ClinicIdentity& c, std::optional<std::int64_t> actor) {
  std::optional<Problem> problem =
      c.name.empty() ? Problem{"empty", "is empty"} : lineProblem(c.name, kMaxClinicNameCharacters);
  if (problem)
    throw ValidationError("clinic.name.invalid", {{"problem", std::string(problem->key)}},
                          "the clinic's name " + problem->english);
  if ((problem = lineProblem(c.contact, kMaxClinicContactCharacters)))
    throw ValidationError("clinic.contact.invalid", {{"problem", std::string(problem->key)}},
                          "the clinic's address and phone line " + problem->english);
  Transaction tx(db_);
  Statement upd(db_,
                "INSERT INTO clinic (id, name, contact, updated_at, updated_by) "
                "VALUES (1, ?1, ?2, strftime('%Y-%m-%dT%H:%M:%fZ', 'now'), ?3) "
                "ON CONFLICT (id) DO UPDATE SET name = excluded.name, contact = excluded.contact, "
                "updated_at = excluded.updated_at, updated_by = excluded.updated_by");
  upd.bindText(1, c.name).bindText(2, c.contact).bindOptionalInt64(3, actor).run();
  AuditLog(db_).record(actor, audit_action::kClinicSet, "clinic",
                       "name '" + c.name + "'" + (c.contact.empty() ? "" : ", contact '" + c.contact + "'"));
  tx.commit();
}

}  // namespace ulel::database
