#pragma once
// CiA 402 homing mode, as the master (CanopenRobot::referenceAtConfirmedPose) and the
// simulated drives use it to reference incremental encoders.
//
//   0x6060 = 6          homing mode (0x6061 shows it)
//   0x6098              homing method: 37 "homing on the current position" (35 in older
//                       CiA 402 / maxon documents): no motion, the current position becomes
//                       the home position
//   home position       per profile (drive_profile.hpp: 0x30B0 EPOS4, 0x2081 EPOS2), increments
//                       (INTEGER32): what 0x6064 reads at the home position after the homing (the
//                       reference pose of the device configuration, converted with the joint's
//                       scaling)
//   home move distance  per profile (0x30B1 EPOS4, 0x607C EPOS2): a move after the home is found;
//                       written 0, so that referencing never moves the arm
//   controlword bit 4   homing operation start (rising edge, in Operation enabled)
//   statusword bit 12   homing attained, bit 13 homing error, bit 10 target reached
//                       (mode-specific: meaningful only while 0x6061 = 6)
//   0x2FF0              "position referenced" (UNSIGNED8, read-only, manufacturer area): 1 when
//                       the drive has been homed since its power-on or reset node. The
//                       simulated drives implement it; CiA 402 defines no such object, so on a
//                       drive without it (SDO abort "object does not exist") the master takes
//                       the drive as unreferenced, the safe reading: each session then needs
//                       the reference step again.
// Constants only; RT-safe.
#include <cstdint>

namespace ulel::hardware::canopen::homing {

inline constexpr std::int8_t kMode = 6;
inline constexpr std::int8_t kMethodCurrentPosition = 37;
inline constexpr std::int8_t kMethodCurrentPositionOld = 35;
inline constexpr std::uint16_t kMethodObject = 0x6098;
inline constexpr std::uint16_t kReferencedObject = 0x2FF0;
inline constexpr std::uint16_t kControlwordStart = 1U << 4;
inline constexpr std::uint16_t kStatuswordAttained = 1U << 12;
inline constexpr std::uint16_t kStatuswordError = 1U << 13;

}  // namespace ulel::hardware::canopen::homing
