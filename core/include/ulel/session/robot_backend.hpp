#pragma once
// The seam between the session engine and a robot: the simulated robot
// (hardware/simulated_robot.hpp) and the SocketCAN/CANopen CiA 402 robot
// (hardware/canopen_robot.hpp) implement it. Modelled on ros2_control's hardware interface lifecycle:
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
//   read()/write(): the cyclic exchange, once per period (CAN: receive the TPDOs of the last
//                 SYNC / send the RPDOs). RT-safe in every implementation: no
//                 allocation, lock, exception or blocking I/O; they never throw and
//                 report problems through the returned status and the health flags.
//   quickStop():  the emergency stop of the drives, distinct from deactivate():
//                 CiA 402 quick stop (controlword 0x0002), each drive brakes the
//                 motor on its quick-stop ramp (0x605A) with no torque command,
//                 and the holding brakes engage. Latched: later write()s keep
//                 zero torque until deactivate(). RT-safe.
//   deactivate(): zero torque, engage brakes, disable drives. Not RT.
//   recover():    clear a latched fault (CiA 402 fault reset) and return to
//                 Inactive; the brakes stay engaged. Not RT.
//
// The engine calls read() then write() once per cycle, in that order, from one thread.
#include <array>
#include <cstdint>
#include <type_traits>

#include "ulel/session/drive_state.hpp"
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

/// Drive warnings, bits of JointHealth::warnings: the drive keeps running.
namespace drive_warning {
inline constexpr std::uint16_t kWarning = 1U << 0;        ///< statusword bit 7: a drive-specific warning
inline constexpr std::uint16_t kInternalLimit = 1U << 1;  ///< statusword bit 11: an internal (current) limit is active
inline constexpr std::uint16_t kNotRemote = 1U << 2;      ///< statusword bit 9 clear: the drive ignores the bus
}  // namespace drive_warning

/// Health of one joint as its drive reports it. Trivially copyable (read() fills it on the RT path).
struct JointHealth {
  bool limit_switch_low = false;                 ///< the lower end-of-travel switch is pressed
  bool limit_switch_high = false;                ///< the upper end-of-travel switch is pressed
  bool drive_fault = false;                      ///< the drive reports a fault (over-current, over-temperature, ...)
  bool brake_engaged = false;                    ///< the holding brake is engaged
  DriveState drive_state = DriveState::Unknown;  ///< the drive's CiA 402 state
  /// The drive's error code (CiA 301/402 error code, as in 0x603F and the EMCY message), 0 for none.
  /// Kept after the fault until recover() clears it, so that the trip and the log can name it.
  std::uint16_t fault_code = 0;
  std::uint16_t warnings = 0;  ///< drive_warning bits
  /// The joint's position is referenced: its incremental encoder has been homed (CiA 402 homing, or the
  /// therapist's confirmation of the device's reference pose, homing method 37) since the drive's last
  /// power-up or reset. Until then q_rad is relative to an arbitrary power-on count and means nothing:
  /// the engine's pre-checks refuse a session with an unreferenced joint (prechecks.not_referenced).
  /// False by default: a backend has to say it is referenced.
  bool position_referenced = false;
};
static_assert(std::is_trivially_copyable_v<JointHealth>);

/// What read() returns: measured state plus health.
struct JointState {
  Vec3 q_rad = Vec3::Zero();     ///< joint position (encoder)
  Vec3 dq_radps = Vec3::Zero();  ///< joint velocity (drive-side estimate)
  std::array<JointHealth, kJoints> joints{};
  /// Per joint: when its sample was taken, CLOCK_MONOTONIC ns at reception (CAN: the kernel's
  /// SO_TIMESTAMP(ING) time of the TPDO; the simulated robot: its simulated time). 0: no sample yet.
  /// A stale joint (a missing TPDO) keeps the time of its last sample. The sample describes the
  /// plant at the SYNC before the reception, and the command computed from it acts from the next
  /// SYNC on: one period of command latency (canopen/cyclic_exchange.hpp).
  std::array<std::int64_t, kJoints> sample_time_ns{};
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
  /// Human-readable cause of the last failure ("" if none). Safe to call from any thread while the
  /// backend runs (e.g. a GUI thread during the session): the backends keep the text in an ErrorText
  /// (error_text.hpp, a seqlock'd fixed buffer the RT side writes without waiting) and return a
  /// consistent copy in a buffer of the calling thread, valid until that thread's next call.
  [[nodiscard]] virtual const char* lastError() const noexcept = 0;

  /// Reads the latest measurement. RT-safe, never throws.
  [[nodiscard]] virtual BackendStatus read(JointState& out) noexcept = 0;
  /// Sends the command for the coming period. RT-safe, never throws.
  [[nodiscard]] virtual BackendStatus write(const JointCommand& command) noexcept = 0;
  /// Quick stop (see the lifecycle above): from now on the drives get zero torque and the CiA 402
  /// quick stop, and the brakes engage; write() still runs the cycle but its command is ignored until
  /// deactivate(). Ok when the stop was sent, NotActive outside Active. RT-safe, never throws.
  [[nodiscard]] virtual BackendStatus quickStop() noexcept = 0;

  /// The cycle period the backend is configured for, s.
  [[nodiscard]] virtual double period_s() const noexcept = 0;
  /// The backend's stable name from the one table, backend_kind.hpp ("sim", "canopen").
  [[nodiscard]] virtual const char* name() const noexcept = 0;
};

}  // namespace ulel::session
