#pragma once
// Geometric model (thesis eq. 2.1-2.2, modified DH of Khalil) and the hand-point
// Jacobian. Lengths in m, angles in rad. All functions RT-safe.
#include <Eigen/Geometry>

#include "ulel/model/geometry.hpp"
#include "ulel/types.hpp"

namespace ulel::model {

using Transform = Eigen::Matrix<double, 4, 4>;

/// ^{i-1}T_i = Rot(x, alpha_i) Trans(x, d_i) Rot(z, theta_i) Trans(z, r_i). RT-safe.
[[nodiscard]] Transform dhTransform(double alpha_rad, double d_m, double theta_rad, double r_m) noexcept;
/// ^0T_i for i = 1, 2, 3 (index 0 -> frame 1). RT-safe.
[[nodiscard]] Transform frameTransform(const Geometry& geo, const Vec3& q, int frame) noexcept;
/// Hand point P = [l3, 0, l4] (frame 3) in frame 0 (eq. 2.2). RT-safe.
[[nodiscard]] Vec3 handPosition(const Geometry& geo, const Vec3& q) noexcept;
/// d(handPosition)/dq, 3x3 (linear part of eq. 2.8). RT-safe.
[[nodiscard]] Mat3 handJacobian(const Geometry& geo, const Vec3& q) noexcept;

}  // namespace ulel::model
