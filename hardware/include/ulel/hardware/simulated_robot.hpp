#pragma once
// The simulated robot: a RobotBackend around sim::Plant, advanced one control
// period per write() (lockstep with the engine, in either clock mode).
//
// Brakes: the plant has no brake model, so an engaged brake is emulated at the
// joint by the holding-brake law the simulated drives use too: a stiff PD about the
// position where it engaged plus the true gravity torque (bandwidth
// brake_bandwidth_radps on the true joint inertia), a few mrad of give.
//
// Fault injection at the backend seam (QGroundControl MockLink style), each
// active over [start_s, start_s + duration_s) of simulated time:
//   CommTimeout     read()/write() return Timeout, comm_timeout is set, the
//                   measurement is stale, and the drives' own watchdog brakes all joints
//   DriveFault      the joint's drive_fault flag is set, its drive state is Fault with
//                   fault_code = value (a CiA 402 error code 1..0xFFFF; otherwise 0x1000,
//                   generic error) and its drive brakes; the code stays until activate()
//   EncoderFreeze   the joint's q and dq stay at their values at fault start
//   EncoderNaN      the joint's q reads NaN
//   EncoderJump     the joint's q reads value rad off
//   Stall           the first read() in the window blocks for value seconds (a late read)
//   LimitSwitch     the joint's switch reads pressed (value >= 0: high side, < 0: low side)
//   ExternalTorque  value N·m acts on the joint (a spasm or the patient resisting);
//                   sinusoidal disturbances and reflexes are set in PlantConfig instead
// and, in the configuration, drives that never reach "operation enabled":
//   fail_activation activate() fails with Error (state Error, lastError() says why)
// Real switches also trip when the true position passes the device's limit-switch positions.
//
// Referencing (JointHealth::position_referenced). The simulated encoders measure the true
// position, and the plant's start pose q0_rad is the known pose, so by default every joint
// starts referenced (as if the therapist had confirmed the reference pose; the simulated
// sessions and the GUI need no extra step). SimulatedRobotConfig::referenced configures a joint
// unreferenced (an incremental encoder not homed yet: the engine's pre-checks refuse the
// session, prechecks.not_referenced); referenceAtCurrentPose() is the reference step (the
// confirmation of the known pose: the plant is where it was configured), allowed in Inactive.
// A new configure() (the drives powered up again) returns to the configured flags.
//
// Drive states (JointHealth::drive_state) as a CiA 402 drive would report them: Switched on
// while the brake is commanded, Operation enabled with torque, Fault in a DriveFault,
// Quick stop active after quickStop() (every later command is ignored: zero torque and the
// brakes, until deactivate()). sample_time_ns is the simulated time of the sample (the
// plant's t_s in ns, from 0 at configure()), the same on every joint.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "ulel/session/backend_kind.hpp"
#include "ulel/session/error_text.hpp"
#include "ulel/session/robot_backend.hpp"
#include "ulel/sim/plant.hpp"

namespace ulel::hardware {

enum class FaultKind : std::uint8_t {
  CommTimeout,
  DriveFault,
  EncoderFreeze,
  EncoderNaN,
  EncoderJump,
  Stall,
  LimitSwitch,
  ExternalTorque
};
[[nodiscard]] const char* toString(FaultKind k) noexcept;

struct FaultInjection {
  FaultKind kind = FaultKind::CommTimeout;
  int joint = 0;         ///< 0..2 for joint-specific faults
  double start_s = 0.0;  ///< simulated time at which the fault becomes active
  double duration_s = std::numeric_limits<double>::infinity();
  double value = 0.0;  ///< meaning per kind (see above)
};

struct SimulatedRobotConfig {
  sim::PlantConfig plant{};
  Vec3 q0_rad = Vec3(0.3, 1.0, 0.0);    ///< initial true position (at rest)
  double brake_bandwidth_radps = 40.0;  ///< brake emulation stiffness
  bool fail_activation = false;         ///< fault injection: activate() fails (see above)
  /// Per joint: referenced at configure() (see the header comment). false: the joint needs
  /// referenceAtCurrentPose() before a session can start.
  std::array<bool, kJoints> referenced{true, true, true};
};

class SimulatedRobot final : public session::RobotBackend {
 public:
  static constexpr int kMaxFaults = 8;

  /// Throws std::invalid_argument naming the field for an invalid configuration.
  explicit SimulatedRobot(const SimulatedRobotConfig& config);

  [[nodiscard]] session::BackendStatus configure() override;
  [[nodiscard]] session::BackendStatus activate() override;
  [[nodiscard]] session::BackendStatus deactivate() override;
  [[nodiscard]] session::BackendStatus recover() override;
  [[nodiscard]] session::BackendState state() const noexcept override { return state_; }
  /// Any thread (error_text.hpp).
  [[nodiscard]] const char* lastError() const noexcept override { return last_error_.c_str(); }

  /// RT-safe (a Stall fault sleeps on purpose).
  [[nodiscard]] session::BackendStatus read(session::JointState& out) noexcept override;
  /// Applies the command (brakes, faults) and advances the plant one period. RT-safe.
  [[nodiscard]] session::BackendStatus write(const session::JointCommand& command) noexcept override;
  /// RT-safe (see the header comment).
  [[nodiscard]] session::BackendStatus quickStop() noexcept override;

  [[nodiscard]] double period_s() const noexcept override { return config_.plant.control_period_s; }
  [[nodiscard]] const char* name() const noexcept override {
    return session::toString(session::BackendKind::Sim).data();
  }

  /// The reference step: confirms the known pose (the plant's pose, see the header comment) and marks every
  /// joint referenced. Inactive only (NotActive otherwise, nothing changes). Not RT.
  [[nodiscard]] session::BackendStatus referenceAtCurrentPose();
  [[nodiscard]] bool positionReferenced(int joint) const noexcept {
    return joint >= 0 && joint < kJoints && referenced_[static_cast<std::size_t>(joint)];
  }

  /// Schedules a fault. Not RT; call before the session or between lockstep cycles
  /// from the engine's thread. Throws std::invalid_argument for a bad joint/value
  /// or when kMaxFaults are already scheduled.
  void injectFault(const FaultInjection& fault);
  void clearFaults() noexcept { fault_count_ = 0; }

  /// The plant (after configure()). Throws std::logic_error before.
  [[nodiscard]] const sim::Plant& plant() const;
  [[nodiscard]] const session::JointCommand& lastCommand() const noexcept { return last_command_; }
  [[nodiscard]] std::uint64_t writes() const noexcept { return writes_; }

 private:
  struct ScheduledFault {
    FaultInjection fault;
    bool served = false;  // Stall: already slept
  };
  [[nodiscard]] bool active(const FaultInjection& f) const noexcept;
  [[nodiscard]] bool anyActive(FaultKind kind, int joint) const noexcept;

  SimulatedRobotConfig config_;
  session::BackendState state_ = session::BackendState::Unconfigured;
  session::ErrorText last_error_;
  std::optional<sim::Plant> plant_;
  std::array<ScheduledFault, kMaxFaults> faults_{};
  int fault_count_ = 0;
  session::JointCommand last_command_{};
  std::array<bool, kJoints> braked_{true, true, true};
  Vec3 brake_q_rad_ = Vec3::Zero();
  session::JointState last_state_{};
  std::array<bool, kJoints> frozen_{};
  Vec3 frozen_q_rad_ = Vec3::Zero(), frozen_dq_radps_ = Vec3::Zero();
  std::uint64_t writes_ = 0;
  bool quick_stop_ = false;
  std::array<std::uint16_t, kJoints> fault_code_{};
  std::array<bool, kJoints> referenced_{};
};

}  // namespace ulel::hardware
