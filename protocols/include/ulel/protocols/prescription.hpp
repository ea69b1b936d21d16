#pragma once
// A passive flexion/extension exercise prescription: which joints move, in what
// order, over which range, how fast, how often, with which controller/observer.
// Pure data; check it with validation.hpp, turn it into a reference trajectory
// with trajectory.hpp, read/write it with protocol_file.hpp. SI units inside
// (rad, rad/s, rad/s^2, s).
//
// Motion of one joint: each cycle goes min -> max -> min, every half cycle a
// rest-to-rest minimum-jerk (quintic) move, so position, velocity and
// acceleration are continuous everywhere and zero velocity/acceleration at the
// turning points. Peak speed of a cycle = 3.75 * (max - min) / period.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ulel/control/controller_kind.hpp"
#include "ulel/observe/observer_kind.hpp"
#include "ulel/types.hpp"

namespace ulel::protocols {

enum class Joint : int { Shoulder = 0, Elbow = 1, Wrist = 2 };

/// "shoulder", "elbow", "wrist".
[[nodiscard]] const char* jointName(Joint joint) noexcept;
[[nodiscard]] const char* jointName(int joint_index) noexcept;
/// Inverse of jointName; nullopt for an unknown name.
[[nodiscard]] std::optional<Joint> jointFromName(std::string_view name) noexcept;

/// Sequential: one joint at a time, in `order` (thesis §3.5.2: shoulder, then
/// elbow, then wrist); the other joints hold. Simultaneous: all moving joints
/// start together, each with its own period.
enum class Ordering { Sequential, Simultaneous };

/// Peak speed of a min -> max rest-to-rest quintic half cycle: 15/8 * range / (period/2).
inline constexpr double kPeakSpeedPerRangeOverPeriod = 3.75;

struct JointMotion {
  double min_rad = 0.0;  ///< low turning point (each cycle starts and ends here)
  double max_rad = 0.0;  ///< high turning point
  /// Exactly one of the two paces: the period of one cycle (s), or the peak speed (rad/s)
  /// from which the period follows as 3.75 * (max - min) / peak speed.
  std::optional<double> period_s;
  std::optional<double> peak_speed_radps;

  /// centre +/- amplitude (amplitude = half the excursion, rad).
  [[nodiscard]] static JointMotion fromCentreAmplitude(double centre_rad, double amplitude_rad);
  [[nodiscard]] double centre_rad() const noexcept { return 0.5 * (min_rad + max_rad); }
  [[nodiscard]] double amplitude_rad() const noexcept { return 0.5 * (max_rad - min_rad); }
  /// The period (s) whichever pace is given; NaN if neither (invalid, see validation).
  [[nodiscard]] double effectivePeriod_s() const noexcept;
  /// The peak speed (rad/s) whichever pace is given; NaN if neither.
  [[nodiscard]] double effectivePeakSpeed_radps() const noexcept;
  bool operator==(const JointMotion&) const = default;
};

/// CPM-style progressive range: the first cycle spans `start_fraction` of the
/// prescribed excursion about its centre, widening linearly to the full range
/// after `cycles` cycles (counted per joint over the whole session).
struct ProgressiveRange {
  double start_fraction = 0.5;  ///< in (0, 1]
  int cycles = 3;               ///< >= 1
  bool operator==(const ProgressiveRange&) const = default;
};

/// Limits of a ramp (ramp-in from the arm's actual pose, ramp-out to the rest pose):
/// a rest-to-rest quintic lasting at least min_duration_s and as long as needed to
/// keep |dq| <= max_speed_radps and |ddq| <= max_accel_radps2 on every joint.
struct RampLimits {
  double min_duration_s = 2.0;
  double max_speed_radps = 0.25;
  double max_accel_radps2 = 0.5;
  bool operator==(const RampLimits&) const = default;
};

struct Prescription {
  std::string id;     ///< stable identifier (file name stem, database key)
  std::string name;   ///< human-readable title
  std::string notes;  ///< free text for the therapist
  Ordering ordering = Ordering::Sequential;
  /// Sequential order of the moving joints; empty = anatomical (shoulder, elbow, wrist).
  std::vector<Joint> order;
  /// Per joint (shoulder, elbow, wrist): its motion, or nullopt if it does not move
  /// (it then holds the rest-pose angle throughout).
  std::array<std::optional<JointMotion>, kJoints> joints;
  int repetitions = 1;               ///< cycles per joint per set
  int sets = 1;                      ///< sets of `repetitions` cycles
  double rest_between_sets_s = 0.0;  ///< hold between sets (s)
  std::optional<ProgressiveRange> progressive;
  /// A name of the controller table (ulel/control/controller_kind.hpp).
  std::string controller = std::string(control::toString(control::ControllerKind::Aitsmc));
  /// A name of the observer table (ulel/observe/observer_kind.hpp); "none": the device's default observer.
  std::string observer = std::string(observe::toString(observe::ObserverKind::SmMomentum));  ///< EXPERIMENTS.md
  Vec3 rest_pose_rad = Vec3::Zero();  ///< where ramp-out ends; hold angle of non-moving joints
  RampLimits ramp_in;
  RampLimits ramp_out;

  /// The sequential order actually used: `order`, or the moving joints in anatomical order.
  [[nodiscard]] std::vector<Joint> effectiveOrder() const;
  [[nodiscard]] bool moves(Joint j) const noexcept { return joints[static_cast<size_t>(j)].has_value(); }
  bool operator==(const Prescription& other) const;
};

}  // namespace ulel::protocols
