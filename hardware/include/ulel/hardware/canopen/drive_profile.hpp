#pragma once
// The drive profiles the master and the simulated drives speak, per joint:
//
//   epos4  maxon EPOS4, Cyclic Synchronous Torque: 0x6060 = 10; set-point 0x6071 target torque
//          (INTEGER16, per mille of the rated torque 0x6076); actual 0x6077 torque actual value.
//   epos2  maxon EPOS2 (the thesis's drives), maxon's Current Mode: 0x6060 = -3; set-point 0x2030
//          current mode setting value (INTEGER16, mA, the motor current i = tau / (N K_c), thesis
//          eq. 4.30); actual 0x6078 current actual value (INTEGER16, mA). The EPOS2 has no 0x6076.
//
// Homing on the current position (canopen/homing.hpp) sets the position by maxon's "home position" object,
// the value 0x6064 reads at the home position: 0x30B0 on the EPOS4, 0x2081 on the EPOS2 (INTEGER32, increments).
// maxon's CiA 402 "home offset" (0x30B1 "home offset move distance" on the EPOS4, 0x607C on the EPOS2) is a MOVE
// after the home is found, so the master writes it as 0: the reference step never moves the arm.
//
// Both map RPDO1 = controlword (16) | set-point (16) and TPDO1 = statusword (16) | position actual
// 0x6064 (32) | actual (16): the same frame sizes, so the cyclic exchange and the bus budget are the
// same; only the object indices, the mode and the scaling (cst_scaling.hpp) differ.
#include <cstdint>
#include <optional>
#include <string_view>

#include "ulel/hardware/canopen/pdo_mapping.hpp"

namespace ulel::hardware::canopen {

enum class DriveProfile : std::uint8_t { Epos4Cst, Epos2Current };

struct ProfileObjects {
  std::int8_t mode;                   ///< 0x6060 value
  std::uint16_t setpoint_index;       ///< RPDO1's second entry
  std::uint16_t actual_index;         ///< TPDO1's third entry
  std::uint16_t home_position_index;  ///< homing: what 0x6064 reads at the home position (INTEGER32)
  std::uint16_t home_move_index;      ///< homing: the move after the home is found (INTEGER32; written 0)
};

[[nodiscard]] constexpr ProfileObjects profileObjects(DriveProfile p) noexcept {
  return p == DriveProfile::Epos2Current ? ProfileObjects{-3, 0x2030, 0x6078, 0x2081, 0x607C}
                                         : ProfileObjects{10, 0x6071, 0x6077, 0x30B0, 0x30B1};
}
[[nodiscard]] const char* toString(DriveProfile p) noexcept;
/// "epos4" or "epos2"; nullopt for anything else.
[[nodiscard]] std::optional<DriveProfile> parseDriveProfile(std::string_view text) noexcept;

/// RPDO1 and TPDO1 of the profile (see the header comment).
[[nodiscard]] PdoMapping profileRpdo1(DriveProfile p);
[[nodiscard]] PdoMapping profileTpdo1(DriveProfile p);

}  // namespace ulel::hardware::canopen
