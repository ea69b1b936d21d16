#pragma once
// The safety supervisor: independent of the controller (own configuration; it
// sees only the measured state, the reference, the command and the observer's
// estimate) and checked every cycle after the controller and before write().
//
// Rule -> action (the engine's reaction in brackets):
//   NonFinite          any NaN/Inf in q, dq, reference, command or tau_h_hat -> SafeStop
//   BackendHealth      read/write status not Ok, comm timeout, drive fault, or
//                      more than max_consecutive_late_samples late samples
//                      in a row (a late one alone is tolerated)             -> SafeStop
//   LimitSwitch        an end-of-travel switch is pressed                     -> SafeStop
//   DeadlineWatchdog   a cycle later than max_lateness_s, or a run of
//                      max_consecutive_overruns overruns                     -> SafeStop
//   TrackingError      |q_ref - q| above the bound (the loop has lost authority,
//                      or the sensor lies: a deceleration that relies on it is not safe) -> SafeStop
//   RangeOfMotion      measured q or reference outside the device or patient ROM -> ControlledStop
//   Velocity           |dq| above the bound (sensing is consistent: decelerate)  -> ControlledStop
//   InteractionTorque  |tau_h_hat| above the bound: the patient resists or a
//                      spasm starts                                          -> Hold
//                      [engine: stop the motion, then hold or move back along
//                       the path, per interaction_response; resume is manual]
//   TorqueLimit        |u| above the bound                                   -> Saturate (clamp, record)
//   EmergencyStop      operator e-stop (set by the engine, not by check())     [SafeStop]
//   Spasm              filtered residual tau_h_hat - tau_h_expected(q) above the
//                      patient's threshold (SpasmDetector, stateful; run by the
//                      engine next to check())                               [Hold,
//                      reverse to the movement start, calm, continue; stop at N]
//   TorqueSaturation   sustained saturation with a growing tracking error   [as Spasm]
// SafeStop = zero torque and brakes engaged at once (the brakes hold the arm
// against gravity; nothing measured needs to be trusted). ControlledStop =
// decelerate along a quintic to rest, hold actively, then brake; while it runs
// (scope Braking) any further Hold/ControlledStop/SafeStop verdict escalates to
// a SafeStop (the engine does this), e.g. a tracking error during the deceleration.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "ulel/model/device_config.hpp"
#include "ulel/session/robot_backend.hpp"
#include "ulel/session/spasm_detector.hpp"
#include "ulel/trajectory/reference.hpp"
#include "ulel/types.hpp"

namespace ulel::session {

/// Bit flags (TelemetrySample::safety_flags).
enum class SafetyRule : std::uint32_t {
  None = 0,
  RangeOfMotion = 1u << 0,
  Velocity = 1u << 1,
  TorqueLimit = 1u << 2,
  TrackingError = 1u << 3,
  InteractionTorque = 1u << 4,
  NonFinite = 1u << 5,
  DeadlineWatchdog = 1u << 6,
  BackendHealth = 1u << 7,
  LimitSwitch = 1u << 8,
  EmergencyStop = 1u << 9,
  Spasm = 1u << 10,             ///< spasm_detector.hpp (set by the engine)
  TorqueSaturation = 1u << 11,  ///< sustained saturation with a growing error (spasm_detector.hpp)
};
[[nodiscard]] constexpr std::uint32_t bit(SafetyRule r) noexcept { return static_cast<std::uint32_t>(r); }
[[nodiscard]] const char* toString(SafetyRule r) noexcept;

/// Ordered by severity.
enum class SafetyAction : std::uint8_t { None, Saturate, Hold, ControlledStop, SafeStop };
[[nodiscard]] const char* toString(SafetyAction a) noexcept;

/// What the engine does after an InteractionTorque trip.
enum class InteractionResponse : std::uint8_t {
  Hold,     ///< decelerate and hold where the arm is
  Reverse,  ///< decelerate and move back along the path by reverse_s, then hold
};

struct JointSafetyLimits {
  double device_min_rad = 0.0, device_max_rad = 0.0;    ///< device ROM (inside the limit switches)
  double patient_min_rad = 0.0, patient_max_rad = 0.0;  ///< the patient's prescribed ROM
  double max_speed_radps = 1.0;
  double max_torque_Nm = 10.0;
  double max_tracking_error_rad = 0.2;
  double max_interaction_Nm = 5.0;
};

struct SafetyConfig {
  std::array<JointSafetyLimits, kJoints> joints{};
  double rom_tolerance_rad = 0.0;  ///< measured q may exceed the ROM by this much before a trip
  InteractionResponse interaction_response = InteractionResponse::Hold;
  double reverse_s = 1.0;  ///< how far back along the reference time Reverse goes
  bool watchdog_enabled = true;
  double max_lateness_s = 0.005;                ///< one cycle this late after its deadline trips
  std::uint32_t max_consecutive_overruns = 10;  ///< or this many overruns in a row
  /// read() returning Timeout without the backend declaring the link lost (comm_timeout) is a late
  /// sample: up to this many in a row are tolerated (the cycle reuses the last good sample); one
  /// more trips BackendHealth (value: the run, limit: this). 0: none tolerated.
  std::uint32_t max_consecutive_late_samples = 2;
  SpasmDetectionConfig spasm{};  ///< off by default; the app enables it for every patient session

  /// Device ROM = limit switches moved inward by margin_rad; patient ROM = device ROM;
  /// speed = nominal joint speed; torque = nominal (continuous) joint torque;
  /// tracking 0.2 rad; interaction 5 / 3 / 1 N·m (shoulder/elbow/wrist).
  [[nodiscard]] static SafetyConfig fromDevice(const model::DeviceConfig& device, double margin_rad = 0.02);
};

/// nullopt if valid, otherwise a message naming the field, e.g.
/// "joints[1].patient_max_rad (2.0) is outside the device ROM [0.19, 1.90]".
[[nodiscard]] std::optional<std::string> validate(const SafetyConfig& config);

/// Which rules apply in the engine's current situation.
enum class SupervisionScope : std::uint8_t {
  Passive,   ///< brakes engaged / not moving (idle, pre-checks, terminal): health, non-finite, watchdog
  Tracking,  ///< following a reference: every rule
  Holding,   ///< holding a paused pose: every rule but InteractionTorque
  Braking,   ///< controlled stop in progress: every rule but RangeOfMotion, Velocity and InteractionTorque
};

struct SafetyInput {
  const JointState* measured = nullptr;  ///< required
  bool backend_ok = true;  ///< read (and last write) returned Ok, or read returned a late sample (Timeout)
  std::uint32_t consecutive_late_samples = 0;              ///< the run of late samples this cycle ends (0: on time)
  const trajectory::ReferenceSample* reference = nullptr;  ///< required
  Vec3 u_Nm = Vec3::Zero();                                ///< controller command
  const Vec3* tau_h_hat_Nm = nullptr;                      ///< observer estimate; nullptr without observer
  double lateness_s = 0.0;                                 ///< wake-up after the deadline, this cycle
  std::uint32_t consecutive_overruns = 0;
  SupervisionScope scope = SupervisionScope::Tracking;
};

struct SafetyVerdict {
  SafetyAction action = SafetyAction::None;
  std::uint32_t flags = 0;             ///< every rule active this cycle
  Vec3 u_Nm = Vec3::Zero();            ///< command after saturation
  SafetyRule rule = SafetyRule::None;  ///< the rule behind the action (first of the most severe)
  std::int8_t joint = -1;              ///< its joint, -1 if not joint-specific
  double value = 0.0, limit = 0.0;     ///< the offending value and its bound (SI)
};

/// The range of motion a joint may use: the device's and the patient's, intersected (rad).
struct JointRangeOfMotion {
  double lo_rad = 0.0, hi_rad = 0.0;
};

/// A reference within this of the range's edge is on it: the rounding of a trajectory that
/// ends exactly at a turning point on the edge (q0 + h), not a movement past it.
inline constexpr double kRangeRounding_rad = 1e-9;

class SafetySupervisor {
 public:
  /// Throws std::invalid_argument (naming the field) if the config is invalid.
  explicit SafetySupervisor(const SafetyConfig& config);
  /// One check. RT-safe: no allocation, lock, I/O or exception.
  [[nodiscard]] SafetyVerdict check(const SafetyInput& in) const noexcept;
  /// True if q lies inside both ROMs on every joint (with the tolerance). RT-safe.
  [[nodiscard]] bool insideRangeOfMotion(const Vec3& q_rad, double tolerance_rad) const noexcept;
  /// The range the range-of-motion rule enforces on joint j (both ROMs). RT-safe.
  [[nodiscard]] JointRangeOfMotion rangeOfMotion(int j) const noexcept;
  [[nodiscard]] const SafetyConfig& config() const noexcept { return config_; }

 private:
  SafetyConfig config_;
};

}  // namespace ulel::session
