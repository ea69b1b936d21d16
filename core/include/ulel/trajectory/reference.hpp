#pragma once
// A reference trajectory q_d(t) with its first two derivatives.
#include "ulel/types.hpp"

namespace ulel::trajectory {

struct ReferenceSample {
  Vec3 q_rad = Vec3::Zero();
  Vec3 dq_radps = Vec3::Zero();
  Vec3 ddq_radps2 = Vec3::Zero();
};

class ReferenceTrajectory {
 public:
  virtual ~ReferenceTrajectory() = default;
  /// Reference at time t_s (seconds from the start of the motion). RT-safe in
  /// every implementation: no allocation, lock, I/O or exception.
  [[nodiscard]] virtual ReferenceSample sample(double t_s) const noexcept = 0;
  /// Total duration in s (infinity for an endless trajectory).
  [[nodiscard]] virtual double duration() const noexcept = 0;
};

}  // namespace ulel::trajectory
