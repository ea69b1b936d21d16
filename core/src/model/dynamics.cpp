#include "ulel/model/dynamics.hpp"

#include "model/generated_dynamics.hpp"

namespace ulel::model {
namespace {
inline double signum(double x) noexcept { return static_cast<double>((x > 0.0) - (x < 0.0)); }
}  // namespace

Mat3 inertiaMatrix(const Geometry& geo, const Chi& chi, const Vec3& q) noexcept {
  Mat3 M;
  generated::massMatrix(geo, chi, q, M);
  return M;
}

Mat3 coriolisMatrix(const Geometry& geo, const Chi& chi, const Vec3& q, const Vec3& dq) noexcept {
  Mat3 C;
  generated::coriolisMatrix(geo, chi, q, dq, C);
  return C;
}

Vec3 gravityVector(const Geometry& geo, const Chi& chi, const Vec3& q) noexcept {
  Vec3 G;
  generated::gravityVector(geo, chi, q, G);
  return G;
}

Vec3 frictionVector(const Chi& chi, const Vec3& dq) noexcept {
  Vec3 D;
  for (int i = 0; i < kJoints; ++i) D[i] = chi[13 + i] * signum(dq[i]) + chi[16 + i] * dq[i];
  return D;
}

void massAndBias(const Geometry& geo, const Chi& chi, const Vec3& q, const Vec3& dq, Mat3& M, Vec3& h) noexcept {
  generated::massAndBias(geo, chi, q, dq, M, h);
}

Regressor regressor(const Geometry& geo, const Vec3& q, const Vec3& dq, const Vec3& ddq) noexcept {
  Regressor W = Regressor::Zero();
  generated::regressor(geo, q, dq, ddq, W);
  return W;
}

Regressor slotineLiRegressor(const Geometry& geo, const Vec3& q, const Vec3& dq, const Vec3& dq_r,
                             const Vec3& ddq_r) noexcept {
  Regressor W = Regressor::Zero();
  generated::slotineLiRegressor(geo, q, dq, dq_r, ddq_r, W);
  return W;
}

Vec3 inverseDynamics(const Geometry& geo, const Chi& chi, const Vec3& q, const Vec3& dq, const Vec3& ddq) noexcept {
  Mat3 M;
  Vec3 h;
  generated::massAndBias(geo, chi, q, dq, M, h);
  return M * ddq + h + frictionVector(chi, dq);
}

Vec3 solveSpd3(const Mat3& A, const Vec3& b) noexcept {
  // A = L D L^T with unit lower-triangular L, unrolled for 3x3.
  const double d0 = A(0, 0);
  const double l10 = A(1, 0) / d0;
  const double l20 = A(2, 0) / d0;
  const double d1 = A(1, 1) - l10 * l10 * d0;
  const double l21 = (A(2, 1) - l20 * l10 * d0) / d1;
  const double d2 = A(2, 2) - l20 * l20 * d0 - l21 * l21 * d1;
  // Forward substitution L y = b, diagonal D z = y, back substitution L^T x = z.
  const double y0 = b[0];
  const double y1 = b[1] - l10 * y0;
  const double y2 = b[2] - l20 * y0 - l21 * y1;
  const double x2 = y2 / d2;
  const double x1 = y1 / d1 - l21 * x2;
  const double x0 = y0 / d0 - l10 * x1 - l20 * x2;
  return {x0, x1, x2};
}

Vec3 forwardDynamics(const Geometry& geo, const Chi& chi, const Vec3& Ia, const Vec3& q, const Vec3& dq,
                     const Vec3& tau) noexcept {
  Mat3 M;
  Vec3 h;
  generated::massAndBias(geo, chi, q, dq, M, h);
  M.diagonal() += Ia;
  return solveSpd3(M, tau - h - frictionVector(chi, dq));
}

}  // namespace ulel::model
