#include "ulel/hardware/canopen/cia402.hpp"

namespace ulel::hardware::canopen {

const char* toString(Cia402Goal g) noexcept {
  switch (g) {
    case Cia402Goal::Disabled:
      return "disabled";
    case Cia402Goal::SwitchedOn:
      return "switched on";
    case Cia402Goal::OperationEnabled:
      return "operation enabled";
    case Cia402Goal::QuickStop:
      return "quick stop";
  }
  return "?";
}

std::uint16_t nextControlword(DriveState state, Cia402Goal goal, std::uint16_t previous_controlword,
                              bool fault_reset_acknowledged) noexcept {
  using namespace controlword;
  switch (state) {
    case DriveState::Fault:
      if (goal == Cia402Goal::Disabled || goal == Cia402Goal::QuickStop || !fault_reset_acknowledged) {
        return kDisableVoltage;
      }
      // Transition 15 needs a 0 -> 1 edge on bit 7.
      return (previous_controlword & kFaultReset) != 0 ? kDisableVoltage : kFaultReset;
    case DriveState::FaultReactionActive:
    case DriveState::NotReadyToSwitchOn:
    case DriveState::Unknown:
      return kDisableVoltage;
    case DriveState::SwitchOnDisabled:
      if (goal == Cia402Goal::SwitchedOn || goal == Cia402Goal::OperationEnabled) return kShutdown;  // 2
      return goal == Cia402Goal::QuickStop ? kQuickStop : kDisableVoltage;
    case DriveState::ReadyToSwitchOn:
      switch (goal) {
        case Cia402Goal::SwitchedOn:
        case Cia402Goal::OperationEnabled:
          return kSwitchOn;  // 3
        case Cia402Goal::Disabled:
          return kDisableVoltage;  // 7
        case Cia402Goal::QuickStop:
          return kQuickStop;  // 7
      }
      break;
    case DriveState::SwitchedOn:
      switch (goal) {
        case Cia402Goal::OperationEnabled:
          return kEnableOperation;  // 4
        case Cia402Goal::SwitchedOn:
          return kSwitchOn;  // stay
        case Cia402Goal::Disabled:
          return kDisableVoltage;  // 10
        case Cia402Goal::QuickStop:
          return kQuickStop;  // 10
      }
      break;
    case DriveState::OperationEnabled:
      switch (goal) {
        case Cia402Goal::OperationEnabled:
          return kEnableOperation;  // stay
        case Cia402Goal::SwitchedOn:
          return kDisableOperation;  // 5
        case Cia402Goal::Disabled:
          return kDisableVoltage;  // 9
        case Cia402Goal::QuickStop:
          return kQuickStop;  // 11
      }
      break;
    case DriveState::QuickStopActive:
      // Hold the quick stop while asked; otherwise leave it through Switch on disabled (transition 12).
      return goal == Cia402Goal::QuickStop ? kQuickStop : kDisableVoltage;
  }
  return kDisableVoltage;
}

}  // namespace ulel::hardware::canopen
