#pragma once
// Device configurations an administrator approved for sessions. A session on a device configuration
// other than the built-in default needs the ManageDeviceConfig permission (app/access), which
// therapists do not have; but a real robot always runs on its device file. So an admin approves the
// file (the station's Settings do it when they save the station's robot), and from then on any
// account that may run sessions may run them on exactly that configuration.
//
// What is approved is the file's parsed JSON in canonical form (hardware::CanDeviceConfig::document:
// keys sorted, no white space), so an edit of any field, on the CAN side too, needs a new approval,
// while a re-indented copy does not. Approvals are kept: approving the same document again changes
// nothing (and is not audited twice). Schema version 11.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ulel::database {

class Database;

/// The longest document accepted (device files are read up to 1 MiB).
inline constexpr std::size_t kMaxDeviceDocumentBytes = 1 << 20;

struct DeviceApproval {
  std::int64_t id = 0;
  std::string document;                     ///< canonical JSON
  std::string approved_at;                  ///< ISO-8601 UTC
  std::optional<std::int64_t> approved_by;  ///< therapist id (nullopt: setup mode)
};

class DeviceApprovals {
 public:
  explicit DeviceApprovals(Database& db) : db_(db) {}

  /// Stores the approval and audits 'device_config.approve' by `actor`, in one transaction; true if it is new.
  /// Refuses (ValidationError "device_config.document.invalid" {problem}: "empty", "too_long") and changes
  /// nothing. Front ends check who may approve (ManageDeviceConfig).
  bool approve(const std::string& document, std::optional<std::int64_t> actor);
  [[nodiscard]] bool isApproved(const std::string& document) const;
  /// Every approval, oldest first.
  [[nodiscard]] std::vector<DeviceApproval> list() const;

 private:
  Database& db_;
};

}  // namespace ulel::database
