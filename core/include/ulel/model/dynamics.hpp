#pragma once
// Closed-form rigid-body dynamics of the ULEL (model card; thesis eq. 2.21):
//   tau = M(q) ddq + C(q, dq) dq + G(q) + D(dq),   D(dq) = Fc sign(dq) + Fv dq.
// Free functions on fixed-size Eigen types: no heap, no exceptions. All RT-safe.
// Reflected motor inertia Ia is not part of chi; callers that model it add
// diag(Ia) to M (see addReflectedInertia).
#include "ulel/model/geometry.hpp"
#include "ulel/types.hpp"

namespace ulel::model {

/// M(q), symmetric positive definite over the range of motion. RT-safe.
[[nodiscard]] Mat3 inertiaMatrix(const Geometry& geo, const Chi& chi, const Vec3& q) noexcept;
/// C(q, dq) from Christoffel symbols: dM/dt - 2C is skew-symmetric. RT-safe.
[[nodiscard]] Mat3 coriolisMatrix(const Geometry& geo, const Chi& chi, const Vec3& q, const Vec3& dq) noexcept;
/// G(q), gravity along +x0. RT-safe.
[[nodiscard]] Vec3 gravityVector(const Geometry& geo, const Chi& chi, const Vec3& q) noexcept;
/// D(dq) = Fc sign(dq) + Fv dq with exact sign (sign(0) = 0). RT-safe.
[[nodiscard]] Vec3 frictionVector(const Chi& chi, const Vec3& dq) noexcept;
/// M(q) and h(q, dq) = C(q, dq) dq + G(q) in one pass (shared trigonometry). RT-safe.
void massAndBias(const Geometry& geo, const Chi& chi, const Vec3& q, const Vec3& dq, Mat3& M, Vec3& h) noexcept;

/// Base regressor W(q, dq, ddq) in R^{3x19}: tau = W chi (eq. 3.1). RT-safe.
[[nodiscard]] Regressor regressor(const Geometry& geo, const Vec3& q, const Vec3& dq, const Vec3& ddq) noexcept;
/// Slotine-Li regressor: W_r chi = M ddq_r + C(q, dq) dq_r + G + D(dq) (eq. 3.10). RT-safe.
[[nodiscard]] Regressor slotineLiRegressor(const Geometry& geo, const Vec3& q, const Vec3& dq, const Vec3& dq_r,
                                           const Vec3& ddq_r) noexcept;

/// tau = M ddq + C dq + G + D, evaluated from M, C, G, D (not via W). RT-safe.
[[nodiscard]] Vec3 inverseDynamics(const Geometry& geo, const Chi& chi, const Vec3& q, const Vec3& dq,
                                   const Vec3& ddq) noexcept;

/// M + diag(Ia). RT-safe.
[[nodiscard]] inline Mat3 addReflectedInertia(const Mat3& M, const Vec3& Ia) noexcept {
  Mat3 out = M;
  out.diagonal() += Ia;
  return out;
}

/// Forward dynamics ddq = (M + diag(Ia))^{-1} (tau - C dq - G - D(dq)) by a 3x3
/// LDL^T. Uses exact-sign friction from chi. RT-safe.
[[nodiscard]] Vec3 forwardDynamics(const Geometry& geo, const Chi& chi, const Vec3& Ia, const Vec3& q, const Vec3& dq,
                                   const Vec3& tau) noexcept;

/// Solves A x = b for a symmetric positive definite 3x3 A by an unrolled LDL^T.
/// RT-safe.
[[nodiscard]] Vec3 solveSpd3(const Mat3& A, const Vec3& b) noexcept;

}  // namespace ulel::model
