#pragma once
// The interface every joint-torque controller implements. The session engine
// calls update() at 1 kHz from the real-time thread.
#include "ulel/trajectory/reference.hpp"
#include "ulel/types.hpp"

namespace ulel::control {

struct ControlInput {
  double t_s = 0.0;                 ///< time since the controller's reset
  double dt_s = 1e-3;               ///< control period
  Vec3 q_rad = Vec3::Zero();        ///< measured position
  Vec3 dq_radps = Vec3::Zero();     ///< measured or observer-estimated velocity
  trajectory::ReferenceSample ref;  ///< q_d, dq_d, ddq_d
};

class Controller {
 public:
  virtual ~Controller() = default;
  /// Clears all internal state (integrals, adaptive gains) at session start.
  /// May be called outside the RT thread only.
  virtual void reset(const Vec3& q0_rad) noexcept = 0;
  /// Joint torque command in N·m. RT-safe in every implementation: no
  /// allocation, lock, I/O or exception; fixed-size Eigen only.
  [[nodiscard]] virtual Vec3 update(const ControlInput& in) noexcept = 0;
  /// Short stable identifier ("pd", "aitsmc", "adaptive", "adaptive-noest").
  [[nodiscard]] virtual const char* name() const noexcept = 0;
};

}  // namespace ulel::control
