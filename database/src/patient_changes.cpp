// Changing a stored patient: edit (update, modify), archive and restore. See patients.hpp.
#include <string>
#include <vector>

#include "patient_row.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/database/transaction.hpp"

namespace ulel::database {
namespace {

bool sameRange(const std::optional<JointRange>& a, const std::optional<JointRange>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->min_rad == b->min_rad && a->max_rad == b->max_rad);
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// The stored uniqueness key of patient id (migration 3 may have made an old row's key unique
/// with its row id; such a key is kept while the identifier does not change).
std::string storedKey(Database& db, std::int64_t id) {
  Statement q(db, "SELECT identifier_key FROM patients WHERE id = ?1");
  if (!q.bindInt64(1, id).step()) throw NotFoundError("no patient with id " + std::to_string(id));
  return q.columnText(0);
}

void setArchived(Database& db, const PatientRepository& repo, std::int64_t id, bool archived,
                 std::optional<std::int64_t> actor) {
  Transaction tx(db);
  const Patient p = repo.get(id);
  if (archived && p.archived()) {
    throw ConstraintError("patient '" + p.data.identifier + "' is already archived (since " + *p.archived_at + ")");
  }
  if (!archived && !p.archived()) throw ConstraintError("patient '" + p.data.identifier + "' is not archived");
  Statement q(db, archived ? "UPDATE patients SET archived_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ?1"
                           : "UPDATE patients SET archived_at = NULL WHERE id = ?1");
  q.bindInt64(1, id).run();
  AuditLog(db).record(actor, archived ? audit_action::kPatientArchive : audit_action::kPatientRestore,
                      "patient:" + p.data.identifier);
  tx.commit();
}

}  // namespace

std::vector<std::string> changedPatientFields(const PatientData& before, const PatientData& after) {
  std::vector<std::string> changed;
  const auto note = [&](bool differs, PatientField field) {
    if (differs) changed.emplace_back(toString(field));
  };
  note(before.identifier != after.identifier, PatientField::Identifier);
  note(before.name != after.name, PatientField::Name);
  note(before.birth_date != after.birth_date, PatientField::BirthDate);
  note(before.sex != after.sex, PatientField::Sex);
  note(before.height_m != after.height_m, PatientField::Height);
  note(before.mass_kg != after.mass_kg, PatientField::Mass);
  note(before.affected_side != after.affected_side, PatientField::AffectedSide);
  for (std::size_t j = 0; j < kJoints; ++j)
    note(!sameRange(before.prescribed_range[j], after.prescribed_range[j]), rangeField(j));
  note(before.notes != after.notes, PatientField::Notes);
  note(before.spasm_sensitivity != after.spasm_sensitivity, PatientField::SpasmSensitivity);
  return changed;
}

std::vector<std::string> PatientRepository::modify(std::int64_t id, const std::function<void(PatientData&)>& change,
                                                   std::optional<std::int64_t> actor) {
  Transaction tx(db_);
  const Patient current = get(id);
  PatientData d = current.data;
  change(d);
  validate(d);
  const std::vector<std::string> changed = changedPatientFields(current.data, d);
  if (changed.empty()) return changed;  // nothing to write, nothing to audit
  std::string key = storedKey(db_, id);
  if (d.identifier != current.data.identifier) {
    key = key_(d.identifier);
    requireUniqueIdentifier(db_, key, d.identifier, id);
  }
  Statement up(db_,
               "UPDATE patients SET identifier = ?1, name = ?2, birth_date = ?3, sex = ?4, height_m = ?5, "
               "mass_kg = ?6, affected_side = ?7, shoulder_min_rad = ?8, shoulder_max_rad = ?9, elbow_min_rad = ?10, "
               "elbow_max_rad = ?11, wrist_min_rad = ?12, wrist_max_rad = ?13, notes = ?14, identifier_key = ?15, "
               "spasm_sensitivity = ?16 WHERE id = ?17");
  bindPatientFields(up, d, key);
  up.bindInt64(17, id).run();
  std::string details = "changed: " + joined(changed);
  if (d.identifier != current.data.identifier) details += "; identifier was '" + current.data.identifier + "'";
  AuditLog(db_).record(actor, audit_action::kPatientEdit, "patient:" + d.identifier, details);
  tx.commit();
  return changed;
}

std::vector<std::string> PatientRepository::update(std::int64_t id, const PatientData& data,
                                                   std::optional<std::int64_t> actor) {
  validate(data);  // before touching the database: the same errors as add(), in the same order
  return modify(
      id, [&](PatientData& d) { d = data; }, actor);
}

void PatientRepository::archive(std::int64_t id, std::optional<std::int64_t> actor) {
  setArchived(db_, *this, id, true, actor);
}

void PatientRepository::restore(std::int64_t id, std::optional<std::int64_t> actor) {
  setArchived(db_, *this, id, false, actor);
}

}  // namespace ulel::database
