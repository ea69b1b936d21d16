#include "ulel/model/kinematics.hpp"

#include <cmath>
#include <numbers>

namespace ulel::model {

Transform dhTransform(double alpha_rad, double d_m, double theta_rad, double r_m) noexcept {
  const double ca = std::cos(alpha_rad), sa = std::sin(alpha_rad);
  const double ct = std::cos(theta_rad), st = std::sin(theta_rad);
  Transform T;
  T << ct, -st, 0.0, d_m,                //
      ca * st, ca * ct, -sa, -r_m * sa,  //
      sa * st, sa * ct, ca, r_m * ca,    //
      0.0, 0.0, 0.0, 1.0;
  return T;
}

Transform frameTransform(const Geometry& geo, const Vec3& q, int frame) noexcept {
  Transform T = dhTransform(0.0, 0.0, q[0], 0.0);
  if (frame >= 2) T = T * dhTransform(0.0, geo.l1_m, q[1], 0.0);
  if (frame >= 3) T = T * dhTransform(-std::numbers::pi / 2.0, geo.l2_m, q[2], geo.r3_m);
  return T;
}

Vec3 handPosition(const Geometry& geo, const Vec3& q) noexcept {
  const Transform T = frameTransform(geo, q, 3);
  const Eigen::Vector4d p(geo.l3_m, 0.0, geo.l4_m, 1.0);
  return (T * p).head<3>();
}

Mat3 handJacobian(const Geometry& geo, const Vec3& q) noexcept {
  // Revolute joints: column i = z_i x (p - o_i), all in frame 0.
  const Vec3 p = handPosition(geo, q);
  Mat3 J;
  for (int i = 0; i < kJoints; ++i) {
    const Transform T = frameTransform(geo, q, i + 1);
    const Vec3 z = T.block<3, 1>(0, 2);
    const Vec3 o = T.block<3, 1>(0, 3);
    J.col(i) = z.cross(p - o);
  }
  return J;
}

}  // namespace ulel::model
