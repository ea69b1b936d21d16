#pragma once
// A human arm strapped to the exoskeleton: upper arm on link 1, forearm on link 2,
// hand on link 3. Segment inertias from de Leva (1996), male, scaled by height and
// body mass (../shared/reference/experiments.md). Passive joint stiffness and
// damping of a relaxed arm, and an optional velocity-dependent stretch reflex.
#include <array>
#include <optional>
#include <string>

#include "ulel/model/geometry.hpp"
#include "ulel/model/standard_parameters.hpp"
#include "ulel/types.hpp"

namespace ulel::sim {

struct SegmentParameters {
  double mass_kg = 0.0;
  double length_m = 0.0;
  double com_from_proximal_m = 0.0;
  double gyration_sagittal_m = 0.0;    ///< radius of gyration about the flexion axis
  double gyration_transverse_m = 0.0;  ///< radius of gyration about the long axis
};

struct HumanArmConfig {
  double height_m = 0.0;
  double body_mass_kg = 0.0;
  std::array<SegmentParameters, kJoints> segments{};  ///< upper arm, forearm, hand
  // Relaxed passive visco-elasticity per joint: tau = -K (q - q_neutral) - B dq.
  Vec3 stiffness_Nmprad = Vec3::Zero();
  Vec3 damping_Nmsprad = Vec3::Zero();
  Vec3 neutral_rad = Vec3::Zero();
  // Optional spastic stretch reflex: tau = -gain (|dq| - threshold) sign(dq) when |dq| > threshold.
  Vec3 reflex_gain_Nmsprad = Vec3::Zero();
  Vec3 reflex_threshold_radps = Vec3::Constant(0.3);

  /// de Leva scaling for a given height (m) and body mass (kg), with documented
  /// passive defaults (elbow ~1 N·m/rad about 107 deg, wrist ~1 N·m/rad, damping
  /// 0.05 s x stiffness).
  static HumanArmConfig fromAnthropometry(double height_m, double body_mass_kg);
  static HumanArmConfig subjectA() { return fromAnthropometry(1.71, 74.0); }  ///< thesis subject A
  static HumanArmConfig subjectB() { return fromAnthropometry(1.69, 70.0); }  ///< thesis subject B
};

/// Parses "none", "A", "B" or "H,M" (height m, mass kg). nullopt for "none";
/// throws std::invalid_argument with a clear message for anything else.
[[nodiscard]] std::optional<HumanArmConfig> parseSubject(const std::string& text);

/// The arm's rigid-body contribution to the base parameters (friction entries 0).
[[nodiscard]] Chi armBaseParameters(const model::Geometry& geo, const HumanArmConfig& arm) noexcept;

}  // namespace ulel::sim
