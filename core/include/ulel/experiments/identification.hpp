#pragma once
// Identification experiments on the simulated plant (thesis §2.6 and §3.5.1).
// Not RT (a whole experiment per call; dynamic memory allowed).
//
// Both methods drive the plant along a FourierExcitation (all joints at once)
// under PD + gravity compensation with the CAD model, 40 dB SNR position noise
// by default. The acceleration is never read from the plant: W and tau are formed
// from the measured position and the commanded torque by identify::FilteredRegressor
// (third-order SVF, 2.5 Hz; the PD's velocity is a 15 Hz SVF rate, see
// pd_velocity_filter_hz). The reflected rotor inertia Ia (catalogue value, not in
// chi) is treated as known: tau_id = tau_f - diag(Ia) ddq_f.
//  * "online": identify::OnlineEstimator (eq. 3.3, 19 parameters, chi(0) = 0).
//  * "ls": §2.6 - friction first, from constant-velocity sweeps of one joint at a
//    time (tau - G_cad = Fc sign(dq) + Fv dq, means over the cruise part of each
//    sweep, eq. 2.26); then the 13 inertial parameters by box-constrained least
//    squares around the CAD values (identify::cadBounds) with friction fixed.
// Figures, on the last evaluation_window_s of the exciting run with the final chi:
//  * relative_torque_error = ||tau_id - W_f chi_hat|| / ||tau_id|| (measured,
//    filtered signals: the thesis's ||tau - W chi_hat|| / ||tau||);
//  * relative_model_error = ||W (chi_true - chi_hat)|| / ||W chi_true|| with W at
//    the plant's true (q, dq, ddq): parameter quality, free of noise;
//  * per-parameter errors against chi_true = plant.trueExoskeletonChi() + plant.armChi().
#include <optional>
#include <string>

#include "ulel/identify/least_squares.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/sim/human_arm.hpp"
#include "ulel/types.hpp"

namespace ulel::experiments {

enum class IdentificationMethod { Online, LeastSquares };

/// "online" or "ls"; throws std::invalid_argument naming the accepted values.
[[nodiscard]] IdentificationMethod parseIdentificationMethod(const std::string& text);

struct IdentificationOptions {
  IdentificationMethod method = IdentificationMethod::Online;
  std::optional<sim::HumanArmConfig> subject;                 ///< nullopt: exoskeleton alone
  std::optional<double> position_snr_db = 40.0;               ///< nullopt: no noise
  model::DeviceConfig device = model::defaultDeviceConfig();  ///< CAD values (prior, G compensation)
  double parameter_perturbation = 0.1;                        ///< plant truth = CAD perturbed by this relative 1-sigma
  std::uint64_t seed = 1;
  double duration_s = 120.0;          ///< exciting run
  double evaluation_window_s = 20.0;  ///< figures over the last part of the exciting run
  double excitation_period_s = 10.0;
  double filter_cutoff_hz = 2.5;  ///< SVF for ddq and tau
  /// The PD's velocity: rate of a second-order SVF of the measured position at this
  /// cutoff (40 dB position noise makes a first-order-filtered difference far too noisy).
  double pd_velocity_filter_hz = 15.0;
  // online
  double online_alpha_per_s = 0.05;  ///< forgetting (thesis alpha = 2 belongs to the controller loop)
  double online_k0 = 20.0;
  double online_k_max = 20.0;
  // ls
  double ls_ridge = 1e-6;           ///< relative ridge towards the CAD values
  double ls_min_half_width = 0.05;  ///< box half-width floor (zero CAD entries, arm-added inertia)
};

struct IdentificationResult {
  IdentificationMethod method = IdentificationMethod::Online;
  Chi chi_estimated = Chi::Zero();
  Chi chi_true = Chi::Zero();   ///< trueExoskeletonChi + armChi
  Chi abs_error = Chi::Zero();  ///< |chi_hat - chi_true|
  Chi rel_error = Chi::Zero();  ///< abs_error / |chi_true| (NaN where chi_true = 0)
  double relative_torque_error = 0.0;
  double relative_model_error = 0.0;
  /// The same ratio as relative_torque_error with chi_true in place of chi_hat:
  /// the floor set by noise, filtering and unmodelled plant effects.
  double relative_torque_error_true_chi = 0.0;
  std::optional<std::array<identify::FrictionFit, kJoints>> friction;  ///< ls only
  /// options.device with chi_estimated, ready for hardware::saveDeviceConfig;
  /// nullopt (with device_problem) if the estimate is not physically valid.
  std::optional<model::DeviceConfig> identified_device;
  std::string device_problem;
};

/// Runs one identification experiment. Throws std::invalid_argument on bad options.
[[nodiscard]] IdentificationResult runIdentification(const IdentificationOptions& options);

}  // namespace ulel::experiments
