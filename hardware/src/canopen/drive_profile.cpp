#include "ulel/hardware/canopen/drive_profile.hpp"

namespace ulel::hardware::canopen {

const char* toString(DriveProfile p) noexcept { return p == DriveProfile::Epos2Current ? "epos2" : "epos4"; }

std::optional<DriveProfile> parseDriveProfile(std::string_view text) noexcept {
  if (text == "epos4") return DriveProfile::Epos4Cst;
  if (text == "epos2") return DriveProfile::Epos2Current;
  return std::nullopt;
}

PdoMapping profileRpdo1(DriveProfile p) {
  PdoMapping m;
  m.direction = PdoDirection::Rpdo;
  m.number = 1;
  m.add(0x6040, 0, 16).add(profileObjects(p).setpoint_index, 0, 16);
  return m;
}

PdoMapping profileTpdo1(DriveProfile p) {
  PdoMapping m;
  m.direction = PdoDirection::Tpdo;
  m.number = 1;
  m.add(0x6041, 0, 16).add(0x6064, 0, 32).add(profileObjects(p).actual_index, 0, 16);
  return m;
}

}  // namespace ulel::hardware::canopen
