#pragma once
// The protocols of the station as a service for every front end: listing, reading, storing
// (validated against the device, audited with the actor), import and export of protocol files,
// and the patients' assignments. Each call checks the actor's permission first
// (AccessControl::require: ViewProtocols to read, ManageProtocols to change).
//
// Storing follows one rule (storeProtocol below, which `ulel protocol add/import` use too): the
// prescription is validated against the device (Table 2.2 range less the margin, speed limits,
// session length) and stored as serializeProtocol() text; nothing is written on any error. A
// patient's own prescribed range is checked when the protocol is assigned to that patient, as
// when a session is run for the patient.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "access/access_control.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/protocol_assignments.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/protocols/prescription.hpp"
#include "ulel/protocols/validation.hpp"

namespace ulel::database {
class Database;
}  // namespace ulel::database

namespace ulel::app {

/// Validates `prescription` against `device` and stores it (created or imported, audited by
/// `actor_id`). Throws protocols::ProtocolError ("protocol.refused" with every issue) or
/// database::DatabaseError (duplicate id, empty name, ...); nothing is written then.
void storeProtocol(database::Database& db, const protocols::Prescription& prescription,
                   std::optional<std::int64_t> actor_id, database::ProtocolOrigin origin,
                   const model::DeviceConfig& device = model::defaultDeviceConfig());

/// The patient's prescribed ranges as validation limits (a joint without one: no patient limit).
[[nodiscard]] protocols::PatientRange patientRangeOf(const database::Patient& patient);

class ProtocolService {
 public:
  ProtocolService(database::Database& db, AccessControl& access,
                  model::DeviceConfig device = model::defaultDeviceConfig());

  [[nodiscard]] const model::DeviceConfig& device() const noexcept { return device_; }

  /// Every stored protocol, by id (ViewProtocols).
  [[nodiscard]] std::vector<database::StoredProtocol> list(const Actor& actor);
  /// A stored protocol's prescription (ViewProtocols). Throws database::NotFoundError.
  [[nodiscard]] protocols::Prescription get(const Actor& actor, const std::string& id);
  /// Its stored JSON text, byte for byte (ViewProtocols).
  [[nodiscard]] std::string storedJson(const Actor& actor, const std::string& id);

  /// Every issue of `prescription` against the device and, if given, a patient's range: the
  /// checks storing and running a session make (no permission needed: nothing is read or written).
  [[nodiscard]] std::vector<protocols::ValidationIssue> check(const protocols::Prescription& prescription,
                                                              const protocols::PatientRange& patient = {}) const;

  /// storeProtocol() after ManageProtocols.
  void add(const Actor& actor, const protocols::Prescription& prescription,
           database::ProtocolOrigin origin = database::ProtocolOrigin::Created);
  /// Reads a protocol file (protocols::loadProtocol) and stores it as imported (ManageProtocols).
  /// Returns the stored prescription. Throws ProtocolError (malformed file, refused content) or
  /// DatabaseError; nothing is written then.
  protocols::Prescription importFile(const Actor& actor, const std::string& path);
  /// Writes the stored protocol to `path` (protocols::saveProtocol: atomic) and audits
  /// 'protocol.export' (ViewProtocols). Throws ProtocolError naming the path, NotFoundError.
  void exportFile(const Actor& actor, const std::string& id, const std::string& path);

  /// The patient (ViewPatients), whose prescribed range patientRangeOf() gives. Throws NotFoundError.
  [[nodiscard]] database::Patient patient(const Actor& actor, std::int64_t patient_id);
  /// Assigns a stored protocol to a patient (ManageProtocols). Refused, with every issue, if the
  /// protocol lies outside the patient's prescribed range (as the session would refuse it).
  void assign(const Actor& actor, std::int64_t patient_id, const std::string& protocol_id);
  /// Removes an assignment (ManageProtocols).
  void unassign(const Actor& actor, std::int64_t patient_id, const std::string& protocol_id);
  /// The patient's assigned protocols (ViewProtocols).
  [[nodiscard]] std::vector<database::ProtocolAssignment> assigned(const Actor& actor, std::int64_t patient_id);

 private:
  database::Database& db_;
  AccessControl& access_;
  model::DeviceConfig device_;
};

}  // namespace ulel::app
