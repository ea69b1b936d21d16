#pragma once
// CiA 402 (IEC 61800-7-201) drive state machine, seen from the master: the state
// is always *decoded from the statusword* (0x6041) the drive sent, never assumed
// from the controlword (0x6040) the master sent. The next controlword is then
// chosen from that decoded state and the master's goal, one transition at a time.
//
// Statusword bits: 0 ready to switch on, 1 switched on, 2 operation enabled,
// 3 fault, 4 voltage enabled, 5 quick stop (active low), 6 switch on disabled,
// 7 warning, 9 remote, 10 target reached, 11 internal limit active.
//
//   state                   mask    value     (x = don't care)
//   Not ready to switch on  0x004F  0x0000    xxxx xxxx x0xx 0000
//   Switch on disabled      0x004F  0x0040    xxxx xxxx x1xx 0000
//   Ready to switch on      0x006F  0x0021    xxxx xxxx x01x 0001
//   Switched on             0x006F  0x0023    xxxx xxxx x01x 0011
//   Operation enabled       0x006F  0x0027    xxxx xxxx x01x 0111
//   Quick stop active       0x006F  0x0007    xxxx xxxx x00x 0111
//   Fault reaction active   0x004F  0x000F    xxxx xxxx x0xx 1111
//   Fault                   0x004F  0x0008    xxxx xxxx x0xx 1000
//
// Controlword commands (bits 0 switch on, 1 enable voltage, 2 quick stop (active
// low), 3 enable operation, 7 fault reset (rising edge)):
//   Shutdown 0x0006, Switch on 0x0007, Enable operation 0x000F, Disable voltage
//   0x0000, Quick stop 0x0002, Disable operation 0x0007, Fault reset 0x0080.
// Everything here is RT-safe.
#include <cstdint>

#include "ulel/session/drive_state.hpp"

namespace ulel::hardware::canopen {

/// The state decoded from the statusword is core's drive state (one type, one name table).
using session::DriveState;

namespace statusword {
inline constexpr std::uint16_t kReadyToSwitchOn = 1U << 0;
inline constexpr std::uint16_t kSwitchedOn = 1U << 1;
inline constexpr std::uint16_t kOperationEnabled = 1U << 2;
inline constexpr std::uint16_t kFault = 1U << 3;
inline constexpr std::uint16_t kVoltageEnabled = 1U << 4;
inline constexpr std::uint16_t kQuickStop = 1U << 5;
inline constexpr std::uint16_t kSwitchOnDisabled = 1U << 6;
inline constexpr std::uint16_t kWarning = 1U << 7;
inline constexpr std::uint16_t kRemote = 1U << 9;
inline constexpr std::uint16_t kTargetReached = 1U << 10;
inline constexpr std::uint16_t kInternalLimitActive = 1U << 11;
}  // namespace statusword

namespace controlword {
inline constexpr std::uint16_t kShutdown = 0x0006;
inline constexpr std::uint16_t kSwitchOn = 0x0007;
inline constexpr std::uint16_t kEnableOperation = 0x000F;
inline constexpr std::uint16_t kDisableVoltage = 0x0000;
inline constexpr std::uint16_t kQuickStop = 0x0002;
inline constexpr std::uint16_t kDisableOperation = 0x0007;
inline constexpr std::uint16_t kFaultReset = 0x0080;
}  // namespace controlword

[[nodiscard]] constexpr DriveState decodeStatusword(std::uint16_t sw) noexcept {
  const std::uint16_t a = sw & 0x004F;
  const std::uint16_t b = sw & 0x006F;
  if (a == 0x0000) return DriveState::NotReadyToSwitchOn;
  if (a == 0x0040) return DriveState::SwitchOnDisabled;
  if (b == 0x0021) return DriveState::ReadyToSwitchOn;
  if (b == 0x0023) return DriveState::SwitchedOn;
  if (b == 0x0027) return DriveState::OperationEnabled;
  if (b == 0x0007) return DriveState::QuickStopActive;
  if (a == 0x000F) return DriveState::FaultReactionActive;
  if (a == 0x0008) return DriveState::Fault;
  return DriveState::Unknown;
}

/// What the master wants the drive to be in.
enum class Cia402Goal : std::uint8_t {
  Disabled,          ///< Switch on disabled (no power to the motor)
  SwitchedOn,        ///< power stage ready, no torque (Switched on)
  OperationEnabled,  ///< torque follows the target
  QuickStop,         ///< stop with the drive's quick-stop ramp, then hold or disable (0x605A)
};
[[nodiscard]] const char* toString(Cia402Goal g) noexcept;

/// The controlword that moves a drive in `state` one transition towards `goal`.
///  - Fault: a fault reset (0x0080) only when `fault_reset_acknowledged` (an operator acknowledgement);
///    the reset is edge-triggered, so a previous controlword with bit 7 set gives 0x0000 first. Without
///    the acknowledgement the drive stays in Fault (0x0000).
///  - Fault reaction active / Not ready to switch on / Unknown: 0x0000 (disable voltage) while the drive
///    finishes on its own; the master never pushes a drive it cannot read.
///  - Quick stop active towards OperationEnabled or SwitchedOn: 0x0000 (to Switch on disabled); the master
///    never resumes torque straight from a quick stop (transition 16 is not used).
[[nodiscard]] std::uint16_t nextControlword(DriveState state, Cia402Goal goal, std::uint16_t previous_controlword,
                                            bool fault_reset_acknowledged) noexcept;

/// True when the drive in `state` has reached `goal` (QuickStop is reached in Quick stop active, or in
/// Switch on disabled once the ramp has ended with a disable).
[[nodiscard]] constexpr bool reached(DriveState state, Cia402Goal goal) noexcept {
  switch (goal) {
    case Cia402Goal::Disabled:
      return state == DriveState::SwitchOnDisabled;
    case Cia402Goal::SwitchedOn:
      return state == DriveState::SwitchedOn;
    case Cia402Goal::OperationEnabled:
      return state == DriveState::OperationEnabled;
    case Cia402Goal::QuickStop:
      return state == DriveState::QuickStopActive || state == DriveState::SwitchOnDisabled;
  }
  return false;
}

/// One drive's state as the master tracks it from the statuswords received. RT-safe.
class Cia402Tracker {
 public:
  struct Update {
    DriveState previous = DriveState::Unknown;
    DriveState current = DriveState::Unknown;
    [[nodiscard]] bool changed() const noexcept { return previous != current; }
  };
  Update onStatusword(std::uint16_t sw) noexcept {
    const Update u{state_, decodeStatusword(sw)};
    state_ = u.current;
    statusword_ = sw;
    ++count_;
    return u;
  }
  [[nodiscard]] DriveState state() const noexcept { return state_; }
  [[nodiscard]] std::uint16_t statusword() const noexcept { return statusword_; }
  [[nodiscard]] bool warning() const noexcept { return (statusword_ & statusword::kWarning) != 0; }
  /// Bit 9: the drive accepts commands over the bus (EPOS: "remote").
  [[nodiscard]] bool remote() const noexcept { return (statusword_ & statusword::kRemote) != 0; }
  [[nodiscard]] bool internalLimitActive() const noexcept {
    return (statusword_ & statusword::kInternalLimitActive) != 0;
  }
  [[nodiscard]] std::uint64_t statuswordsSeen() const noexcept { return count_; }

 private:
  DriveState state_ = DriveState::Unknown;
  std::uint16_t statusword_ = 0;
  std::uint64_t count_ = 0;
};

}  // namespace ulel::hardware::canopen
