#include "patients/patient_service.hpp"

#include "patients/patient_identifier.hpp"

namespace ulel::app {
namespace {

void normalize(PatientData& d) { d.identifier = normalizePatientIdentifier(QString::fromStdString(d.identifier)); }

}  // namespace

std::int64_t PatientService::add(const Actor& actor, PatientData data) {
  access_.require(actor, Permission::ManagePatients);
  normalize(data);
  return patientRepository(db_).add(data, actor.therapistId());
}

std::vector<std::string> PatientService::modify(const Actor& actor, std::int64_t id,
                                                const std::function<void(PatientData&)>& change) {
  access_.require(actor, Permission::ManagePatients);
  return patientRepository(db_).modify(
      id,
      [&](PatientData& d) {
        change(d);
        normalize(d);
      },
      actor.therapistId());
}

void PatientService::setArchived(const Actor& actor, std::int64_t id, bool archived) {
  access_.require(actor, Permission::ManagePatients);
  database::PatientRepository repo = patientRepository(db_);
  if (archived)
    repo.archive(id, actor.therapistId());
  else
    repo.restore(id, actor.therapistId());
}

PatientRecord PatientService::get(const Actor& actor, std::int64_t id) {
  access_.require(actor, Permission::ViewPatients);
  return patientRepository(db_).get(id);
}

PatientRecord PatientService::byIdentifier(const Actor& actor, const QString& typed) {
  access_.require(actor, Permission::ViewPatients);
  return patientRepository(db_).getByIdentifier(normalizePatientIdentifier(typed));
}

std::vector<PatientRecord> PatientService::list(const Actor& actor, PatientFilter filter) {
  access_.require(actor, Permission::ViewPatients);
  return patientRepository(db_).list(filter);
}

std::vector<PatientOverview> PatientService::overview(const Actor& actor, PatientFilter filter) {
  access_.require(actor, Permission::ViewPatients);
  return database::patientOverview(db_, filter);
}

}  // namespace ulel::app
