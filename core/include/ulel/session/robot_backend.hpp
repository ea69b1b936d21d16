#pragma once
// The seam between the session engine and a robot: the simulated robot
// (hardware/simulated_robot.hpp) implements it now, a SocketCAN/CANopen CiA 402
// robot later. Modelled on ros2_control's hardware interface lifecycle:
//
//   Unconfigured --configure()--> Inactive --activate()--> Active
//        Active --deactivate()--> Inactive
//   any state --(hard failure in read/write/lifecycle)--> Error --recover()--> Inactive
//
//   configure():  open the bus / build the model, check the device; drives stay
//                 disabled, brakes engaged. Not RT.
//   activate():   enable the drives (CiA 402: shutdown -> switch on -> operation
//                 enabled) with zero torque; brakes stay engaged until a write()
//                 releases them. Not RT.
//   read()/write(): the 1 kHz cyclic exchange (CAN: receive the TPDOs of the last
//                 SYNC / send the RPDOs). RT-safe in every implementation: no
//                 allocation, lock, exception or blocking I/O; they never throw and
//                 report problems through the returned status and the health flags.
//   deactivate(): zero torque, engage brakes, disable drives. Not RT.
//   recover():    clear a latched fault (CiA 402 fault reset) and return to
//                 Inactive; the brakes stay engaged. Not RT.
//
// The engine calls read() then write() once per cycle, in that order, from one thread.
#include <array>
#include <cstdint>

#include "ulel/types.hpp"

namespace ulel::session {

enum class BackendState : std::uint8_t { Unconfigured, Inactive, Active, Error };
[[nodiscard]] const char* toString(BackendState s) noexcept;

/// Result of a backend call.
enum class BackendStatus : std::uint8_t {
  Ok,         ///< data valid / command accepted
  NotActive,  ///< not allowed in the current state (read/write outside Active, a lifecycle call
              ///< from the wrong state); nothing happened
  Timeout,    ///< no fresh data this cycle (CAN: missing PDO); the JointState holds the last values
  Error,      ///< hard failure; the backend has entered the Error state
};
[[nodiscard]] const char* toString(BackendStatus s) noexcept;

/// Health of one joint as its drive reports it.
struct JointHealth {
  bool limit_switch_low = false;   ///< the lower end-of-travel switch is pressed
  bool limit_switch_high = false;  ///< the upper end-of-travel switch is pressed
  bool drive_fault = false;        ///< the drive reports a fault (over-current, over-temperature, ...)
  bool brake_engaged = false;      ///< the holding brake is engaged
};

/// What read() returns: measured state plus health.
struct JointState {
  Vec3 q_rad = Vec3::Zero();     ///< joint position (encoder)
  Vec3 dq_radps = Vec3::Zero();  ///< joint velocity (drive-side estimate)
  std::array<JointHealth, kJoints> joints{};
  bool comm_timeout = false;  ///< the bus lost the device (CAN: heartbeat / SYNC window missed)

  /// True when no drive fault, no pressed limit switch and no comm timeout is reported.
  [[nodiscard]] bool healthy() const noexcept {
    if (comm_timeout) return false;
    for (const auto& j : joints) {
      if (j.drive_fault || j.limit_switch_low || j.limit_switch_high) return false;
    }
    return true;
  }
};

/// What write() sends: a joint torque command and the brake command per joint.
/// With a brake engaged the drive should also be sent zero torque on that joint.
struct JointCommand {
  Vec3 torque_Nm = Vec3::Zero();
  std::array<bool, kJoints> brake_engaged{true, true, true};
};

class RobotBackend {
 public:
  virtual ~RobotBackend() = default;

  // Lifecycle (not RT). Each returns Ok on success; on failure the state is unchanged
  // or Error, and lastError() names the cause.
  [[nodiscard]] virtual BackendStatus configure() = 0;
  [[nodiscard]] virtual BackendStatus activate() = 0;
  [[nodiscard]] virtual BackendStatus deactivate() = 0;
  [[nodiscard]] virtual BackendStatus recover() = 0;
  [[nodiscard]] virtual BackendState state() const noexcept = 0;
  /// Human-readable cause of the last failure ("" if none). Valid until the next call.
  [[nodiscard]] virtual const char* lastError() const noexcept = 0;

  /// Reads the latest measurement. RT-safe, never throws.
  [[nodiscard]] virtual BackendStatus read(JointState& out) noexcept = 0;
  /// Sends the command for the coming period. RT-safe, never throws.
  [[nodiscard]] virtual BackendStatus write(const JointCommand& command) noexcept = 0;

  /// The cycle period the backend is configured for, s.
  [[nodiscard]] virtual double period_s() const noexcept = 0;
  /// The backend's stable name from the one table, backend_kind.hpp ("sim", "canopen").
  [[nodiscard]] virtual const char* name() const noexcept = 0;
};

}  // namespace ulel::session
