#pragma once
// Patients: add / edit / archive / restore / get / list. Input is validated before anything is
// written; a bad field throws ValidationError naming the field, a duplicate identifier
// ConstraintError, an unknown id NotFoundError. Identifiers follow patient_identifier.hpp:
// unique without regard to case (over the key the repository's key function computes),
// and looked up by that key, so "p1" finds "P1".
//
// Patients are archived, never deleted: an archived patient keeps every session and result
// (reports still show them), is left out of list() unless asked for, and no session can be
// started for one (the schema refuses the session row; the app checks it first, with a clear
// message). restore() makes the patient active again.
//
// Audit rows: 'patient.create' (details: the name), 'patient.edit' (details: the names of the
// changed fields, "changed: name, elbow_range", and the former identifier when it changed;
// never the values: the audit trail is append-only and cannot be corrected or erased, so health
// data stays in the patient record alone), 'patient.archive', 'patient.restore'. The subject is
// "patient:<identifier>" (after an edit, the new identifier).
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ulel/database/patient_identifier.hpp"
#include "ulel/name_table.hpp"
#include "ulel/session/spasm_detector.hpp"
#include "ulel/types.hpp"

namespace ulel::database {

class Database;

enum class Sex { Female, Male, Other, Unspecified };
enum class AffectedSide { Left, Right, Both, None };

/// The fields of a patient record, in PatientData's order, and their stable names: the audit
/// trail's "changed: …" (changedPatientFields()), the CLI's JSON keys and the GUI's form fields.
enum class PatientField {
  Identifier,
  Name,
  BirthDate,
  Sex,
  Height,
  Mass,
  AffectedSide,
  ShoulderRange,
  ElbowRange,
  WristRange,
  Notes,
  SpasmSensitivity,
};

inline constexpr std::array<NamedKind<PatientField>, 12> kPatientFields{{
    {PatientField::Identifier, "identifier"},
    {PatientField::Name, "name"},
    {PatientField::BirthDate, "birth_date"},
    {PatientField::Sex, "sex"},
    {PatientField::Height, "height_m"},
    {PatientField::Mass, "mass_kg"},
    {PatientField::AffectedSide, "affected_side"},
    {PatientField::ShoulderRange, "shoulder_range"},
    {PatientField::ElbowRange, "elbow_range"},
    {PatientField::WristRange, "wrist_range"},
    {PatientField::Notes, "notes"},
    {PatientField::SpasmSensitivity, "spasm_sensitivity"},
}};

[[nodiscard]] constexpr std::string_view toString(PatientField field) noexcept { return nameIn(kPatientFields, field); }

/// nullopt for a name not in the table.
[[nodiscard]] constexpr std::optional<PatientField> parsePatientField(std::string_view name) noexcept {
  return kindIn(kPatientFields, name);
}

/// The range field of joint j (0 shoulder, 1 elbow, 2 wrist).
[[nodiscard]] constexpr PatientField rangeField(std::size_t joint) noexcept {
  return joint == 0 ? PatientField::ShoulderRange : joint == 1 ? PatientField::ElbowRange : PatientField::WristRange;
}

/// Prescribed range of motion of one joint (rad); min < max.
struct JointRange {
  double min_rad = 0.0;
  double max_rad = 0.0;
};

struct PatientData {
  std::string identifier;  ///< unique (see patient_identifier.hpp), e.g. hospital number "P-001"
  std::string name;
  std::optional<std::string> birth_date;  ///< "YYYY-MM-DD", from 1900-01-01 to today (UTC)
  Sex sex = Sex::Unspecified;
  std::optional<double> height_m;  ///< (0, 3] m
  std::optional<double> mass_kg;   ///< (0, 500] kg
  AffectedSide affected_side = AffectedSide::None;
  std::array<std::optional<JointRange>, kJoints> prescribed_range{};  ///< shoulder, elbow, wrist; |bound| <= 2 pi
  std::string notes;
  /// How readily the session reacts to a spasm (thresholds in ulel/session/spasm_detector.hpp).
  session::SpasmSensitivity spasm_sensitivity = session::SpasmSensitivity::Medium;
};

struct Patient {
  std::int64_t id = 0;
  PatientData data;
  std::string created_at;                  ///< ISO-8601 UTC
  std::optional<std::string> archived_at;  ///< ISO-8601 UTC while archived; nullopt: active
  [[nodiscard]] bool archived() const noexcept { return archived_at.has_value(); }
};

/// Which patients a listing holds.
enum class PatientFilter { Active, Archived, All };

class PatientRepository {
 public:
  /// `key` computes the uniqueness key of an identifier (default: A-Z folded only).
  explicit PatientRepository(Database& db, IdentifierKeyFunction key = &asciiCaseFoldKey) : db_(db), key_(key) {}

  /// Returns the new patient's id; writes a 'patient.create' audit entry by `actor` (therapist id).
  std::int64_t add(const PatientData& data, std::optional<std::int64_t> actor = std::nullopt);
  [[nodiscard]] Patient get(std::int64_t id) const;
  /// By key (so without regard to case), or else by the exact identifier.
  [[nodiscard]] Patient getByIdentifier(const std::string& identifier) const;
  /// The patients of `filter` (by default the active ones) ordered by identifier.
  [[nodiscard]] std::vector<Patient> list(PatientFilter filter = PatientFilter::Active) const;

  /// Replaces patient `id`'s data with `data`, validated exactly as add() validates (same checks,
  /// same errors); the identifier stays unique as for add() (this patient's own identifier may
  /// change case). Returns the names of the fields that changed (changedPatientFields() order) and
  /// writes one 'patient.edit' audit row by `actor`, or changes and writes nothing if no field
  /// differs. On any error nothing is written. Archived patients can be edited too.
  std::vector<std::string> update(std::int64_t id, const PatientData& data,
                                  std::optional<std::int64_t> actor = std::nullopt);
  /// update() of what `change` makes of the current data, read inside the same write
  /// transaction: an edit of some fields never undoes another process's edit of others.
  std::vector<std::string> modify(std::int64_t id, const std::function<void(PatientData&)>& change,
                                  std::optional<std::int64_t> actor = std::nullopt);
  /// Archives patient `id` ('patient.archive' audit row). ConstraintError if already archived.
  void archive(std::int64_t id, std::optional<std::int64_t> actor = std::nullopt);
  /// Makes an archived patient active again ('patient.restore'). ConstraintError if not archived.
  void restore(std::int64_t id, std::optional<std::int64_t> actor = std::nullopt);

  /// Throws ValidationError naming the first bad field.
  static void validate(const PatientData& data);

 private:
  Database& db_;
  IdentifierKeyFunction key_;
};

/// The fields of `after` that differ from `before`, by name, in PatientData's order: identifier,
/// name, birth_date, sex, height_m, mass_kg, affected_side, shoulder_range, elbow_range,
/// wrist_range, notes, spasm_sensitivity.
[[nodiscard]] std::vector<std::string> changedPatientFields(const PatientData& before, const PatientData& after);

[[nodiscard]] const char* toText(Sex sex) noexcept;
[[nodiscard]] const char* toText(AffectedSide side) noexcept;

}  // namespace ulel::database
