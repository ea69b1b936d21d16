#pragma once
// Private to the plant: the closed-form M(q) and h(q, dq) = C dq + G of the
// model card in coefficient form (plant_dynamics_generated.hpp: the chi x
// geometry products are computed once per parameter set), evaluated from shared
// trigonometry. The generated model::massAndBias calls sin/cos fourteen times;
// here sin and cos of q1, q2, q3 are computed once (fdlibm kernels, < 1 ulp on
// the reduced range) and q1+q2, 2 q3 follow from the addition formulas.
// Verified against model::massAndBias in tests/core/plant_dynamics_test.cpp.
// All RT-safe.
#include <bit>
#include <cmath>
#include <cstdint>

#include "plant_dynamics_generated.hpp"
#include "ulel/model/geometry.hpp"
#include "ulel/types.hpp"

namespace ulel::sim::detail {

/// sin and cos of x within 2 ulp. fdlibm's __kernel_sin / __kernel_cos
/// polynomials on [-pi/4, pi/4] after a two-part Cody-Waite reduction by pi/2;
/// falls back to std::sin / std::cos for |x| >= 1e5 (or non-finite x).
inline void sinCos(double x, double& s, double& c) noexcept {
  if (!(std::abs(x) < 1e5)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;  // first 33 bits of pi/2
  constexpr double kPio2Lo = 6.07710050650619224932e-11;  // pi/2 - kPio2Hi
  const double t = x * kTwoOverPi;
  const int n = static_cast<int>(t >= 0.0 ? t + 0.5 : t - 0.5);
  const double fn = static_cast<double>(n);
  const double r = (x - fn * kPio2Hi) - fn * kPio2Lo;
  const double z = r * r;
  // __kernel_sin (y = 0).
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03, S3 = -1.98412698298579493134e-04,
                   S4 = 2.75573137070700676789e-06, S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  const double sr = r + z * r * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
  // __kernel_cos (y = 0).
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03, C3 = 2.48015872894767294178e-05,
                   C4 = -2.75573143513906633035e-07, C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double p = z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  // fdlibm keeps 1 - 0.5 z exact for |r| > 0.3 by splitting off |r|/4; without
  // that refinement the error stays below 2 ulp, and the branch is gone.
  const double cr = 1.0 - (0.5 * z - p);
  // Quadrant n mod 4: (sin, cos) = (sr, cr), (cr, -sr), (-sr, -cr), (-cr, sr).
  const bool odd = (n & 1) != 0;
  const double a = odd ? cr : sr;
  const double b = odd ? sr : cr;
  s = (n & 2) != 0 ? -a : a;
  c = ((n + 1) & 2) != 0 ? -b : b;
}

/// e^y for -700 <= y <= 0, inline (libm's exp costs a call and saves/restores the
/// rounding mode): y = k ln2 + r with fdlibm's two-part ln2, |r| <= ln2/2, e^r by
/// its Taylor polynomial to degree 13 (truncation < 5e-18, Estrin evaluation),
/// times 2^k. < 3 ulp.
inline double expNonPositive(double y) noexcept {
  constexpr double kLog2e = 1.44269504088896338700e+00;
  constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
  const int k = static_cast<int>(y * kLog2e - 0.5);  // nearest integer for y <= 0
  const double fk = static_cast<double>(k);
  const double r = (y - fk * kLn2Hi) - fk * kLn2Lo;
  // Estrin's scheme (dependency depth 5 instead of Horner's 13).
  const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const double q0 = 1.0 + r, q1 = 0.5 + r * (1.0 / 6.0), q2 = 1.0 / 24.0 + r * (1.0 / 120.0),
               q3 = 1.0 / 720.0 + r * (1.0 / 5040.0), q4 = 1.0 / 40320.0 + r * (1.0 / 362880.0),
               q5 = 1.0 / 3628800.0 + r * (1.0 / 39916800.0), q6 = 1.0 / 479001600.0 + r * (1.0 / 6227020800.0);
  const double p = (q0 + q1 * r2) + (q2 + q3 * r2) * r4 + ((q4 + q5 * r2) + q6 * r4) * r8;
  const auto bits = static_cast<std::uint64_t>(k + 1023) << 52;
  return p * std::bit_cast<double>(bits);
}

/// tanh(x) = (1 - e^{-2|x|}) / (1 + e^{-2|x|}) with the sign of x; exactly +-1 for
/// |x| > 19.1, where tanh rounds to 1 in double. Absolute error < 4e-16 (the
/// relative error near 0 is larger than libm's, irrelevant for friction).
inline double tanhFriction(double x) noexcept {
  const double ax = std::abs(x);
  if (ax > 19.1) return std::copysign(1.0, x);
  const double e = expNonPositive(-2.0 * ax);
  return std::copysign((1.0 - e) / (1.0 + e), x);
}

/// The trigonometric values the closed form needs.
struct Trig {
  double s1, c1, s2, c2, s3, c3;
  double s12, c12;    ///< q1 + q2
  double s2q3, c2q3;  ///< 2 q3
};

inline Trig trig(const Vec3& q) noexcept {
  Trig T;
  sinCos(q[0], T.s1, T.c1);
  sinCos(q[1], T.s2, T.c2);
  sinCos(q[2], T.s3, T.c3);
  T.s12 = T.s1 * T.c2 + T.c1 * T.s2;
  T.c12 = T.c1 * T.c2 - T.s1 * T.s2;
  T.s2q3 = 2.0 * T.s3 * T.c3;
  T.c2q3 = T.c3 * T.c3 - T.s3 * T.s3;
  return T;
}

/// M(q) and h = C(q, dq) dq + G(q) (no friction) from the coefficients K of a
/// parameter set (plantCoefficients) and the trigonometric values. RT-safe.
inline void massAndBias(const double* K, const Trig& T, const Vec3& dq, Mat3& M, Vec3& h) noexcept {
  plantMassAndBias(K, T.s1, T.c1, T.s2, T.c2, T.s3, T.c3, T.s12, T.c12, T.s2q3, T.c2q3, dq, M, h);
}

/// Solves A x = b for a symmetric positive definite 3x3 A: the unrolled LDL^T of
/// model::solveSpd3, with one reciprocal per pivot (3 divisions instead of 6).
inline Vec3 solveSpd3(const Mat3& A, const Vec3& b) noexcept {
  const double i0 = 1.0 / A(0, 0);
  const double l10 = A(1, 0) * i0;
  const double l20 = A(2, 0) * i0;
  const double d1 = A(1, 1) - l10 * A(1, 0);
  const double i1 = 1.0 / d1;
  const double l21 = (A(2, 1) - l20 * A(1, 0)) * i1;
  const double d2 = A(2, 2) - l20 * A(2, 0) - l21 * l21 * d1;
  const double y0 = b[0];
  const double y1 = b[1] - l10 * y0;
  const double y2 = b[2] - l20 * y0 - l21 * y1;
  const double x2 = y2 / d2;
  const double x1 = y1 * i1 - l21 * x2;
  const double x0 = y0 * i0 - l10 * x1 - l20 * x2;
  return {x0, x1, x2};
}

/// Gravitational potential with G = dV/dq (gravity along +x0), J.
inline double potentialEnergy(const model::Geometry& geo, const Chi& chi, const Trig& T) noexcept {
  return -geo.gravity_mps2 *
         (chi[1] * T.c1 - chi[2] * T.s1 + (chi[4] + chi[11] * T.c3 - chi[12] * T.s3) * T.c12 - chi[5] * T.s12);
}

}  // namespace ulel::sim::detail
