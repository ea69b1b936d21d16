#pragma once
// The services of one database connection, for a front end: access control, patients,
// accounts, protocols, reports, the audit trail and device approvals. A front end (the GUI's
// station, a worker thread of it, a CLI command) owns one StationServices per connection and
// calls these; none of them is thread-safe (one thread per connection).
#include <memory>

#include "access/access_control.hpp"
#include "accounts/account_service.hpp"
#include "audit/audit_service.hpp"
#include "devices/device_approval_service.hpp"
#include "patients/patient_service.hpp"
#include "protocols/protocol_service.hpp"
#include "report/report_service.hpp"
#include "storage/station_database.hpp"

namespace ulel::app {

// The protocol records, for the front ends (which include no ulel/database/ header).
using ProtocolOrigin = database::ProtocolOrigin;
using StoredProtocol = database::StoredProtocol;

class StationServices {
 public:
  /// Takes the connection (openStationDatabase()). cost: Argon2 cost of the passwords set here.
  explicit StationServices(std::unique_ptr<Database> db, PasswordCost cost = PasswordCost::Interactive)
      : db_(std::move(db)),
        access_(*db_, cost),
        patients_(*db_, access_),
        accounts_(access_),
        protocols_(*db_, access_),
        reports_(*db_, access_),
        audit_(*db_, access_),
        devices_(*db_, access_) {}
  StationServices(const StationServices&) = delete;
  StationServices& operator=(const StationServices&) = delete;

  /// The connection itself, for the session service (which records on it).
  [[nodiscard]] Database& database() noexcept { return *db_; }
  [[nodiscard]] AccessControl& access() noexcept { return access_; }
  [[nodiscard]] PatientService& patients() noexcept { return patients_; }
  [[nodiscard]] AccountService& accounts() noexcept { return accounts_; }
  [[nodiscard]] ProtocolService& protocols() noexcept { return protocols_; }
  [[nodiscard]] ReportService& reports() noexcept { return reports_; }
  [[nodiscard]] AuditService& audit() noexcept { return audit_; }
  [[nodiscard]] DeviceApprovalService& devices() noexcept { return devices_; }

 private:
  std::unique_ptr<Database> db_;
  AccessControl access_;
  PatientService patients_;
  AccountService accounts_;
  ProtocolService protocols_;
  ReportService reports_;
  AuditService audit_;
  DeviceApprovalService devices_;
};

}  // namespace ulel::app
