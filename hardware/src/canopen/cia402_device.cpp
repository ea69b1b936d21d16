#include "ulel/hardware/canopen/cia402_device.hpp"

namespace ulel::hardware::canopen {

namespace {
bool isShutdown(std::uint16_t cw) noexcept { return (cw & 0x87) == 0x06; }
bool isSwitchOn(std::uint16_t cw) noexcept { return (cw & 0x8F) == 0x07; }
bool isEnableOperation(std::uint16_t cw) noexcept { return (cw & 0x8F) == 0x0F; }
bool isDisableVoltage(std::uint16_t cw) noexcept { return (cw & 0x82) == 0x00; }
bool isQuickStop(std::uint16_t cw) noexcept { return (cw & 0x86) == 0x02; }
constexpr std::uint16_t kHeartbeatError = 0x8130;
}  // namespace

void Cia402Device::quickStop(std::int64_t now_ns) noexcept {
  if (config_.quick_stop_option == 0) {
    enter(DriveState::SwitchOnDisabled, now_ns);
  } else {
    enter(DriveState::QuickStopActive, now_ns);
  }
}

void Cia402Device::step(std::int64_t now_ns) noexcept {
  switch (state_) {
    case DriveState::NotReadyToSwitchOn:
      enter(DriveState::SwitchOnDisabled, now_ns);
      break;  // 1
    case DriveState::FaultReactionActive:
      if (now_ns - entered_ns_ >= config_.fault_reaction_ns) enter(DriveState::Fault, now_ns);  // 14
      break;
    case DriveState::QuickStopActive:
      if (config_.quick_stop_option >= 1 && config_.quick_stop_option <= 4 &&
          now_ns - entered_ns_ >= config_.quick_stop_ramp_ns) {
        enter(DriveState::SwitchOnDisabled, now_ns);  // 12 (automatic after the ramp)
      }
      break;
    default:
      break;
  }
}

void Cia402Device::onControlword(std::uint16_t cw, std::int64_t now_ns) noexcept {
  const bool reset_edge = (cw & 0x80) != 0 && (last_cw_ & 0x80) == 0;
  last_cw_ = cw;
  switch (state_) {
    case DriveState::SwitchOnDisabled:
      if (isShutdown(cw)) enter(DriveState::ReadyToSwitchOn, now_ns);  // 2
      break;
    case DriveState::ReadyToSwitchOn:
      if (isSwitchOn(cw) || isEnableOperation(cw))
        enter(DriveState::SwitchedOn, now_ns);  // 3
      else if (isDisableVoltage(cw) || isQuickStop(cw))
        enter(DriveState::SwitchOnDisabled, now_ns);  // 7
      break;
    case DriveState::SwitchedOn:
      if (isEnableOperation(cw))
        enter(DriveState::OperationEnabled, now_ns);  // 4
      else if (isShutdown(cw))
        enter(DriveState::ReadyToSwitchOn, now_ns);  // 6
      else if (isDisableVoltage(cw) || isQuickStop(cw))
        enter(DriveState::SwitchOnDisabled, now_ns);  // 10
      break;
    case DriveState::OperationEnabled:
      if (isSwitchOn(cw))
        enter(DriveState::SwitchedOn, now_ns);  // 5
      else if (isShutdown(cw))
        enter(DriveState::ReadyToSwitchOn, now_ns);  // 8
      else if (isQuickStop(cw))
        quickStop(now_ns);  // 11
      else if (isDisableVoltage(cw))
        enter(DriveState::SwitchOnDisabled, now_ns);  // 9
      break;
    case DriveState::QuickStopActive:
      if (isDisableVoltage(cw)) {
        enter(DriveState::SwitchOnDisabled, now_ns);  // 12
      } else if (isEnableOperation(cw) && config_.quick_stop_option >= 5) {
        enter(DriveState::OperationEnabled, now_ns);  // 16
      }
      break;
    case DriveState::Fault:
      if (reset_edge) {
        error_code_ = 0;
        enter(DriveState::SwitchOnDisabled, now_ns);  // 15
      }
      break;
    default:
      break;  // Not ready to switch on, Fault reaction active: commands are ignored
  }
}

void Cia402Device::raiseFault(std::uint16_t error_code, std::int64_t now_ns) noexcept {
  if (state_ == DriveState::Fault || state_ == DriveState::FaultReactionActive) return;
  error_code_ = error_code;
  enter(DriveState::FaultReactionActive, now_ns);  // 13
}

void Cia402Device::onCommunicationLoss(std::int64_t now_ns) noexcept {
  if (state_ != DriveState::OperationEnabled) return;
  switch (config_.abort_connection_option) {
    case 1:
      raiseFault(kHeartbeatError, now_ns);
      break;
    case 2:
      enter(DriveState::SwitchOnDisabled, now_ns);
      break;
    case 3:
      quickStop(now_ns);
      break;
    default:
      break;
  }
}

std::uint16_t Cia402Device::statusword() const noexcept {
  using namespace statusword;
  // Remote (bit 9) always: the drive is controlled over CAN. Voltage enabled (bit 4) once powered up.
  const std::uint16_t base = kRemote | kVoltageEnabled;
  switch (state_) {
    case DriveState::NotReadyToSwitchOn:
      return 0x0000;
    case DriveState::SwitchOnDisabled:
      return base | kSwitchOnDisabled;
    case DriveState::ReadyToSwitchOn:
      return base | kQuickStop | kReadyToSwitchOn;
    case DriveState::SwitchedOn:
      return base | kQuickStop | kReadyToSwitchOn | kSwitchedOn;
    case DriveState::OperationEnabled:
      return base | kQuickStop | kReadyToSwitchOn | kSwitchedOn | kOperationEnabled;
    case DriveState::QuickStopActive:
      return base | kReadyToSwitchOn | kSwitchedOn | kOperationEnabled;
    case DriveState::FaultReactionActive:
      return base | kFault | kReadyToSwitchOn | kSwitchedOn | kOperationEnabled;
    case DriveState::Fault:
      return base | kFault;
    case DriveState::Unknown:
      break;
  }
  return 0x0000;
}

}  // namespace ulel::hardware::canopen
