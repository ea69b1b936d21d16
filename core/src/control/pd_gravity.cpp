#include "ulel/control/pd_gravity.hpp"

#include <stdexcept>

#include "ulel/model/dynamics.hpp"

namespace ulel::control {

PdGravityController::PdGravityController(const model::NominalModel& model, const PdGravityGains& gains)
    : model_(model), gains_(gains) {
  if (!gains.kp_Nmprad.allFinite() || (gains.kp_Nmprad.array() < 0.0).any())
    throw std::invalid_argument("pd gains: kp_Nmprad must be finite and >= 0");
  if (!gains.kd_Nmsprad.allFinite() || (gains.kd_Nmsprad.array() < 0.0).any())
    throw std::invalid_argument("pd gains: kd_Nmsprad must be finite and >= 0");
}

void PdGravityController::reset(const Vec3& /*q0_rad*/) noexcept {}

Vec3 PdGravityController::update(const ControlInput& in) noexcept {
  const Vec3 e = in.ref.q_rad - in.q_rad;
  const Vec3 de = in.ref.dq_radps - in.dq_radps;
  return gains_.kp_Nmprad.cwiseProduct(e) + gains_.kd_Nmsprad.cwiseProduct(de) +
         model::gravityVector(model_.geometry, model_.chi, in.q_rad);
}

}  // namespace ulel::control
