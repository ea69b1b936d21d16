#include "ulel/protocols/trajectory.hpp"
#include "ulel/angles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ulel/protocols/protocol_error.hpp"
#include "ulel/trajectory/quintic.hpp"

namespace ulel::protocols {
namespace {
constexpr double kNegligible_rad = 1e-12;  // displacements below this need no ramp

std::string deg(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f°", radToDeg(rad));
  return buf;
}

void checkStartPose(const Vec3& q, const model::DeviceConfig& device) {
  for (int i = 0; i < kJoints; ++i) {
    const auto& spec = device.joints[static_cast<size_t>(i)];
    const std::string joint = jointName(i);
    if (!std::isfinite(q[i]))
      throw ProtocolError("protocol.start_pose.not_finite", {{"joint", joint}},
                          joint + ": the arm's start pose is not finite");
    if (q[i] < spec.q_min_rad || q[i] > spec.q_max_rad) {
      throw ProtocolError(
          "protocol.start_pose.outside_device_range",
          {{"joint", joint}, {"value_rad", q[i]}, {"min_rad", spec.q_min_rad}, {"max_rad", spec.q_max_rad}},
          joint + ": the arm's start pose " + deg(q[i]) + " is outside the device range " + deg(spec.q_min_rad) +
              " .. " + deg(spec.q_max_rad));
    }
  }
}
}  // namespace

const char* phaseName(Phase p) noexcept {
  switch (p) {
    case Phase::RampIn:
      return "ramp-in";
    case Phase::Exercise:
      return "exercise";
    case Phase::SetRest:
      return "set-rest";
    case Phase::RampOut:
      return "ramp-out";
    case Phase::Finished:
      return "finished";
  }
  return "unknown";
}

// Appends per-joint quintic segments and phase marks along a time cursor.
class ProtocolTrajectory::Builder {
 public:
  Builder(ProtocolTrajectory& out, const Prescription& p, const model::DeviceConfig& device,
          const ValidationLimits& limits)
      : out_(out), p_(p), device_(device), limits_(limits), q_(out.start_rad_) {}

  void build() {
    Vec3 target = p_.rest_pose_rad;
    for (int i = 0; i < kJoints; ++i) {
      if (p_.joints[static_cast<size_t>(i)]) target[i] = waypoint(i, 0);
    }
    out_.exercise_start_rad_ = target;
    mark(Phase::RampIn, -1, -1);
    ramp(target, p_.ramp_in);
    out_.ramp_in_end_s_ = t_;
    for (int set = 0; set < p_.sets; ++set) {
      mark(Phase::Exercise, set, -1);
      if (p_.ordering == Ordering::Sequential) {
        for (Joint j : p_.effectiveOrder()) {
          mark(Phase::Exercise, set, static_cast<int>(j));
          t_ = cycles(static_cast<int>(j), t_);
        }
      } else {
        double end = t_;
        for (int i = 0; i < kJoints; ++i) {
          if (p_.joints[static_cast<size_t>(i)]) end = std::max(end, cycles(i, t_));
        }
        t_ = end;
      }
      if (set + 1 < p_.sets && p_.rest_between_sets_s > 0.0) {
        mark(Phase::SetRest, set, -1);
        t_ += p_.rest_between_sets_s;
      }
    }
    out_.exercise_end_s_ = t_;
    mark(Phase::RampOut, -1, -1);
    ramp(p_.rest_pose_rad, p_.ramp_out);
    out_.duration_s_ = t_;
    mark(Phase::Finished, -1, -1);
  }

 private:
  // Turning point k of joint i: even k at the low side, odd at the high side, the
  // excursion scaled by the progressive fraction at cycle k / 2.
  double waypoint(int i, int k) const {
    const JointMotion& m = *p_.joints[static_cast<size_t>(i)];
    double f = 1.0;
    if (p_.progressive) {
      const double c = 0.5 * k / p_.progressive->cycles;
      f = p_.progressive->start_fraction + (1.0 - p_.progressive->start_fraction) * std::min(c, 1.0);
    }
    // Inset from the prescribed turning point, so that the full range is exactly min/max.
    const double inset = (1.0 - f) * m.amplitude_rad();
    return (k % 2 == 0) ? m.min_rad + inset : m.max_rad - inset;
  }

  // repetitions cycles of joint i from time t; returns the end time.
  double cycles(int i, double t) {
    const double half = 0.5 * p_.joints[static_cast<size_t>(i)]->effectivePeriod_s();
    int& k = waypoint_index_[static_cast<size_t>(i)];
    for (int n = 0; n < 2 * p_.repetitions; ++n) {
      ++k;
      move(i, t, half, waypoint(i, k));
      t += half;
    }
    return t;
  }

  void ramp(const Vec3& target, const RampLimits& r) {
    Vec3 vmax, amax;
    for (int i = 0; i < kJoints; ++i) {
      vmax[i] = std::min(r.max_speed_radps, allowedSpeed(device_, limits_, i));
      amax[i] = r.max_accel_radps2;
    }
    const double T =
        std::max(r.min_duration_s, trajectory::QuinticMove::minimumRestToRestDuration(target - q_, vmax, amax));
    if (T <= 0.0 || ((target - q_).cwiseAbs().maxCoeff() <= kNegligible_rad && r.min_duration_s <= 0.0)) {
      q_ = target;  // already there (to rounding): no ramp
      return;
    }
    for (int i = 0; i < kJoints; ++i) move(i, t_, T, target[i]);
    t_ += T;
  }

  void move(int i, double t0, double T, double target) {
    const double h = target - q_[i];
    if (h != 0.0) out_.segments_[static_cast<size_t>(i)].push_back({t0, T, q_[i], h});
    q_[i] = target;
  }

  void mark(Phase phase, int set, int joint) { out_.phases_.push_back({t_, {phase, set, joint}}); }

  ProtocolTrajectory& out_;
  const Prescription& p_;
  const model::DeviceConfig& device_;
  const ValidationLimits& limits_;
  Vec3 q_;
  double t_ = 0.0;
  std::array<int, kJoints> waypoint_index_{};
};

ProtocolTrajectory::ProtocolTrajectory(const Prescription& p, const Vec3& start, const model::DeviceConfig& device,
                                       const PatientRange& patient, const ValidationLimits& limits)
    : start_rad_(start), rest_rad_(p.rest_pose_rad) {
  validateOrThrow(p, device, patient, limits);
  checkStartPose(start, device);
  Builder(*this, p, device, limits).build();
}

trajectory::ReferenceSample ProtocolTrajectory::sample(double t) const noexcept {
  trajectory::ReferenceSample s;
  if (!(t >= 0.0)) t = 0.0;  // also maps NaN to the start
  for (int i = 0; i < kJoints; ++i) {
    const auto& segs = segments_[static_cast<size_t>(i)];
    const auto it =
        std::upper_bound(segs.begin(), segs.end(), t, [](double x, const Segment& seg) { return x < seg.t0_s; });
    if (it == segs.begin()) {
      s.q_rad[i] = start_rad_[i];
      continue;
    }
    const Segment& seg = *(it - 1);
    const double tau = (t - seg.t0_s) / seg.duration_s;
    if (tau >= 1.0) {
      s.q_rad[i] = seg.q0_rad + seg.h_rad;
      continue;
    }
    const double u = 1.0 - tau;
    const double invT = 1.0 / seg.duration_s;
    s.q_rad[i] = seg.q0_rad + seg.h_rad * tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
    s.dq_radps[i] = seg.h_rad * 30.0 * tau * tau * u * u * invT;
    s.ddq_radps2[i] = seg.h_rad * 60.0 * tau * u * (1.0 - 2.0 * tau) * invT * invT;
  }
  return s;
}

std::optional<double> ProtocolTrajectory::movementStart_s(double t, int joint) const noexcept {
  if (joint < 0 || joint >= kJoints || !std::isfinite(t)) return std::nullopt;
  const auto& segs = segments_[static_cast<size_t>(joint)];
  const auto it =
      std::upper_bound(segs.begin(), segs.end(), t, [](double x, const Segment& seg) { return x < seg.t0_s; });
  if (it == segs.begin()) return t;
  const Segment& seg = *(it - 1);
  return t < seg.t0_s + seg.duration_s ? seg.t0_s : t;
}

PhaseInfo ProtocolTrajectory::phaseAt(double t) const noexcept {
  if (!(t >= 0.0)) t = 0.0;
  if (t >= duration_s_) return {Phase::Finished, -1, -1};
  const auto it =
      std::upper_bound(phases_.begin(), phases_.end(), t, [](double x, const PhaseMark& m) { return x < m.t0_s; });
  return it == phases_.begin() ? PhaseInfo{} : (it - 1)->info;
}

}  // namespace ulel::protocols
