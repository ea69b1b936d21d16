#pragma once
// The holding brake of the simulated drives (canopen_sim) and of the simulated robot: the plant has no brake,
// so an engaged brake is a stiff PD about the position where it engaged plus the true gravity,
//   tau = g + I (w^2 (q_hold - q) - 2 w dq),
// and a quick-stop (or fault-reaction) ramp the same without the spring, tau = g - 2 w I dq; I is the
// diagonal of the true inertia (with the reflected rotor inertia when the plant includes it), w the bandwidth.
#include "ulel/sim/plant.hpp"
#include "ulel/types.hpp"

namespace ulel::hardware {

class HoldingBrake {
 public:
  /// Evaluates the inertia and gravity at the plant's true state (call once per period, before stepping it).
  HoldingBrake(const sim::Plant& plant, const sim::PlantConfig& config, double bandwidth_radps);
  /// The torque that holds joint j at q_hold_rad, N·m.
  [[nodiscard]] double holdTorqueNm(int j, double q_hold_rad) const noexcept;
  /// The torque that brings joint j to rest (the quick-stop ramp), N·m.
  [[nodiscard]] double rampTorqueNm(int j) const noexcept;

 private:
  Vec3 q_rad_, dq_radps_, inertia_, gravity_Nm_;
  double w_;
};

}  // namespace ulel::hardware
