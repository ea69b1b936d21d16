#pragma once
// Experiment E1: thesis Table 3.1, the ch. 3 adaptive controller with and without
// its on-line estimator (§3.5.2), on the simulated ULEL with a strapped arm.
// Protocol: experiments::E1Trajectory (shoulder, then elbow, then wrist
// flexion/extension, minimum-jerk moves, one joint at a time), q(0) = 0 (the
// elbow starts below its 10 deg limit switch, as in the thesis's simulation: an
// experiment, not a clinical protocol), 40 dB SNR white noise on the measured
// positions (SNR against each joint's RMS over the E1 motion), gains of §3.5.2:
// K_a = 0.5 I, K_i(0) = 20 I, K_v = 10 I, lambda = 10, alpha = 2, gamma = 20
// (gamma = 0: without the estimator); 16 adapted parameters (erratum 6), chi(0) = 0.
// Metrics over the whole run, with the plant's TRUE position (the noisy
// measurement would put a 1 % floor under the ratio): ||q - q_d|| / ||q|| per
// joint in percent, and max |tau| of the command.
#include <optional>

#include "ulel/sim/human_arm.hpp"
#include "ulel/sim/plant.hpp"
#include "ulel/types.hpp"

namespace ulel::experiments {

struct ThesisE1Options {
  /// Plant options (sim::PlantConfig defaults: Ia, smooth friction, saturation,
  /// lag, delay, encoder). E1 overrides arm, position_snr_db and
  /// position_signal_rms_rad from the fields below.
  sim::PlantConfig plant{};
  std::optional<sim::HumanArmConfig> subject = sim::HumanArmConfig::subjectA();  ///< the strapped arm
  std::optional<double> position_snr_db = 40.0;
  double move_s = 4.0;  ///< E1Trajectory move duration
  double hold_s = 1.0;  ///< E1Trajectory holds
  /// Ia (catalogue) known to the controller: tau adds diag(Ia) ddq_r.
  bool controller_knows_reflected_inertia = true;
  double gamma = 20.0;  ///< the "with estimator" value
  /// The plant's velocity filter (first-order low-pass on the encoder difference).
  /// 40 dB noise on positions makes the default 50 Hz velocity ~2 rad/s rms noisy,
  /// i.e. K_v s alone would be ~20 N·m of noise; E1 uses 5 Hz.
  double velocity_filter_cutoff_hz = 5.0;
  double estimator_filter_cutoff_hz = 3.0;  ///< SVF of the controller's estimator loop (W's ddq, tau)
};

/// One column pair of Table 3.1.
struct ThesisE1Column {
  Vec3 rte_percent = Vec3::Zero();        ///< ||q - q_d|| / ||q||, %
  Vec3 max_tau_Nm = Vec3::Zero();         ///< max |tau|
  Vec3 max_abs_error_rad = Vec3::Zero();  ///< max |q - q_d|
  long cycles = 0;
};

struct ThesisE1Result {
  ThesisE1Column without_estimator, with_estimator;                ///< ours
  ThesisE1Column thesis_without_estimator, thesis_with_estimator;  ///< Table 3.1
  /// with_estimator.rte_percent < without_estimator.rte_percent on all three joints.
  bool estimator_better_on_every_joint = false;
};

/// Table 3.1's published values.
[[nodiscard]] ThesisE1Column thesisTable31(bool with_estimator) noexcept;

/// One run with the given gamma (0: without the estimator). Deterministic.
[[nodiscard]] ThesisE1Column runThesisE1Trial(double gamma, const ThesisE1Options& options = {});

/// Both runs of Table 3.1.
[[nodiscard]] ThesisE1Result runThesisE1(const ThesisE1Options& options = {});

}  // namespace ulel::experiments
