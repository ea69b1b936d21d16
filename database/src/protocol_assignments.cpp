#include "ulel/database/protocol_assignments.hpp"

#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/database/transaction.hpp"

namespace ulel::database {
namespace {

struct PatientState {
  std::string identifier;
  bool archived = false;
};

PatientState patientState(Database& db, std::int64_t patient_id) {
  Statement q(db, "SELECT identifier, archived_at IS NOT NULL FROM patients WHERE id = ?1");
  if (!q.bindInt64(1, patient_id).step())
    throw NotFoundError("database.not_found.patient", {{"id", patient_id}},
                        "no patient with id " + std::to_string(patient_id));
  return {q.columnText(0), q.columnInt64(1) != 0};
}

void requireProtocol(Database& db, const std::string& protocol_id) {
  Statement q(db, "SELECT 1 FROM protocols WHERE id = ?1");
  if (!q.bindText(1, protocol_id).step())
    throw NotFoundError("database.not_found.protocol", {{"id", protocol_id}},
                        "no protocol with id '" + protocol_id + "'");
}

bool assigned(Database& db, std::int64_t patient_id, const std::string& protocol_id) {
  Statement q(db, "SELECT 1 FROM patient_protocols WHERE patient_id = ?1 AND protocol_name = ?2");
  return q.bindInt64(1, patient_id).bindText(2, protocol_id).step();
}

}  // namespace

void ProtocolAssignmentRepository::assign(std::int64_t patient_id, const std::string& protocol_id,
                                          std::optional<std::int64_t> actor) {
  Transaction tx(db_);
  const PatientState patient = patientState(db_, patient_id);
  requireProtocol(db_, protocol_id);
  if (patient.archived)
    throw ConstraintError("patient " + patient.identifier + " is archived: restore the patient to assign a protocol");
  if (assigned(db_, patient_id, protocol_id))
    throw ConstraintError("protocol '" + protocol_id + "' is already assigned to patient " + patient.identifier);
  Statement ins(db_, "INSERT INTO patient_protocols (patient_id, protocol_name, assigned_by) VALUES (?1, ?2, ?3)");
  try {
    ins.bindInt64(1, patient_id).bindText(2, protocol_id).bindOptionalInt64(3, actor).run();
  } catch (const ConstraintError& e) {
    throw ConstraintError("assigning protocol '" + protocol_id + "': unknown therapist id " +
                              std::to_string(actor.value_or(0)) + " (" + e.what() + ")",
                          e.sqliteCode());
  }
  AuditLog(db_).record(actor, audit_action::kProtocolAssign, "patient:" + patient.identifier,
                       "protocol:" + protocol_id);
  tx.commit();
}

void ProtocolAssignmentRepository::unassign(std::int64_t patient_id, const std::string& protocol_id,
                                            std::optional<std::int64_t> actor) {
  Transaction tx(db_);
  const PatientState patient = patientState(db_, patient_id);
  if (!assigned(db_, patient_id, protocol_id))
    throw NotFoundError("protocol '" + protocol_id + "' is not assigned to patient " + patient.identifier);
  Statement del(db_, "DELETE FROM patient_protocols WHERE patient_id = ?1 AND protocol_name = ?2");
  del.bindInt64(1, patient_id).bindText(2, protocol_id).run();
  AuditLog(db_).record(actor, audit_action::kProtocolUnassign, "patient:" + patient.identifier,
                       "protocol:" + protocol_id);
  tx.commit();
}

std::vector<ProtocolAssignment> ProtocolAssignmentRepository::forPatient(std::int64_t patient_id) const {
  (void)patientState(db_, patient_id);
  Statement q(db_,
              "SELECT a.patient_id, a.protocol_name, p.name, a.assigned_at, a.assigned_by FROM patient_protocols a "
              "JOIN protocols p ON p.id = a.protocol_name WHERE a.patient_id = ?1 "
              "ORDER BY a.assigned_at, a.rowid");
  q.bindInt64(1, patient_id);
  std::vector<ProtocolAssignment> out;
  while (q.step())
    out.push_back({q.columnInt64(0), q.columnText(1), q.columnText(2), q.columnText(3), q.columnOptionalInt64(4)});
  return out;
}

std::vector<std::int64_t> ProtocolAssignmentRepository::patientsOf(const std::string& protocol_id) const {
  Statement q(db_, "SELECT patient_id FROM patient_protocols WHERE protocol_name = ?1 ORDER BY patient_id");
  q.bindText(1, protocol_id);
  std::vector<std::int64_t> out;
  while (q.step()) out.push_back(q.columnInt64(0));
  return out;
}

}  // namespace ulel::database
