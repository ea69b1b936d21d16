#include "session/session_choices.hpp"

#include <QString>

#include "patients/patient_identifier.hpp"
#include "session/device_document.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/protocols/protocol_file.hpp"

namespace ulel::app {

std::vector<PatientChoice> patientChoices(database::Database& db, const Actor& actor) {
  AccessControl(db).require(actor, Permission::RunSessions);
  std::vector<PatientChoice> out;
  for (const auto& p : patientRepository(db).list()) out.push_back({p.id, p.data.identifier, p.data.name});
  return out;
}

std::vector<ProtocolChoice> protocolChoices(database::Database& db, const Actor& actor) {
  AccessControl(db).require(actor, Permission::RunSessions);
  std::vector<ProtocolChoice> out;
  for (const auto& p : database::ProtocolStore(db).list()) out.push_back({p.id, p.name});
  return out;
}

std::optional<std::string> patientIdentifierOf(database::Database& db, const Actor& actor, std::int64_t patient_id) {
  AccessControl(db).require(actor, Permission::RunSessions);
  try {
    return patientRepository(db).get(patient_id).data.identifier;
  } catch (const database::NotFoundError&) {
    return std::nullopt;
  }
}

SessionRecord storedSession(database::Database& db, const Actor& actor, std::int64_t session_id) {
  AccessControl(db).require(actor, Permission::RunSessions);
  return database::SessionRepository(db).get(session_id);
}

void requireMayRunSession(database::Database& db, const Actor& actor, const SessionRequest& request) {
  AccessControl access(db);
  access.require(actor, Permission::RunSessions);
  // A device configuration other than the default (the station robot's device file): allowed for everyone who
  // may run sessions once an administrator approved the file.
  if (request.device) access.requireDeviceConfig(actor, deviceDocumentOf(request));
}

SessionInputs loadSessionInputs(database::Database& db, const SessionRequest& request) {
  SessionInputs in;
  in.patient = patientRepository(db).getByIdentifier(
      normalizePatientIdentifier(QString::fromStdString(request.patient_identifier)));
  in.prescription = protocols::parseProtocol(database::ProtocolStore(db).get(request.protocol_id).document_json);
  return in;
}

std::optional<std::string> databaseProblem(const std::string& db_path) {
  try {
    database::DatabaseOptions o;
    o.create_if_missing = false;
    o.read_only = true;
    database::Database db(db_path, o);
    if (auto problem = db.quickCheck()) return "quick_check: " + *problem;
    database::Database writer(
        db_path, database::DatabaseOptions{.create_if_missing = false, .mark_running_sessions_interrupted = false});
    if (writer.readOnly()) return "the database file is read-only";
    return std::nullopt;
  } catch (const std::exception& e) {
    return std::string(e.what());
  }
}

}  // namespace ulel::app
