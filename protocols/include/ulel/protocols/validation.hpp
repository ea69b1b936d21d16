#pragma once
// Checks a prescription against the device (range of motion of Table 2.2 shrunk
// by a safety margin, nominal speeds of Table 2.1 and a lower clinical speed
// cap, the device's maximum session length), the patient's own prescribed range, upper
// bounds on every duration, period and count (kMax* below), and plain nonsense (model card
// erratum 7: a clinical protocol is never accepted outside the range of motion).
// Every problem is reported, one issue per violation, each naming the joint and
// the bound, e.g. "elbow: minimum 6.0° is below the device limit 15.0° (10.0° + 5.0° margin)".
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ulel/angles.hpp"
#include "ulel/error.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/protocols/prescription.hpp"

namespace ulel::protocols {

/// A patient's prescribed range for one joint (rad), set by the therapist.
struct JointRange {
  double min_rad = 0.0;
  double max_rad = 0.0;
};

/// Per joint (shoulder, elbow, wrist) an optional range; nullopt = no patient limit.
struct PatientRange {
  std::array<std::optional<JointRange>, kJoints> joints{};
};

/// The patient's range from a patient record's per-joint optional ranges (anything with min_rad
/// and max_rad: the database's prescribed_range): the one conversion every caller uses.
template <class PerJointRanges>
[[nodiscard]] PatientRange patientRangeFrom(const PerJointRanges& per_joint) {
  PatientRange r;
  for (std::size_t j = 0; j < kJoints; ++j) {
    if (const auto& pr = per_joint[j]) r.joints[j] = JointRange{pr->min_rad, pr->max_rad};
  }
  return r;
}

struct ValidationLimits {
  /// Kept clear of each limit switch (rad). Default 5°.
  double range_margin_rad = degToRad(5.0);
  /// Clinical cap on every joint's peak speed (rad/s), applied below the device's nominal
  /// speed. Default 45°/s: well above the 16°/s peak of the thesis's passive exercise
  /// (eq. 4.29), well below the nominal 110°/s of the shoulder drive (Table 2.1).
  double clinical_speed_cap_radps = degToRad(45.0);
};

/// Upper bounds against absurd sessions (and absurd segment tables): a session has at most
/// kMaxSets sets of at most kMaxRepetitions cycles.
inline constexpr int kMaxRepetitions = 1000;
inline constexpr int kMaxSets = 100;
/// Longest cycle of one joint (s), whichever pace is given (a peak speed of 1e-300 rad/s
/// means a cycle of 1e300 s). CPM devices run cycles of seconds to a few minutes.
inline constexpr double kMaxPeriod_s = 300.0;
/// Longest rest between two sets (s).
inline constexpr double kMaxRestBetweenSets_s = 600.0;
/// Longest ramp minimum duration (s), and the slowest ramp speed (rad/s, 1°/s) and
/// acceleration (rad/s², 1°/s²) limits: a slower ramp over the device's range would last
/// longer than a session.
inline constexpr double kMaxRampMinDuration_s = 60.0;
inline constexpr double kMinRampSpeed_radps = degToRad(1.0);
inline constexpr double kMinRampAccel_radps2 = degToRad(1.0);
/// Most cycles of a progressive widening.
inline constexpr int kMaxProgressiveCycles = 1000;

/// Duration of the exercise part (s): per set, the sequential joints' repetitions × period
/// one after the other, or the longest simultaneous joint; plus the rests between sets.
/// NaN if a moving joint has no pace. The session adds the ramp-in and ramp-out to it.
[[nodiscard]] double exerciseDuration_s(const Prescription& prescription) noexcept;
/// The shortest the whole session can be (s): the exercise plus both ramps' minimum
/// durations. validate() refuses it above the device's max_session_s.
[[nodiscard]] double minimumSessionDuration_s(const Prescription& prescription) noexcept;

/// One problem. code and params are stable (ulel/error.hpp), e.g.
/// "protocol.range.below_device_limit" {joint, quantity ("min", "max", "rest_pose"), value_rad,
/// limit_rad, device_limit_rad, margin_rad}; the message is the English sentence.
struct ValidationIssue {
  std::string field;    ///< the prescription field, e.g. "joints.elbow.min_rad"
  std::string message;  ///< human-readable, names joint and bound
  std::string code;
  std::vector<ErrorParam> params;
};

/// The band a joint may be commanded in: device range shrunk by the margin,
/// intersected with the patient's range if any (rad).
[[nodiscard]] JointRange allowedRange(const model::DeviceConfig& device, const PatientRange& patient,
                                      const ValidationLimits& limits, int joint_index);
/// The speed cap of a joint: min(nominal speed, clinical cap) (rad/s).
[[nodiscard]] double allowedSpeed(const model::DeviceConfig& device, const ValidationLimits& limits, int joint_index);

/// All problems found; empty means valid.
[[nodiscard]] std::vector<ValidationIssue> validate(const Prescription& prescription, const model::DeviceConfig& device,
                                                    const PatientRange& patient = {},
                                                    const ValidationLimits& limits = {});

/// Throws ProtocolError "protocol.refused" {protocol} whose details are the issues (each with
/// its code and parameters) and whose message lists every issue ("; "-separated), if any.
void validateOrThrow(const Prescription& prescription, const model::DeviceConfig& device,
                     const PatientRange& patient = {}, const ValidationLimits& limits = {});

}  // namespace ulel::protocols
