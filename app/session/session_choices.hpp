#pragma once
// What a front end's session screen reads from storage, through the session layer (no front end
// constructs a repository): the patients and protocols it may offer, a chosen patient's identifier,
// a stored session's record (its outcome and note after a change). Not RT; the caller's connection.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "access/access_control.hpp"
#include "session/session_records.hpp"
#include "session/session_request.hpp"
#include "ulel/protocols/prescription.hpp"

namespace ulel::database {
class Database;
}

namespace ulel::app {

struct PatientChoice {
  std::int64_t id = 0;
  std::string identifier;
  std::string name;
};
struct ProtocolChoice {
  std::string id;
  std::string name;
};

// Each read is the session screen's: it throws AccessError / AccessDenied unless the actor may run sessions.
/// The active patients, in the repository's order.
[[nodiscard]] std::vector<PatientChoice> patientChoices(database::Database& db, const Actor& actor);
/// The stored protocols, in the store's order.
[[nodiscard]] std::vector<ProtocolChoice> protocolChoices(database::Database& db, const Actor& actor);
/// The identifier of the patient with this row id; nullopt if there is none (any more).
[[nodiscard]] std::optional<std::string> patientIdentifierOf(database::Database& db, const Actor& actor,
                                                             std::int64_t patient_id);
/// The stored session (throws database::NotFoundError for an unknown id).
[[nodiscard]] SessionRecord storedSession(database::Database& db, const Actor& actor, std::int64_t session_id);

/// The service's step 1 without a session (session_service.hpp): throws AccessError / AccessDenied unless
/// the actor may run sessions, and use the request's device configuration.
void requireMayRunSession(database::Database& db, const Actor& actor, const SessionRequest& request);
/// The service's step 2's reads: the patient (identifier normalized) and the parsed protocol. Throws
/// database::NotFoundError, and what parsing the stored document throws.
struct SessionInputs {
  Patient patient;
  protocols::Prescription prescription;
};
[[nodiscard]] SessionInputs loadSessionInputs(database::Database& db, const SessionRequest& request);
/// The database's health, for a worker thread: nullopt if the file at db_path is writable and PRAGMA
/// quick_check finds nothing, otherwise why not (English). Opens its own connections.
[[nodiscard]] std::optional<std::string> databaseProblem(const std::string& db_path);

}  // namespace ulel::app
