#include "protocols/protocol_service.hpp"

#include "patients/patient_identifier.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/protocols/protocol_error.hpp"
#include "ulel/protocols/protocol_file.hpp"

namespace ulel::app {

void storeProtocol(database::Database& db, const protocols::Prescription& prescription,
                   std::optional<std::int64_t> actor_id, database::ProtocolOrigin origin,
                   const model::DeviceConfig& device) {
  protocols::validateOrThrow(prescription, device);
  database::ProtocolStore(db).add(prescription.id, prescription.name, protocols::serializeProtocol(prescription),
                                  actor_id, origin);
}

protocols::PatientRange patientRangeOf(const database::Patient& patient) {
  return protocols::patientRangeFrom(patient.data.prescribed_range);
}

ProtocolService::ProtocolService(database::Database& db, AccessControl& access, model::DeviceConfig device)
    : db_(db), access_(access), device_(std::move(device)) {}

std::vector<database::StoredProtocol> ProtocolService::list(const Actor& actor) {
  access_.require(actor, Permission::ViewProtocols);
  return database::ProtocolStore(db_).list();
}

protocols::Prescription ProtocolService::get(const Actor& actor, const std::string& id) {
  return protocols::parseProtocol(storedJson(actor, id));
}

std::string ProtocolService::storedJson(const Actor& actor, const std::string& id) {
  access_.require(actor, Permission::ViewProtocols);
  return database::ProtocolStore(db_).exportJson(id);
}

std::vector<protocols::ValidationIssue> ProtocolService::check(const protocols::Prescription& prescription,
                                                               const protocols::PatientRange& patient) const {
  return protocols::validate(prescription, device_, patient);
}

void ProtocolService::add(const Actor& actor, const protocols::Prescription& prescription,
                          database::ProtocolOrigin origin) {
  access_.require(actor, Permission::ManageProtocols);
  storeProtocol(db_, prescription, actor.therapistId(), origin, device_);
}

protocols::Prescription ProtocolService::importFile(const Actor& actor, const std::string& path) {
  access_.require(actor, Permission::ManageProtocols);
  protocols::Prescription p = protocols::loadProtocol(path);
  storeProtocol(db_, p, actor.therapistId(), database::ProtocolOrigin::Imported, device_);
  return p;
}

void ProtocolService::exportFile(const Actor& actor, const std::string& id, const std::string& path) {
  const protocols::Prescription p = get(actor, id);
  protocols::saveProtocol(p, path);
  database::AuditLog(db_).record(actor.therapistId(), database::audit_action::kProtocolExport, "protocol:" + id,
                                 "to " + path);
}

database::Patient ProtocolService::patient(const Actor& actor, std::int64_t patient_id) {
  access_.require(actor, Permission::ViewPatients);
  return patientRepository(db_).get(patient_id);
}

void ProtocolService::assign(const Actor& actor, std::int64_t patient_id, const std::string& protocol_id) {
  access_.require(actor, Permission::ManageProtocols);
  const database::Patient patient = patientRepository(db_).get(patient_id);
  const protocols::Prescription p = protocols::parseProtocol(database::ProtocolStore(db_).exportJson(protocol_id));
  protocols::validateOrThrow(p, device_, patientRangeOf(patient));
  database::ProtocolAssignmentRepository(db_).assign(patient_id, protocol_id, actor.therapistId());
}

void ProtocolService::unassign(const Actor& actor, std::int64_t patient_id, const std::string& protocol_id) {
  access_.require(actor, Permission::ManageProtocols);
  database::ProtocolAssignmentRepository(db_).unassign(patient_id, protocol_id, actor.therapistId());
}

std::vector<database::ProtocolAssignment> ProtocolService::assigned(const Actor& actor, std::int64_t patient_id) {
  access_.require(actor, Permission::ViewProtocols);
  return database::ProtocolAssignmentRepository(db_).forPatient(patient_id);
}

}  // namespace ulel::app
