#pragma once
// Experiment E2: thesis Table 4.1, the AITSMC of ch. 4 on the simulated ULEL.
// Protocol of §4.5 as published (model card erratum 7: the elbow reference dips to
// 6 deg, below the 10 deg limit switch, and q(0) != q_d(0); this is a reproduction,
// never a clinical protocol): q_d from eq. 4.29, q(0) = [0, pi/2, 0], dq(0) = 0,
// 1 ms lockstep, 60 s, RTE and MCV (Table 4.1 definitions) over 10 s <= t <= 50 s,
// for no subject, subject A and subject B.
//
// Plant (sim::PlantConfig defaults, which model the real robot of §4.5): reflected
// motor inertia included, smooth Coulomb + viscous friction, actuator saturation at
// the peak torques, 0.5 ms current-loop lag, one-period command delay, encoder
// quantization (16384 counts/rev on the motor side), 50 Hz velocity filter, no
// added white noise (the thesis's robot had encoders, not 40 dB noise). The
// controller's nominal model is chi_nom without Ia (device default) with the
// thesis gains.
#include <array>

#include "ulel/control/aitsmc.hpp"
#include "ulel/sim/closed_loop.hpp"
#include "ulel/sim/plant.hpp"
#include "ulel/types.hpp"

namespace ulel::experiments {

enum class E2Subject { None, A, B };

struct ThesisE2Options {
  control::AitsmcGains gains{};  ///< §4.5.1 with errata
  sim::PlantConfig plant{};      ///< plant options; `arm` is set per subject
  bool nominal_model_includes_reflected_inertia = false;
  double duration_s = 60.0;
  double metrics_from_s = 10.0;
  double metrics_to_s = 50.0;
  /// Optional per-cycle observer of the run (plots); see sim::ClosedLoopOptions::on_cycle.
  decltype(sim::ClosedLoopOptions::on_cycle) on_cycle;
};

/// One row group of Table 4.1: ours beside the thesis's.
struct ThesisE2Row {
  E2Subject subject = E2Subject::None;
  const char* label = "";
  Vec3 rte_percent = Vec3::Zero();
  Vec3 mcv_Nm = Vec3::Zero();
  Vec3 max_abs_error_rad = Vec3::Zero();  ///< over the metrics window
  control::AitsmcVec a_hat_final = control::AitsmcVec::Zero();
  Vec3 thesis_rte_percent = Vec3::Zero();  ///< Table 4.1
  Vec3 thesis_mcv_Nm = Vec3::Zero();       ///< Table 4.1
  long cycles = 0;
};

struct ThesisE2Result {
  std::array<ThesisE2Row, 3> rows{};      ///< none, A, B
  Vec3 nominal_torque_Nm = Vec3::Zero();  ///< Table 2.1, the MCV acceptance bound
};

/// Table 4.1's published values for a subject.
[[nodiscard]] ThesisE2Row thesisTable41(E2Subject subject) noexcept;

/// Runs one trial. Deterministic (plant seed). Throws std::invalid_argument for bad gains/options.
[[nodiscard]] ThesisE2Row runThesisE2Trial(E2Subject subject, const ThesisE2Options& options = {});

/// Runs the three trials of Table 4.1.
[[nodiscard]] ThesisE2Result runThesisE2(const ThesisE2Options& options = {});

}  // namespace ulel::experiments
