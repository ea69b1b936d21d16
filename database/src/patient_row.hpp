#pragma once
// Reading a patients row (internal to ulel::database): the column list every patient query
// selects, in this order, and the Patient read from a statement positioned on such a row.
#include <cstdint>
#include <optional>
#include <string>

#include "ulel/database/patients.hpp"

namespace ulel::database {

class Database;
class Statement;

/// "id, identifier, ..., archived_at": the columns readPatientRow() reads, from column 0.
extern const char* const kPatientColumns;
/// How many columns kPatientColumns names (the first column after them in a query).
inline constexpr int kPatientColumnCount = 18;
/// The Patient of the current row of q (selected with kPatientColumns first).
/// Throws DatabaseError for a value the schema should not allow.
[[nodiscard]] Patient readPatientRow(const Statement& q);
/// Binds d's fields and the identifier key to ?1..?16: identifier, name, birth_date, sex, height_m,
/// mass_kg, affected_side, shoulder/elbow/wrist min and max (rad), notes, identifier_key,
/// spasm_sensitivity.
void bindPatientFields(Statement& q, const PatientData& d, const std::string& key);
/// Throws ConstraintError (the message add() and update() give) if another patient than
/// except_id has this uniqueness key or exactly this identifier.
void requireUniqueIdentifier(Database& db, const std::string& key, const std::string& identifier,
                             std::optional<std::int64_t> except_id);
/// SQL condition on the patients table selecting `filter`'s patients.
[[nodiscard]] const char* patientFilterSql(PatientFilter filter) noexcept;

}  // namespace ulel::database
