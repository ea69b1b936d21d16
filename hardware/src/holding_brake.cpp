#include "holding_brake.hpp"

#include "ulel/model/dynamics.hpp"

namespace ulel::hardware {

HoldingBrake::HoldingBrake(const sim::Plant& plant, const sim::PlantConfig& config, double bandwidth_radps)
    : w_(bandwidth_radps) {
  const sim::PlantState& truth = plant.state();
  const model::Geometry& geo = config.device.geometry;
  const Chi chi = plant.trueExoskeletonChi() + plant.armChi();
  q_rad_ = truth.q_rad;
  dq_radps_ = truth.dq_radps;
  inertia_ = model::inertiaMatrix(geo, chi, truth.q_rad).diagonal();
  if (config.include_reflected_inertia) inertia_ += config.device.reflectedInertia();
  gravity_Nm_ = model::gravityVector(geo, chi, truth.q_rad);
}

double HoldingBrake::holdTorqueNm(int j, double q_hold_rad) const noexcept {
  return gravity_Nm_[j] + inertia_[j] * (w_ * w_ * (q_hold_rad - q_rad_[j]) - 2.0 * w_ * dq_radps_[j]);
}

double HoldingBrake::rampTorqueNm(int j) const noexcept {
  return gravity_Nm_[j] - inertia_[j] * 2.0 * w_ * dq_radps_[j];
}

}  // namespace ulel::hardware
