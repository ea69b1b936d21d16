#pragma once
// A human arm strapped to the exoskeleton: upper arm on link 1, forearm on link 2,
// hand on link 3. Segment inertias from de Leva (1996), male, scaled by height and
// body mass (shared/reference/experiments.md). Passive joint stiffness and
// damping of a relaxed arm, and an optional velocity-dependent stretch reflex.
//
// Placement (what armBaseParameters assumes): the human joints coincide with the
// exoskeleton's. Each segment's long axis is its link's x axis and its centre of
// mass lies on it: upper arm at [c_ua, 0, 0] in frame 1 (from the shoulder),
// forearm at [c_fa, 0, 0] in frame 2 (from the elbow), hand at [c_h, 0, 0] in
// frame 3 (from the frame-3 origin, i.e. the wrist shifted by r3 along the wrist
// axis, like the device's hand point P). The centroidal inertia is diagonal in
// the link frame: about x (long axis) m r_long^2, about y m r_trans^2, about z
// (the joint's flexion axis) m r_sag^2. The human segment lengths only set the
// COM positions and radii of gyration: the forearm hangs from the device elbow
// (l1), the hand from the device wrist (l2).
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
  double gyration_sagittal_m = 0.0;      ///< radius of gyration about the flexion axis (link z)
  double gyration_transverse_m = 0.0;    ///< about the second transverse axis (link y; de Leva "transverse")
  double gyration_longitudinal_m = 0.0;  ///< about the segment's long axis (link x; de Leva "longitudinal")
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

  /// de Leva scaling for a given height (m) and body mass (kg): segment lengths
  /// scale with height from de Leva's means (0.2817 / 0.2689 / 0.0862 m at 1.741 m),
  /// masses are fractions of body mass (0.0271 / 0.0162 / 0.0061), COM and radii
  /// of gyration fractions of the segment length (longitudinal radii 0.158 /
  /// 0.121 / 0.401). Passive defaults (relaxed arm):
  ///   shoulder K = 1.0 N·m/rad about 0 rad (arm hanging: where a relaxed shoulder
  ///            rests; an assumption, no figure in the sources),
  ///   elbow    K = 1.0 N·m/rad about 107 deg of flexion (Wiegner & Watts 1986),
  ///   wrist    K = 1.0 N·m/rad about 0 rad,
  ///   damping  B = 0.05 s x K on each joint; no reflex (gain 0).
  /// Throws std::invalid_argument for a height outside [1.0, 2.5] m or a mass
  /// outside [20, 250] kg (or non-finite).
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
