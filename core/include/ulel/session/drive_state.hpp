#pragma once
// A drive's CiA 402 (IEC 61800-7-201) state: the one type for it. The CAN robot's master decodes it from
// the statusword (hardware/canopen/cia402.hpp), the simulated drives and robot report the state they are in.
#include <cstdint>

namespace ulel::session {

enum class DriveState : std::uint8_t {
  Unknown,  ///< not reported yet, or a statusword that is none of the eight states
  NotReadyToSwitchOn,
  SwitchOnDisabled,
  ReadyToSwitchOn,
  SwitchedOn,
  OperationEnabled,
  QuickStopActive,
  FaultReactionActive,
  Fault,
};
/// Stable name, e.g. "operation enabled". RT-safe.
[[nodiscard]] const char* toString(DriveState s) noexcept;

}  // namespace ulel::session
