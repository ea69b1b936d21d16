#pragma once
// Failure injection for the simulated drives, from text: what `ulel drives
// simulate` accepts on stdin (one command a line) and in --fail AT_S:KIND[:NODE].
//
//   KIND[:NODE]   NODE is a node id of the drives (default: the first drive's);
//                 bus-off, tx-stall and clear act on the whole bus.
//   heartbeat-loss  the drive stops its heartbeat (the master's consumer expires)
//   emcy            one EMCY 0x4210 (excess temperature, device), error register 0x09
//   fault           a drive fault: fault reaction, Fault, 0x603F = 0x2310 (over-current), EMCY
//   bus-off         an error frame CAN_ERR_BUSOFF, then the drives are off the bus
//   tpdo-missing    the drive sends no more TPDOs
//   tpdo-late       every TPDO of the drive goes out one SYNC late (the master sees one missed
//                   cycle, then data one period older: tolerated, see canopen_robot.hpp)
//   tx-stall        the drives stop reading the bus (the master's TX queue fills) and send nothing
//   sdo-abort       every SDO request to the drive is aborted with 0x08000022 (present device state)
//   homing-error    the drive's next homing ends in statusword bit 13 (homing error), unreferenced
//   clear           heals every injection (a drive fault stays latched until a fault reset)
//
// Not RT (the drives' side of the bus).
#include <cstdint>
#include <string>
#include <vector>

#include "ulel/hardware/canopen_sim/simulated_drives.hpp"

namespace ulel::hardware::canopen_sim {

enum class FailureKind : std::uint8_t {
  HeartbeatLoss,
  Emcy,
  DriveFault,
  BusOff,
  TpdoMissing,
  TpdoLate,
  TxStall,
  SdoAbort,
  HomingError,
  Clear,
};
[[nodiscard]] const char* toString(FailureKind k) noexcept;

inline constexpr std::uint16_t kInjectedEmcyCode = 0x4210;          ///< CiA 301: excess temperature, device
inline constexpr std::uint16_t kInjectedFaultCode = 0x2310;         ///< CiA 402: continuous over-current
inline constexpr std::uint32_t kInjectedSdoAbortCode = 0x08000022;  ///< CiA 301: present device state

struct Failure {
  FailureKind kind = FailureKind::Clear;
  int drive = 0;  ///< drive index (0..2), from the node id
};

struct ScheduledFailure {
  double at_s = 0.0;  ///< seconds after the drives start
  Failure failure{};
};

/// Parses "KIND[:NODE]". Throws std::invalid_argument naming what is wrong (unknown kind, a node that is
/// not one of `nodes`).
[[nodiscard]] Failure parseFailure(const std::string& text, const std::array<std::uint8_t, kDrives>& nodes);
/// Parses "AT_S:KIND[:NODE]" (AT_S >= 0, seconds). Throws std::invalid_argument.
[[nodiscard]] ScheduledFailure parseScheduledFailure(const std::string& text,
                                                     const std::array<std::uint8_t, kDrives>& nodes);
/// Applies one failure to the drives (between polls, or while they run in their thread).
void inject(SimulatedDrives& drives, const Failure& failure, std::int64_t now_ns);

}  // namespace ulel::hardware::canopen_sim
