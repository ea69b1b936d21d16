#pragma once
// PD + gravity compensation, the baseline controller ("pd"):
//   u = Kp (q_d - q) + Kd (dq_d - dq) + G_N(q)
// with G_N from the nominal model (what the controller believes; no arm). No
// saturation here: the actuator (or the simulated plant) clamps.
//
// Default gains, Kp = diag(400, 200, 30) N·m/rad, Kd = diag(40, 20, 2) N·m·s/rad:
// with the reflected rotor inertias (M_ii ~ 4.7, 0.69, 0.036 kg·m² with subject A)
// the closed loops have w ~ 9, 17, 29 rad/s and damping ratios ~ 0.5, 0.85, 0.95;
// Kd h / M_ii << 2 at h = 1 ms. On the thesis eq. 4.29 motion with subject A the
// error stays within about 2 deg (uncompensated friction and arm weight).
#include "ulel/control/controller.hpp"
#include "ulel/model/nominal_model.hpp"

namespace ulel::control {

struct PdGravityGains {
  Vec3 kp_Nmprad = Vec3(400.0, 200.0, 30.0);
  Vec3 kd_Nmsprad = Vec3(40.0, 20.0, 2.0);
};

class PdGravityController final : public Controller {
 public:
  /// Throws std::invalid_argument if a gain is negative or not finite.
  explicit PdGravityController(const model::NominalModel& model, const PdGravityGains& gains = {});

  void reset(const Vec3& q0_rad) noexcept override;
  /// RT-safe.
  [[nodiscard]] Vec3 update(const ControlInput& in) noexcept override;
  [[nodiscard]] const char* name() const noexcept override { return "pd"; }
  [[nodiscard]] const PdGravityGains& gains() const noexcept { return gains_; }

 private:
  model::NominalModel model_;
  PdGravityGains gains_;
};

}  // namespace ulel::control
