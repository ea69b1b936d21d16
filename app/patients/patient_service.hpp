#pragma once
// The patients of the station as a service for every front end: add, edit, archive and
// restore, get, list and the overview of the patients screen. Each call checks the actor's
// permission first (ViewPatients to read, ManagePatients to change), normalizes the patient
// identifier (patients/patient_identifier.hpp), then reads or writes; the repository validates
// and audits ('patient.create', 'patient.edit', 'patient.archive', 'patient.restore', by the
// actor). Refusals: AccessDenied (nothing written but the 'access.denied' row), or
// database::DatabaseError (ValidationError naming the field, ConstraintError, NotFoundError);
// nothing is written then.
#include <QString>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "access/access_control.hpp"
#include "storage/station_database.hpp"
#include "ulel/database/patient_overview.hpp"
#include "ulel/database/patients.hpp"

namespace ulel::app {

// The patient records, for the front ends (which include no ulel/database/ header).
using PatientRecord = database::Patient;
using PatientData = database::PatientData;
using PatientFilter = database::PatientFilter;
using PatientOverview = database::PatientOverview;
using JointRange = database::JointRange;
using RteTrend = database::RteTrend;
using RecentRte = database::RecentRte;
using RecentMcv = database::RecentMcv;
using ConstraintError = database::ConstraintError;
using database::changedPatientFields;

class PatientService {
 public:
  PatientService(Database& db, AccessControl& access) : db_(db), access_(access) {}

  /// Adds a patient (ManagePatients); the identifier is normalized first. Returns the id.
  std::int64_t add(const Actor& actor, PatientData data);
  /// Replaces the fields that `change` alters of the stored record, read in the write
  /// transaction (ManagePatients; the identifier it sets is normalized). Returns the names of
  /// the changed fields; nothing is written if none changed.
  std::vector<std::string> modify(const Actor& actor, std::int64_t id, const std::function<void(PatientData&)>& change);
  /// Archives (true) or restores (false) a patient (ManagePatients). ConstraintError if it
  /// already is archived / active.
  void setArchived(const Actor& actor, std::int64_t id, bool archived);

  /// One patient by id (ViewPatients). Throws NotFoundError.
  [[nodiscard]] PatientRecord get(const Actor& actor, std::int64_t id);
  /// One patient by the identifier as typed (normalized, then found without regard to case;
  /// ViewPatients). Throws NotFoundError.
  [[nodiscard]] PatientRecord byIdentifier(const Actor& actor, const QString& typed);
  /// The patients of `filter`, by identifier (ViewPatients).
  [[nodiscard]] std::vector<PatientRecord> list(const Actor& actor, PatientFilter filter = PatientFilter::Active);
  /// The patients screen's rows: each patient with the last session and RTE trends (ViewPatients).
  [[nodiscard]] std::vector<PatientOverview> overview(const Actor& actor, PatientFilter filter = PatientFilter::Active);

 private:
  Database& db_;
  AccessControl& access_;
};

}  // namespace ulel::app
