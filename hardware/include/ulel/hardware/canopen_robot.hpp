#pragma once
// The real robot's backend: three CiA 402 drives over one SocketCAN transport,
// behind session::RobotBackend. Per joint a drive profile (drive_profile.hpp):
// maxon EPOS4 in Cyclic Synchronous Torque, or EPOS2 in maxon's Current Mode
// (0x6060 = -3, 0x2030 in mA; no 0x6076 to check, its place in the description
// below is taken by 0x2030 / 0x6078).
//
// configure() (not RT): NMT reset communication, wait for the three boot-ups;
//   per drive, over SDO: device type 0x1000 must be CiA 402, identity 0x1018
//   read, rated torque 0x6076 checked against the device configuration, RPDO1
//   (0x6040 | 0x6071) and TPDO1 (0x6041 | 0x6064 | 0x6077) installed as
//   synchronous (type 1), heartbeat producer 0x1017, consumer of the master
//   0x1016 sub 1, quick-stop option 0x605A, abort-connection option 0x6007,
//   mode 0x6060 = 10 (CST) and its display 0x6061 read back; then NMT start and
//   wait for each drive's Operational heartbeat.
// activate() (not RT): SYNC cycles at the period until every drive reports
//   Switched on (decided from statuswords): power stage ready, the drive's brake
//   function still holds the brake. A drive in Fault is not reset here: that
//   takes recover() (an operator acknowledgement in the front ends).
// read()/write() (RT-safe): write() sends the three RPDO1s, the master's
//   heartbeat every heartbeat period (counted in cycles), then the SYNC. The
//   drives apply the RPDOs at that SYNC, sample there and answer with TPDO1;
//   read() collects them (waiting at most CanopenRobotConfig::tpdo_wait_ns).
//   So the sample read() returns describes the plant at the SYNC of the previous
//   write(), and the command computed from it acts from the next SYNC on: one
//   period of command latency, the same as the simulated plant's command delay.
//   A joint whose brake is commanded engaged is held in Switched on (the EPOS4
//   brake function engages the brake there) with zero torque; a released one
//   goes to Operation enabled and gets 0x6071 = tau per mille of 0x6076
//   (JointScaling). The joint velocity is the backward difference of the
//   position through a first-order low-pass (velocity_filter_cutoff_hz).
//   A cycle without every TPDO returns Timeout with the last values; after
//   max_missed_cycles consecutive ones, or a drive heartbeat older than the
//   consumer time, comm_timeout is set. A drive in Fault (or in fault reaction)
//   is a drive_fault; a limit-switch fault (EMCY 0x8A84 / 0x8A85) sets the
//   joint's limit switch.
// Safe stop (the master's own reaction, independent of the engine's). read()
//   latches a safe stop at the first of: a drive in Fault or fault reaction
//   (statusword), an EMCY with an error code other than 0x0000 (error reset), a
//   comm timeout (missed cycles or a drive heartbeat), the CAN controller in
//   bus-off (error frame), or more than max_tx_dropped_cycles consecutive
//   write()s whose frames the TX queue dropped (bounded waits, never a block). From then on write() ignores the
//   command: every drive gets zero torque and the CiA 402 quick stop (0x605A decides the ramp; with the default option
//   2 the drive ends in Switch on disabled, where the brake function holds the brake), and read() keeps comm_timeout
//   set (bus-off, TX stall) or the joint's drive_fault (fault, EMCY) so the engine sees an unhealthy sample. safeStop()
//   names the cause. The latch survives deactivate(); activate() refuses while it is set; only recover() (the
//   operator's acknowledgement) clears it.
// Drive state per joint (JointHealth): drive_state decoded from the statusword,
//   fault_code the drive's last EMCY error code (EPOS: the same as 0x603F; 0 after an
//   error reset or recover()), warnings from statusword bits 7, 11 and 9; and
//   sample_time_ns the TPDO's reception time from the transport (SO_TIMESTAMPING /
//   SO_TIMESTAMP, CLOCK_MONOTONIC), kept from the last TPDO for a stale joint.
// quickStop() (RT-safe): from the next write() on every drive gets zero torque and
//   the CiA 402 quick stop (controlword 0x0002), as in the safe stop, until
//   deactivate(), which then goes straight to Switch on disabled. A drive that
//   stays in Quick stop active (0x605A = 5..8) and whose brake the engine commands
//   engaged is disabled after quick_stop_hold_ns, so that its brake engages.
// deactivate() (not RT): zero torque and Switched on (brakes engage), then
//   Switch on disabled (after a safe stop or a quick stop: straight to Switch on disabled).
//   recover(): fault reset (edge) to Switch on disabled, and the safe stop latch
//   cleared.
// Referencing (incremental encoders, canopen/homing.hpp). configure() reads each
//   drive's "position referenced" object 0x2FF0 (a drive without it: unreferenced);
//   JointHealth::position_referenced reports it, and the engine's pre-checks refuse a
//   session while a joint is unreferenced. A boot-up from a drive seen after
//   configure() (the drive reset or power-cycled) clears its flag. A drive keeps
//   its reference while powered (NMT reset communication does not clear it), so the
//   next session's configure() finds it referenced again.
//   referenceAtConfirmedPose() (not RT, in Inactive, before activate()) is the
//   "confirm the known pose" step: the therapist has placed the exoskeleton at the
//   device's reference pose (CanopenRobotConfig::reference_pose_rad) and confirms.
//   Per drive over SDO: the profile's home move distance = 0 (0x30B1 EPOS4, 0x607C
//   EPOS2: a move after the home is found), its home position = the reference angle
//   in increments (JointScaling; 0x30B0 EPOS4, 0x2081 EPOS2), homing method 0x6098 =
//   37 (on the current position: nothing moves), mode 0x6060 = 6 (checked in 0x6061). Then SYNC cycles: the drives to
//   Operation enabled (in homing mode the drive holds the joint itself), controlword
//   bit 4 (homing operation start) until every statusword shows bit 12 (homing
//   attained) or one shows bit 13 (homing error), at most lifecycle_timeout_ns;
//   each homed drive's position must then read the reference angle (within
//   kReferenceCheckToleranceRad). Always afterwards: Switched on (brakes), Switch on
//   disabled, and the profile's cyclic mode back (0x6060 = 10 / -3, checked in
//   0x6061). A homing error, a timeout or a wrong position names the drive and
//   leaves it unreferenced (Error returned, state stays Inactive).
#include <array>
#include <cstdint>
#include <string>

#include "ulel/hardware/can/socketcan_transport.hpp"
#include "ulel/hardware/canopen/cst_scaling.hpp"
#include "ulel/hardware/canopen/cyclic_exchange.hpp"
#include "ulel/hardware/canopen/nmt.hpp"
#include "ulel/hardware/canopen_robot_config.hpp"
#include "ulel/session/backend_kind.hpp"
#include "ulel/session/error_text.hpp"
#include "ulel/session/robot_backend.hpp"

namespace ulel::hardware {

/// After a homing, the position a drive reports must be the reference angle within this, rad.
inline constexpr double kReferenceCheckToleranceRad = 1e-3;

/// Why the master stopped the drives on its own (see the header comment).
enum class SafeStopCause : std::uint8_t { None, DriveFault, Emcy, CommTimeout, BusOff, TxStall };
[[nodiscard]] const char* toString(SafeStopCause c) noexcept;

struct SafeStop {
  SafeStopCause cause = SafeStopCause::None;
  int joint = -1;               ///< the joint whose drive caused it (-1: the bus)
  std::uint16_t emcy_code = 0;  ///< the drive's last EMCY error code at the time (0: none)
  [[nodiscard]] bool active() const noexcept { return cause != SafeStopCause::None; }
};

/// What configure() found on each drive (for `hardware check` and the logs).
struct DriveInfo {
  std::uint8_t node = 0;
  std::uint32_t device_type = 0;
  std::uint32_t vendor_id = 0, product_code = 0, revision = 0, serial = 0;
  std::uint32_t rated_torque_uNm = 0;
};

class CanopenRobot final : public session::RobotBackend {
 public:
  /// Takes the bus. Throws std::invalid_argument naming the field for a bad configuration.
  CanopenRobot(can::SocketCanTransport bus, const CanopenRobotConfig& config);

  [[nodiscard]] session::BackendStatus configure() override;
  [[nodiscard]] session::BackendStatus activate() override;
  [[nodiscard]] session::BackendStatus deactivate() override;
  [[nodiscard]] session::BackendStatus recover() override;
  [[nodiscard]] session::BackendState state() const noexcept override { return state_; }
  /// Any thread (error_text.hpp): the last failure, or else the latched safe stop's cause.
  [[nodiscard]] const char* lastError() const noexcept override {
    const char* e = last_error_.c_str();
    return e[0] != '\0' ? e : safe_stop_text_.c_str();
  }
  /// RT-safe.
  [[nodiscard]] session::BackendStatus read(session::JointState& out) noexcept override;
  /// RT-safe.
  [[nodiscard]] session::BackendStatus write(const session::JointCommand& command) noexcept override;
  /// RT-safe (see the header comment).
  [[nodiscard]] session::BackendStatus quickStop() noexcept override;
  [[nodiscard]] bool quickStopRequested() const noexcept { return quick_stop_; }
  [[nodiscard]] double period_s() const noexcept override { return config_.period_s; }
  [[nodiscard]] const char* name() const noexcept override {
    return session::toString(session::BackendKind::Canopen).data();
  }

  /// Referencing by the confirmation of the known pose (see the header comment). Not RT. Ok: every joint is
  /// referenced; NotActive outside Inactive; Error with lastError() naming the drive and the cause.
  [[nodiscard]] session::BackendStatus referenceAtConfirmedPose();
  /// The joint's drive is referenced (see the header comment). RT-safe.
  [[nodiscard]] bool positionReferenced(int joint) const noexcept {
    return joint >= 0 && joint < kJoints && referenced_[static_cast<std::size_t>(joint)];
  }
  [[nodiscard]] const CanopenRobotConfig& config() const noexcept { return config_; }

  [[nodiscard]] const std::array<DriveInfo, kJoints>& drives() const noexcept { return info_; }
  [[nodiscard]] const canopen::CyclicExchange& exchange() const noexcept { return exchange_; }
  [[nodiscard]] std::uint16_t lastEmcyCode(int joint) const noexcept { return emcy_code_[joint]; }
  [[nodiscard]] std::uint64_t missedCycles() const noexcept { return missed_total_; }
  [[nodiscard]] const can::SocketCanTransport& bus() const noexcept { return bus_; }
  /// The latched safe stop (cause None when none). RT-safe.
  [[nodiscard]] const SafeStop& safeStop() const noexcept { return safe_stop_; }

 private:
  session::BackendStatus fail(const std::string& message, bool to_error);
  void dispatch(const can::RxFrame& rx, std::int64_t now_ns) noexcept;
  bool configureDrive(int i);
  bool sdoWrite(int i, std::uint16_t index, std::uint32_t value, int size);
  bool selectMode(int i, std::int8_t mode);
  bool runHoming(std::string& why);
  static constexpr std::array<canopen::Cia402Goal, kJoints> everyDrive(canopen::Cia402Goal g) noexcept {
    return {g, g, g};
  }
  // Lifecycle cycles on the wall clock until every drive has reached its goal; false on timeout.
  bool runUntil(const std::array<canopen::Cia402Goal, kJoints>& goals, bool fault_reset, std::string& why);
  [[nodiscard]] bool sendCycle(const std::array<std::int16_t, kJoints>& torque,
                               const std::array<canopen::Cia402Goal, kJoints>& goals, bool fault_reset,
                               bool heartbeat) noexcept;
  void resetMonitors(bool keep_armed = false) noexcept;
  void latchSafeStop(SafeStopCause cause, int joint) noexcept;

  can::SocketCanTransport bus_;
  CanopenRobotConfig config_;
  std::array<canopen::JointScaling, kJoints> scaling_{};
  canopen::CyclicExchange exchange_;
  std::array<canopen::HeartbeatMonitor, kJoints> monitors_{};
  std::array<DriveInfo, kJoints> info_{};
  std::array<std::uint16_t, kJoints> emcy_code_{};
  session::BackendState state_ = session::BackendState::Unconfigured;
  session::ErrorText last_error_;
  session::JointState last_{};
  Vec3 q_prev_ = Vec3::Zero();
  bool have_prev_ = false;
  double velocity_alpha_ = 1.0;
  std::int64_t period_ns_ = 1'000'000;
  std::uint64_t cycles_ = 0;
  int heartbeat_every_ = 20;
  int missed_ = 0;
  std::uint64_t missed_total_ = 0;
  std::int64_t last_master_heartbeat_ns_ = 0;
  SafeStop safe_stop_{};
  std::array<bool, kJoints> emcy_error_{};  ///< an EMCY other than error reset since the last recover()
  bool quick_stop_ = false;                 ///< quickStop() since activate()
  std::array<std::uint64_t, kJoints>
      quick_stop_active_since_{};           ///< cycles_ at entry to Quick stop active; 0: not in it
  int tx_stalled_cycles_ = 0;               ///< consecutive write()s with frames dropped
  session::ErrorText safe_stop_text_;       ///< lastError() while a safe stop is latched (written RT-safe), "" without
  std::array<bool, kJoints> referenced_{};  ///< per drive: position referenced (see the header comment)
};

}  // namespace ulel::hardware
