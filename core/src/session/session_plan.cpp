#include "ulel/session/session_plan.hpp"

#include <cmath>
#include <sstream>

namespace ulel::session {

std::optional<std::string> validate(const SessionPlan& plan, const SafetySupervisor& supervisor) {
  if (plan.reference == nullptr) return "reference is missing";
  const double ri = plan.ramp_in_end_s, ex = plan.exercise_end_s;
  if (!(std::isfinite(ri) && ri >= 0.0)) return "ramp_in_end_s must be finite and >= 0";
  if (!(std::isfinite(ex) && ex >= ri)) {
    std::ostringstream m;
    m << "exercise_end_s (" << ex << " s) must be finite and >= ramp_in_end_s (" << ri << " s)";
    return m.str();
  }
  const double duration = plan.reference->duration();
  if (!(duration >= ex)) {
    std::ostringstream m;
    m << "exercise_end_s (" << ex << " s) exceeds the trajectory duration (" << duration << " s)";
    return m.str();
  }
  auto outside = [&](const Vec3& q, const char* what, double t) -> std::optional<std::string> {
    for (int j = 0; j < kJoints; ++j) {
      const JointRangeOfMotion rom = supervisor.rangeOfMotion(j);
      const double lo = rom.lo_rad, hi = rom.hi_rad;
      if (!(q[j] >= lo - kRangeRounding_rad && q[j] <= hi + kRangeRounding_rad)) {
        std::ostringstream m;
        m << what << " leaves the range of motion on joint " << j;
        if (t >= 0.0) m << " at t = " << t << " s";
        m << " (q = " << q[j] << " rad, ROM [" << lo << ", " << hi << "] rad)";
        return m.str();
      }
    }
    return std::nullopt;
  };
  if (!std::isfinite(plan.rest_pose_rad.sum())) return "rest_pose_rad must be finite";
  if (auto e = outside(plan.rest_pose_rad, "rest_pose_rad", -1.0)) return e;
  const double end = std::isfinite(duration) ? duration : ex;
  const double step = 0.01;
  const long n = static_cast<long>(std::ceil(end / step));
  for (long i = 0; i <= n; ++i) {
    const double t = std::fmin(static_cast<double>(i) * step, end);
    const trajectory::ReferenceSample s = plan.reference->sample(t);
    if (!std::isfinite(s.q_rad.sum()) || !std::isfinite(s.dq_radps.sum()) || !std::isfinite(s.ddq_radps2.sum())) {
      std::ostringstream m;
      m << "reference is not finite at t = " << t << " s";
      return m.str();
    }
    if (auto e = outside(s.q_rad, "reference", t)) return e;
  }
  return std::nullopt;
}

}  // namespace ulel::session
