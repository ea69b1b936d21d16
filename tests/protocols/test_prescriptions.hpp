#pragma once
// Shared test prescriptions for the protocols suite (in degrees for readability).
#include <numbers>

#include "ulel/protocols/prescription.hpp"

namespace ulel::protocols::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;

inline JointMotion motionDeg(double min_deg, double max_deg, double period_s) {
  JointMotion m;
  m.min_rad = min_deg * kDeg;
  m.max_rad = max_deg * kDeg;
  m.period_s = period_s;
  return m;
}

/// Elbow only, 30°..90°, period 8 s, 3 repetitions.
inline Prescription elbowOnly() {
  Prescription p;
  p.id = "elbow-test";
  p.name = "Elbow test";
  p.joints[1] = motionDeg(30.0, 90.0, 8.0);
  p.repetitions = 3;
  p.rest_pose_rad = Vec3(10.0 * kDeg, 45.0 * kDeg, 0.0);
  return p;
}

/// Shoulder -> elbow -> wrist, 2 sets of 2 with a 5 s rest, as thesis §3.5.2.
inline Prescription sequentialAll() {
  Prescription p;
  p.id = "seq-test";
  p.name = "Sequential test";
  p.ordering = Ordering::Sequential;
  p.joints[0] = motionDeg(10.0, 70.0, 10.0);
  p.joints[1] = motionDeg(20.0, 100.0, 8.0);
  p.joints[2] = motionDeg(-30.0, 30.0, 8.0);
  p.repetitions = 2;
  p.sets = 2;
  p.rest_between_sets_s = 5.0;
  p.rest_pose_rad = Vec3(10.0 * kDeg, 30.0 * kDeg, 0.0);
  return p;
}

}  // namespace ulel::protocols::test
