#pragma once
// Which stored protocols a patient is assigned (schema version 9, table patient_protocols): the
// therapist's choice of the exercises a patient does, shown on the protocols and session screens.
// One row per (patient, protocol); assigning twice is refused, unassigning removes the row.
// Assignments to an archived patient are refused (an archived patient runs no session); an
// archived patient's existing assignments are kept and listed.
//
// Audit rows: 'protocol.assign' and 'protocol.unassign', subject "patient:<identifier>", details
// "protocol:<id>" (the identifiers only, never health data).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ulel::database {

class Database;

struct ProtocolAssignment {
  std::int64_t patient_id = 0;
  std::string protocol_id;                  ///< protocols.id (column protocol_name)
  std::string protocol_name;                ///< the protocol's title (protocols.name)
  std::string assigned_at;                  ///< ISO-8601 UTC
  std::optional<std::int64_t> assigned_by;  ///< therapist id; nullopt in setup mode
};

class ProtocolAssignmentRepository {
 public:
  explicit ProtocolAssignmentRepository(Database& db) : db_(db) {}

  /// Assigns protocol `protocol_id` to patient `patient_id` ('protocol.assign' audit row by `actor`).
  /// Throws NotFoundError (unknown patient or protocol), ConstraintError (already assigned, the
  /// patient is archived, unknown therapist). Nothing is written on error.
  void assign(std::int64_t patient_id, const std::string& protocol_id,
              std::optional<std::int64_t> actor = std::nullopt);
  /// Removes the assignment ('protocol.unassign'). Throws NotFoundError if there is none.
  void unassign(std::int64_t patient_id, const std::string& protocol_id,
                std::optional<std::int64_t> actor = std::nullopt);
  /// The patient's assignments, oldest first. Throws NotFoundError for an
  /// unknown patient.
  [[nodiscard]] std::vector<ProtocolAssignment> forPatient(std::int64_t patient_id) const;
  /// The patients (ids, ascending) a protocol is assigned to.
  [[nodiscard]] std::vector<std::int64_t> patientsOf(const std::string& protocol_id) const;

 private:
  Database& db_;
};

}  // namespace ulel::database
