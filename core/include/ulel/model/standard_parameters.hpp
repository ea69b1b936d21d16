#pragma once
// Standard inertial parameters per link and their grouping into the 19 base
// parameters chi (thesis eq. 2.24 / model card "Base parameters").
#include <array>

#include "ulel/model/geometry.hpp"
#include "ulel/types.hpp"

namespace ulel::model {

/// Khalil's standard parameters of one link, expressed in the link's own frame
/// at its origin (not at the centre of mass): inertia tensor entries in kg·m²,
/// first moments MX = m·x_c etc. in kg·m, mass in kg.
struct LinkInertia {
  double XX = 0, XY = 0, XZ = 0, YY = 0, YZ = 0, ZZ = 0;
  double MX = 0, MY = 0, MZ = 0;
  double M = 0;

  /// A rigid body of mass m with centre of mass c (frame coordinates, m) and
  /// inertia I_c about its centre of mass (frame axes), shifted to the origin.
  static LinkInertia fromCentroidal(double mass_kg, const Vec3& com_m, const Mat3& inertia_com_kgm2) noexcept;
  /// Element-wise sum (two bodies rigidly attached to the same link).
  LinkInertia& operator+=(const LinkInertia& other) noexcept;
};

/// Friction of the three joints: D(dq) = Fc sign(dq) + Fv dq.
struct JointFriction {
  Vec3 coulomb_Nm = Vec3::Zero();
  Vec3 viscous_Nmsprad = Vec3::Zero();
};

/// Groups standard parameters into chi (eq. 2.24). RT-safe.
[[nodiscard]] Chi groupBaseParameters(const Geometry& geo, const std::array<LinkInertia, kJoints>& links,
                                      const JointFriction& friction) noexcept;

}  // namespace ulel::model
