#pragma once
// What a session follows: a reference trajectory plus its phase boundaries.
//   [0, ramp_in_end_s)               ramp-in  (from where the arm is into the exercise)
//   [ramp_in_end_s, exercise_end_s)  exercise (tracking metrics are computed here)
//   [exercise_end_s, duration())     ramp-out along the trajectory, if it has one;
// then the engine moves to rest_pose_rad along a quintic if the trajectory does
// not already end there (and for endless trajectories right at exercise_end_s).
// The app fills the struct directly; protocols expose rampInEnd_s() /
// exerciseEnd_s() / duration() and convert with fromProtocol().
#include <optional>
#include <string>

#include "ulel/session/safety_supervisor.hpp"
#include "ulel/trajectory/reference.hpp"
#include "ulel/types.hpp"

namespace ulel::session {

struct SessionPlan {
  const trajectory::ReferenceTrajectory* reference = nullptr;  ///< not owned; must outlive the engine
  double ramp_in_end_s = 0.0;
  double exercise_end_s = 0.0;
  Vec3 rest_pose_rad = Vec3::Zero();

  /// For any trajectory type with rampInEnd_s() and exerciseEnd_s() (a protocol).
  template <class Protocol>
  [[nodiscard]] static SessionPlan fromProtocol(const Protocol& protocol, const Vec3& rest_pose_rad) {
    SessionPlan p;
    p.reference = &protocol;
    p.ramp_in_end_s = protocol.rampInEnd_s();
    p.exercise_end_s = protocol.exerciseEnd_s();
    p.rest_pose_rad = rest_pose_rad;
    return p;
  }
  /// For a protocol that also knows its rest pose (restPose()).
  template <class Protocol>
  requires requires(const Protocol& p) { Vec3(p.restPose()); }
  [[nodiscard]] static SessionPlan fromProtocol(const Protocol& protocol) {
    return fromProtocol(protocol, protocol.restPose());
  }
};

/// Checks the plan before a session (not RT): reference present, 0 <= ramp_in_end_s
/// <= exercise_end_s (finite) <= duration, rest pose and the reference (sampled every
/// 10 ms over [0, end of ramp-out]) finite and inside the supervisor's range of motion.
/// nullopt if valid, otherwise a message naming the field and, for ROM, the joint and time.
[[nodiscard]] std::optional<std::string> validate(const SessionPlan& plan, const SafetySupervisor& supervisor);

}  // namespace ulel::session
