#include "ulel/database/patients.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "patient_row.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/database/transaction.hpp"
#include "ulel/joints.hpp"

namespace ulel::database {

const char* const kPatientColumns =
    "id, identifier, name, birth_date, sex, height_m, mass_kg, affected_side, shoulder_min_rad, shoulder_max_rad, "
    "elbow_min_rad, elbow_max_rad, wrist_min_rad, wrist_max_rad, notes, created_at, spasm_sensitivity, archived_at";

namespace {

Sex parseSex(const std::string& s) {
  for (auto v : {Sex::Female, Sex::Male, Sex::Other, Sex::Unspecified}) {
    if (s == toText(v)) return v;
  }
  throw DatabaseError("unknown patient sex '" + s + "' in database");
}

AffectedSide parseSide(const std::string& s) {
  for (auto v : {AffectedSide::Left, AffectedSide::Right, AffectedSide::Both, AffectedSide::None}) {
    if (s == toText(v)) return v;
  }
  throw DatabaseError("unknown affected side '" + s + "' in database");
}

bool validDate(const std::string& d) {
  if (d.size() != 10 || d[4] != '-' || d[7] != '-') return false;
  for (std::size_t i : {0U, 1U, 2U, 3U, 5U, 6U, 8U, 9U}) {
    if (d[i] < '0' || d[i] > '9') return false;
  }
  const int month = std::stoi(d.substr(5, 2));
  const int day = std::stoi(d.substr(8, 2));
  const int year = std::stoi(d.substr(0, 4));
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return year >= 1900 && month >= 1 && month <= 12 && day >= 1 &&
         day <= kDays[month - 1] + ((month == 2 && leap) ? 1 : 0);
}

/// Today's date (UTC) as YYYY-MM-DD: dates compare as text.
std::string todayUtc() {
  const auto today = std::chrono::floor<std::chrono::days>(std::chrono::system_clock::now());
  const std::chrono::year_month_day ymd{today};
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04d-%02u-%02u", static_cast<int>(ymd.year()), static_cast<unsigned>(ymd.month()),
                static_cast<unsigned>(ymd.day()));
  return buf;
}

// code: patient.height.out_of_range {value_m, max_m} or patient.mass.out_of_range {value_kg, max_kg}.
void checkPositive(const std::optional<double>& v, const char* field, double max, const char* range_text,
                   const char* code, const char* unit) {
  if (v && !(std::isfinite(*v) && *v > 0.0 && *v <= max)) {
    throw ValidationError(
        code, {{std::string("value_") + unit, *v}, {std::string("max_") + unit, max}},
        std::string("patient ") + field + " must be a finite value in " + range_text + ", got " + std::to_string(*v));
  }
}

}  // namespace

Patient readPatientRow(const Statement& q) {
  Patient p;
  p.id = q.columnInt64(0);
  p.data.identifier = q.columnText(1);
  p.data.name = q.columnText(2);
  p.data.birth_date = q.columnOptionalText(3);
  p.data.sex = parseSex(q.columnText(4));
  p.data.height_m = q.columnOptionalDouble(5);
  p.data.mass_kg = q.columnOptionalDouble(6);
  p.data.affected_side = parseSide(q.columnText(7));
  for (int j = 0; j < kJoints; ++j) {
    if (!q.isNull(8 + 2 * j) && !q.isNull(9 + 2 * j)) {
      p.data.prescribed_range[static_cast<std::size_t>(j)] =
          JointRange{q.columnDouble(8 + 2 * j), q.columnDouble(9 + 2 * j)};
    }
  }
  p.data.notes = q.columnText(14);
  p.created_at = q.columnText(15);
  const std::string sensitivity = q.columnText(16);
  const auto parsed = session::parseSpasmSensitivity(sensitivity);
  if (!parsed) throw DatabaseError("unknown spasm sensitivity '" + sensitivity + "' in database");
  p.data.spasm_sensitivity = *parsed;
  p.archived_at = q.columnOptionalText(17);
  return p;
}

void bindPatientFields(Statement& q, const PatientData& d, const std::string& key) {
  q.bindText(1, d.identifier).bindText(2, d.name).bindOptionalText(3, d.birth_date).bindText(4, toText(d.sex));
  q.bindOptionalDouble(5, d.height_m).bindOptionalDouble(6, d.mass_kg).bindText(7, toText(d.affected_side));
  for (int j = 0; j < kJoints; ++j) {
    const auto& r = d.prescribed_range[static_cast<std::size_t>(j)];
    q.bindOptionalDouble(8 + 2 * j, r ? std::optional<double>(r->min_rad) : std::nullopt);
    q.bindOptionalDouble(9 + 2 * j, r ? std::optional<double>(r->max_rad) : std::nullopt);
  }
  q.bindText(14, d.notes).bindText(15, key).bindText(16, session::toString(d.spasm_sensitivity));
}

void requireUniqueIdentifier(Database& db, const std::string& key, const std::string& identifier,
                             std::optional<std::int64_t> except_id) {
  Statement dup(db, "SELECT identifier FROM patients WHERE (identifier_key = ?1 OR identifier = ?2) AND id IS NOT ?3");
  dup.bindText(1, key).bindText(2, identifier);
  if (except_id) dup.bindInt64(3, *except_id);
  if (dup.step()) {
    const std::string existing = dup.columnText(0);
    throw ConstraintError("patient.identifier.duplicate", {{"identifier", identifier}, {"existing", existing}},
                          "a patient with identifier '" + existing + "' already exists" +
                              (existing == identifier ? "" : " (identifiers are compared without regard to case)"));
  }
}

const char* patientFilterSql(PatientFilter filter) noexcept {
  switch (filter) {
    case PatientFilter::Active:
      return "archived_at IS NULL";
    case PatientFilter::Archived:
      return "archived_at IS NOT NULL";
    case PatientFilter::All:
      return "1";
  }
  return "1";
}

const char* toText(Sex sex) noexcept {
  switch (sex) {
    case Sex::Female:
      return "female";
    case Sex::Male:
      return "male";
    case Sex::Other:
      return "other";
    case Sex::Unspecified:
      return "unspecified";
  }
  return "unspecified";
}

const char* toText(AffectedSide side) noexcept {
  switch (side) {
    case AffectedSide::Left:
      return "left";
    case AffectedSide::Right:
      return "right";
    case AffectedSide::Both:
      return "both";
    case AffectedSide::None:
      return "none";
  }
  return "none";
}

void PatientRepository::validate(const PatientData& d) {
  if (const auto problem = identifierProblem(d.identifier)) {
    throw ValidationError(
        "patient.identifier.invalid",
        {{"problem", *problem}, {"max_characters", static_cast<std::int64_t>(kMaxIdentifierCharacters)}},
        "patient identifier " + *problem + " (an identifier is 1 to " + std::to_string(kMaxIdentifierCharacters) +
            " characters, without control or invisible characters or white space at either end)");
  }
  if (d.name.empty()) throw ValidationError("patient.name.empty", {}, "patient name must not be empty");
  if (!utf8Length(d.name)) throw ValidationError("patient.name.not_utf8", {}, "patient name is not valid UTF-8 text");
  if (d.birth_date && !validDate(*d.birth_date)) {
    throw ValidationError(
        "patient.birth_date.invalid", {{"value", *d.birth_date}},
        "patient birth date must be a date YYYY-MM-DD from 1900-01-01 on, got '" + *d.birth_date + "'");
  }
  if (d.birth_date && *d.birth_date > todayUtc()) {
    throw ValidationError("patient.birth_date.future", {{"value", *d.birth_date}, {"today", todayUtc()}},
                          "patient birth date " + *d.birth_date + " is in the future (today is " + todayUtc() + ")");
  }
  checkPositive(d.height_m, "height", 3.0, "(0, 3] m", "patient.height.out_of_range", "m");
  checkPositive(d.mass_kg, "mass", 500.0, "(0, 500] kg", "patient.mass.out_of_range", "kg");
  for (std::size_t j = 0; j < kJoints; ++j) {
    const auto& r = d.prescribed_range[j];
    if (!r) continue;
    const std::string joint(kJointNames[j]);
    constexpr double kMax = 2.0 * std::numbers::pi;
    if (!std::isfinite(r->min_rad) || !std::isfinite(r->max_rad) || std::abs(r->min_rad) > kMax ||
        std::abs(r->max_rad) > kMax) {
      throw ValidationError("patient.range.out_of_bounds",
                            {{"joint", joint}, {"min_rad", r->min_rad}, {"max_rad", r->max_rad}, {"bound_rad", kMax}},
                            "patient " + joint + " prescribed range must be finite and within +-2 pi rad, got [" +
                                std::to_string(r->min_rad) + ", " + std::to_string(r->max_rad) + "] rad");
    }
    if (!(r->min_rad < r->max_rad)) {
      throw ValidationError("patient.range.min_not_below_max",
                            {{"joint", joint}, {"min_rad", r->min_rad}, {"max_rad", r->max_rad}},
                            "patient " + joint + " prescribed range min " + std::to_string(r->min_rad) +
                                " rad must be below max " + std::to_string(r->max_rad) + " rad");
    }
  }
}

std::int64_t PatientRepository::add(const PatientData& d, std::optional<std::int64_t> actor) {
  validate(d);
  const std::string key = key_(d.identifier);
  Transaction tx(db_);
  requireUniqueIdentifier(db_, key, d.identifier, std::nullopt);
  Statement ins(
      db_,
      "INSERT INTO patients (identifier, name, birth_date, sex, height_m, mass_kg, affected_side, "
      "shoulder_min_rad, shoulder_max_rad, elbow_min_rad, elbow_max_rad, wrist_min_rad, wrist_max_rad, "
      "notes, identifier_key, spasm_sensitivity) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, "
      "?14, ?15, ?16)");
  bindPatientFields(ins, d, key);
  ins.run();
  const std::int64_t id = db_.lastInsertRowId();
  AuditLog(db_).record(actor, "patient.create", "patient:" + d.identifier, d.name);
  tx.commit();
  return id;
}

Patient PatientRepository::get(std::int64_t id) const {
  Statement q(db_, std::string("SELECT ") + kPatientColumns + " FROM patients WHERE id = ?1");
  if (!q.bindInt64(1, id).step())
    throw NotFoundError("database.not_found.patient", {{"id", id}}, "no patient with id " + std::to_string(id));
  return readPatientRow(q);
}

Patient PatientRepository::getByIdentifier(const std::string& identifier) const {
  // The key first: an old row whose identifier differs only in case from another has a
  // disambiguated key (migration 4), and is still found by its exact identifier.
  Statement q(db_, std::string("SELECT ") + kPatientColumns +
                       " FROM patients WHERE identifier_key = ?1 OR identifier = ?2 "
                       "ORDER BY identifier = ?2 DESC LIMIT 1");
  if (!q.bindText(1, key_(identifier)).bindText(2, identifier).step())
    throw NotFoundError("database.not_found.patient_identifier", {{"identifier", identifier}},
                        "no patient with identifier '" + identifier + "'");
  return readPatientRow(q);
}

std::vector<Patient> PatientRepository::list(PatientFilter filter) const {
  Statement q(db_, std::string("SELECT ") + kPatientColumns + " FROM patients WHERE " + patientFilterSql(filter) +
                       " ORDER BY identifier");
  std::vector<Patient> out;
  while (q.step()) out.push_back(readPatientRow(q));
  return out;
}

}  // namespace ulel::database
