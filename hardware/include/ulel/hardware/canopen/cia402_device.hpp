#pragma once
// The drive's side of the CiA 402 state machine (IEC 61800-7-201 §"state
// machine"), for the simulated drives: the controlword (0x6040) moves it, the
// statusword (0x6041) reports it, faults and the loss of the master act on it.
//
// Device control commands (controlword bits 7, 3, 2, 1, 0; x = don't care):
//   Shutdown          0 x 1 1 0   transitions 2, 6, 8
//   Switch on         0 0 1 1 1   3, 5 (disable operation)
//   Enable operation  0 1 1 1 1   4, 16 (and 3 + 4 from Ready to switch on, in two steps)
//   Disable voltage   0 x x 0 x   7, 9, 10, 12
//   Quick stop        0 x 0 1 x   7, 10, 11
//   Fault reset       rising edge of bit 7: 15
//
// Quick stop option code (0x605A): 0 disable at once (to Switch on disabled);
// 1..4 ramp down for quick_stop_ramp_ns, then Switch on disabled; 5..8 ramp down
// and stay in Quick stop active (transition 16 back to Operation enabled allowed).
// Abort connection option code (0x6007), applied when the master goes silent
// (heartbeat consumer timeout) while the drive is in Operation enabled:
// 0 nothing, 1 fault (error code 0x8130), 2 disable voltage, 3 quick stop.
// A fault goes through Fault reaction active for fault_reaction_ns, then Fault.
//
// Torque is produced only in Operation enabled (and on the ramp of Quick stop
// active, which the plant model handles). All member functions are RT-safe.
#include <cstdint>

#include "ulel/hardware/canopen/cia402.hpp"

namespace ulel::hardware::canopen {

struct Cia402DeviceConfig {
  std::int16_t quick_stop_option = 2;        ///< 0x605A
  std::int16_t abort_connection_option = 3;  ///< 0x6007
  std::int64_t quick_stop_ramp_ns = 20'000'000;
  std::int64_t fault_reaction_ns = 5'000'000;
};

class Cia402Device {
 public:
  explicit Cia402Device(const Cia402DeviceConfig& config = {}) noexcept : config_(config) {}

  /// Power-on: Not ready to switch on; the first step() runs the automatic transition 1.
  void step(std::int64_t now_ns) noexcept;
  void onControlword(std::uint16_t cw, std::int64_t now_ns) noexcept;
  /// A device fault (over-current, following error, ...): fault reaction, then Fault with 0x603F = code.
  void raiseFault(std::uint16_t error_code, std::int64_t now_ns) noexcept;
  /// The master's heartbeat timed out: apply 0x6007.
  void onCommunicationLoss(std::int64_t now_ns) noexcept;

  [[nodiscard]] DriveState state() const noexcept { return state_; }
  [[nodiscard]] std::uint16_t statusword() const noexcept;
  [[nodiscard]] std::uint16_t errorCode() const noexcept { return error_code_; }  ///< 0x603F
  [[nodiscard]] bool torqueEnabled() const noexcept { return state_ == DriveState::OperationEnabled; }
  [[nodiscard]] const Cia402DeviceConfig& config() const noexcept { return config_; }
  void setConfig(const Cia402DeviceConfig& c) noexcept { config_ = c; }

 private:
  void enter(DriveState s, std::int64_t now_ns) noexcept {
    state_ = s;
    entered_ns_ = now_ns;
  }
  void quickStop(std::int64_t now_ns) noexcept;

  Cia402DeviceConfig config_;
  DriveState state_ = DriveState::NotReadyToSwitchOn;
  std::int64_t entered_ns_ = 0;
  std::uint16_t last_cw_ = 0;
  std::uint16_t error_code_ = 0;
};

}  // namespace ulel::hardware::canopen
