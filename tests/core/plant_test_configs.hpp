#pragma once
// Plant configurations shared by the plant_* tests.
#include "ulel/sim/plant.hpp"

namespace ulel::sim::plant_test {

/// Exact rigid body: no friction, lag, delay, saturation, quantization, noise, input.
inline PlantConfig idealConfig() {
  PlantConfig c;
  c.friction = FrictionModel::None;
  c.saturate_torque = false;
  c.current_loop_time_constant_s = 0.0;
  c.command_delay = false;
  c.encoder_counts_per_rev = 0.0;
  c.position_snr_db.reset();
  c.velocity_filter_cutoff_hz = 0.0;
  return c;
}

/// Subject A with the passive terms (stiffness, damping, reflex) switched off.
inline HumanArmConfig rigidSubjectA() {
  HumanArmConfig a = HumanArmConfig::subjectA();
  a.stiffness_Nmprad.setZero();
  a.damping_Nmsprad.setZero();
  a.reflex_gain_Nmsprad.setZero();
  return a;
}

/// Subject B, rigid body only.
inline HumanArmConfig rigidSubjectB() {
  HumanArmConfig a = HumanArmConfig::subjectB();
  a.stiffness_Nmprad.setZero();
  a.damping_Nmsprad.setZero();
  return a;
}

/// Everything on: subject A (with a reflex), friction, lag, delay, saturation,
/// quantization, 40 dB noise, external torque, parameter perturbation.
inline PlantConfig fullFidelityConfig(std::uint64_t seed = 7) {
  PlantConfig c;
  c.arm = HumanArmConfig::subjectA();
  c.arm->reflex_gain_Nmsprad = Vec3(2.0, 1.0, 0.1);
  c.position_snr_db = 40.0;
  c.parameter_perturbation = 0.1;
  c.external = ExternalTorque::thesis518();
  c.seed = seed;
  return c;
}

}  // namespace ulel::sim::plant_test
