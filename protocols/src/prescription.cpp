#include "ulel/protocols/prescription.hpp"
#include "ulel/joints.hpp"

#include <limits>

namespace ulel::protocols {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

const char* jointName(int i) noexcept { return jointNameOf(i).data(); }
const char* jointName(Joint j) noexcept { return jointName(static_cast<int>(j)); }

std::optional<Joint> jointFromName(std::string_view name) noexcept {
  if (const auto i = jointIndex(name)) return static_cast<Joint>(*i);
  return std::nullopt;
}

JointMotion JointMotion::fromCentreAmplitude(double centre_rad, double amplitude_rad) {
  JointMotion m;
  m.min_rad = centre_rad - amplitude_rad;
  m.max_rad = centre_rad + amplitude_rad;
  return m;
}

double JointMotion::effectivePeriod_s() const noexcept {
  if (period_s) return *period_s;
  if (peak_speed_radps) return kPeakSpeedPerRangeOverPeriod * (max_rad - min_rad) / *peak_speed_radps;
  return kNaN;
}

double JointMotion::effectivePeakSpeed_radps() const noexcept {
  if (peak_speed_radps) return *peak_speed_radps;
  if (period_s) return kPeakSpeedPerRangeOverPeriod * (max_rad - min_rad) / *period_s;
  return kNaN;
}

std::vector<Joint> Prescription::effectiveOrder() const {
  if (!order.empty()) return order;
  std::vector<Joint> result;
  for (int i = 0; i < kJoints; ++i) {
    if (joints[static_cast<size_t>(i)]) result.push_back(static_cast<Joint>(i));
  }
  return result;
}

bool Prescription::operator==(const Prescription& o) const {
  return id == o.id && name == o.name && notes == o.notes && ordering == o.ordering && order == o.order &&
         joints == o.joints && repetitions == o.repetitions && sets == o.sets &&
         rest_between_sets_s == o.rest_between_sets_s && progressive == o.progressive && controller == o.controller &&
         observer == o.observer && rest_pose_rad == o.rest_pose_rad && ramp_in == o.ramp_in && ramp_out == o.ramp_out;
}

}  // namespace ulel::protocols
