#pragma once
// Fixed-size linear-algebra types shared by every module. All quantities are SI
// (rad, rad/s, rad/s^2, N·m, s, m, kg) unless a name says otherwise.
#include <Eigen/Core>

namespace ulel {

inline constexpr int kJoints = 3;   ///< shoulder, elbow, wrist flexion/extension
inline constexpr int kParams = 19;  ///< base parameters chi (eq. 2.24)

using Vec3 = Eigen::Matrix<double, kJoints, 1>;
using Mat3 = Eigen::Matrix<double, kJoints, kJoints>;
using Chi = Eigen::Matrix<double, kParams, 1>;
using Regressor = Eigen::Matrix<double, kJoints, kParams>;
using ChiMatrix = Eigen::Matrix<double, kParams, kParams>;

}  // namespace ulel
