#pragma once
// The simulated plant: what the controller does not know. Exoskeleton with its
// own "true" parameters and reflected motor inertia, a strapped human arm,
// friction, actuator saturation / current-loop lag / one-sample delay, encoder
// quantization and noise, and an external torque input. Fixed-step RK4 with
// substeps inside each control period, zero-order hold on the command.
// Deterministic for a given seed. step() is RT-safe (no heap after construction).
#include <cstdint>
#include <optional>
#include <random>

#include "ulel/model/device_config.hpp"
#include "ulel/sim/human_arm.hpp"
#include "ulel/types.hpp"

namespace ulel::sim {

enum class FrictionModel {
  None,        ///< no friction
  SmoothCoulomb,  ///< Fc tanh(dq / width) + Fv dq
  StickSlip,   ///< Karnopp stick-slip: sticks while |dq| < width and |net torque| <= Fs
};

/// External torque on the joints, tau_ext(t) in N·m (thesis eq. 5.18 when enabled).
struct ExternalTorque {
  bool enabled = false;
  double start_s = 5.0;
  Vec3 amplitude_Nm = Vec3(3.0, 2.0, 0.1);
  double angular_frequency_radps = 1.0;
  /// tau_ext(t) = amplitude sin(w (t - start)) for t >= start, else 0.
  [[nodiscard]] Vec3 at(double t_s) const noexcept;
  static ExternalTorque thesis518() { ExternalTorque e; e.enabled = true; return e; }
};

struct PlantConfig {
  model::DeviceConfig device = model::defaultDeviceConfig();  ///< nominal device; truth derives from it
  double parameter_perturbation = 0.0;  ///< relative 1-sigma perturbation of each chi entry (seeded)
  bool include_reflected_inertia = true;
  std::optional<HumanArmConfig> arm;    ///< nullopt: no subject
  FrictionModel friction = FrictionModel::SmoothCoulomb;
  double friction_width_radps = 0.01;   ///< tanh width / stick band
  double stiction_ratio = 1.2;          ///< Fs / Fc for StickSlip
  bool saturate_torque = true;          ///< clamp at the joints' peak torques
  double current_loop_time_constant_s = 0.0005;  ///< first-order lag; 0 disables
  bool command_delay = true;            ///< one control-period delay on the command
  double encoder_counts_per_rev = 4096.0 * 4.0;  ///< motor-side counts (x transmission ratio at the joint); 0 disables
  std::optional<double> position_snr_db;  ///< additive white noise on positions at this SNR; nullopt: none
  double velocity_filter_cutoff_hz = 50.0;   ///< 1st-order low-pass on the encoder difference; 0: raw difference
  ExternalTorque external{};
  double control_period_s = 1e-3;
  int substeps = 4;                     ///< RK4 steps per control period
  std::uint64_t seed = 1;
};

struct PlantState {
  double t_s = 0.0;
  Vec3 q_rad = Vec3::Zero();
  Vec3 dq_radps = Vec3::Zero();
  Vec3 ddq_radps2 = Vec3::Zero();
  Vec3 tau_motor_Nm = Vec3::Zero();  ///< torque the actuators actually deliver
  Vec3 tau_h_Nm = Vec3::Zero();      ///< true human(+external)-to-exoskeleton torque
  Vec3 tau_ext_Nm = Vec3::Zero();    ///< the external-torque part of tau_h
};

struct PlantMeasurement {
  Vec3 q_rad = Vec3::Zero();     ///< quantized, noisy encoder position
  Vec3 dq_radps = Vec3::Zero();  ///< filtered encoder velocity
};

class Plant {
 public:
  explicit Plant(const PlantConfig& config);

  /// Sets the true state and clears actuator/filter state. Not RT.
  void reset(const Vec3& q0_rad, const Vec3& dq0_radps = Vec3::Zero());
  /// Advances one control period with tau_cmd held (ZOH). RT-safe.
  void step(const Vec3& tau_cmd_Nm) noexcept;

  [[nodiscard]] const PlantState& state() const noexcept { return state_; }
  [[nodiscard]] const PlantMeasurement& measurement() const noexcept { return meas_; }
  [[nodiscard]] const PlantConfig& config() const noexcept { return config_; }
  /// The true exoskeleton base parameters (after perturbation, without the arm).
  [[nodiscard]] const Chi& trueExoskeletonChi() const noexcept { return chi_exo_; }
  /// The arm's rigid-body base parameters (zero without a subject).
  [[nodiscard]] const Chi& armChi() const noexcept { return chi_arm_; }
  /// Total mechanical energy (kinetic + gravitational potential) of exo + arm + rotors, J.
  [[nodiscard]] double mechanicalEnergy() const noexcept;

 private:
  struct Derivative { Vec3 dq, ddq, dtau; };
  Derivative derivative(const Vec3& q, const Vec3& dq, const Vec3& tau_act, const Vec3& tau_target, double t) const noexcept;
  void measure() noexcept;

  PlantConfig config_;
  Chi chi_exo_ = Chi::Zero();
  Chi chi_arm_ = Chi::Zero();
  Chi chi_rigid_ = Chi::Zero();  ///< exo + arm, friction zeroed
  Vec3 Ia_ = Vec3::Zero();
  PlantState state_;
  PlantMeasurement meas_;
  Vec3 tau_delayed_ = Vec3::Zero();
  Vec3 q_meas_prev_ = Vec3::Zero();
  Vec3 noise_sigma_rad_ = Vec3::Zero();
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace ulel::sim
