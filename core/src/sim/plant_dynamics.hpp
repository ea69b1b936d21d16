#pragma once
// Private to the plant: the closed-form M(q) and h(q, dq) = C dq + G of the
// model card evaluated from shared trigonometry. The generated model::massAndBias
// calls sin/cos fourteen times; here sin and cos of q1, q2, q3 are computed once
// (fdlibm-style kernels, < 1 ulp on the reduced range) and every other angle
// (q1+q2, 2 q3, q2 +- q3) follows from the addition formulas. Verified against
// model::massAndBias in tests/core/plant_dynamics_test.cpp. All RT-safe.
// The expressions below are core/src/model/generated_dynamics.cpp's, with the
// trigonometric calls replaced by the precomputed values.
#include <bit>
#include <cmath>
#include <cstdint>

#include "ulel/model/geometry.hpp"
#include "ulel/types.hpp"

namespace ulel::sim::detail {

/// sin and cos of x. fdlibm's __kernel_sin / __kernel_cos polynomials on
/// [-pi/4, pi/4] after a two-part Cody-Waite reduction by pi/2; falls back to
/// std::sin / std::cos for |x| >= 1e5 (or non-finite x).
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
  double cr;
  const double ar = std::abs(r);
  if (ar < 0.3) {
    cr = 1.0 - (0.5 * z - p);
  } else {
    // qx = |r|/4 truncated to its high 32 bits (0.28125 above 0.78125) so 1 - qx is exact.
    double qx = 0.28125;
    if (ar <= 0.78125) {
      const std::uint64_t bits = std::bit_cast<std::uint64_t>(ar) - 0x0020000000000000ULL;
      qx = std::bit_cast<double>(bits & 0xFFFFFFFF00000000ULL);
    }
    cr = (1.0 - qx) - ((0.5 * z - qx) - p);
  }
  switch (n & 3) {
    case 0:
      s = sr;
      c = cr;
      break;
    case 1:
      s = cr;
      c = -sr;
      break;
    case 2:
      s = -sr;
      c = -cr;
      break;
    default:
      s = -cr;
      c = sr;
      break;
  }
}

/// tanh(x) = (1 - e^{-2|x|}) / (1 + e^{-2|x|}) with the sign of x; exactly +-1 for
/// |x| > 19.1, where tanh rounds to 1 in double. Absolute error < 3e-16 (the
/// relative error near 0 is larger than libm's, irrelevant for friction).
inline double tanhFriction(double x) noexcept {
  const double ax = std::abs(x);
  if (ax > 19.1) return std::copysign(1.0, x);
  const double e = std::exp(-2.0 * ax);
  return std::copysign((1.0 - e) / (1.0 + e), x);
}

/// The trigonometric values the closed form needs.
struct Trig {
  double s1, c1, s2, c2, s3, c3;
  double s12, c12;    ///< q1 + q2
  double s2q3, c2q3;  ///< 2 q3
  double s2p3, c2p3;  ///< q2 + q3
  double s2m3, c2m3;  ///< q2 - q3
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
  T.s2p3 = T.s2 * T.c3 + T.c2 * T.s3;
  T.c2p3 = T.c2 * T.c3 - T.s2 * T.s3;
  T.s2m3 = T.s2 * T.c3 - T.c2 * T.s3;
  T.c2m3 = T.c2 * T.c3 + T.s2 * T.s3;
  return T;
}

/// M(q) and h = C(q, dq) dq + G(q) (no friction) from precomputed trigonometry.
inline void massAndBias(const model::Geometry& geo, const Chi& chi, const Trig& T, const Vec3& dq, Mat3& M,
                        Vec3& h) noexcept {
  // clang-format off

  const double dq1 = dq[0], dq2 = dq[1], dq3 = dq[2];
  const double l1 = geo.l1_m, l2 = geo.l2_m, r3 = geo.r3_m, g = geo.gravity_mps2;
  [[maybe_unused]] const double ZZ1R = chi[0];
  [[maybe_unused]] const double MX1R = chi[1];
  [[maybe_unused]] const double MY1 = chi[2];
  [[maybe_unused]] const double ZZ2R = chi[3];
  [[maybe_unused]] const double MX2R = chi[4];
  [[maybe_unused]] const double MY2R = chi[5];
  [[maybe_unused]] const double XX3R = chi[6];
  [[maybe_unused]] const double XY3 = chi[7];
  [[maybe_unused]] const double XZ3 = chi[8];
  [[maybe_unused]] const double YZ3 = chi[9];
  [[maybe_unused]] const double ZZ3 = chi[10];
  [[maybe_unused]] const double MX3 = chi[11];
  [[maybe_unused]] const double MY3 = chi[12];
  const double x0 = T.s2;
  const double x1 = l1*x0;
  const double x2 = MY2R*x1;
  const double x3 = T.s3;
  const double x4 = MY3*x3;
  const double x5 = T.c2;
  const double x6 = l1*x5;
  const double x7 = 2*l2 + 2*x6;
  const double x8 = MX2R*x6;
  const double x9 = T.c3;
  const double x10 = MX3*x9;
  const double x12 = T.s2q3;
  const double x13 = T.c2q3;
  const double x14 = -1.0/2.0*XX3R*(x13 - 1) + XY3*x12 + ZZ2R;
  const double x15 = 2*l2;
  const double x16 = x15 + x6;
  const double x17 = XZ3*x3;
  const double x18 = YZ3*x9;
  const double x19 = -r3 + x1;
  const double x20 = MX3*x3;
  const double x21 = MY3*x9;
  const double x23 = T.s12;
  const double x24 = T.c12;
  const double x25 = MX2R*x23 + MY2R*x24 + x10*x23 - x23*x4;
  const double x26 = 2*l1*(MX2R*x0 + MY2R*x5 + x0*x10 - x0*x4);
  const double x27 = dq2*x26;
  const double x28 = XX3R*x12;
  const double x29 = 2*XY3*x13;
  const double x30 = -x28 - x29;
  const double x31 = x20*x7 + x21*x7 + x30;
  const double x32 = (1.0/2.0)*dq1;
  const double x34 = MX3*l1;
  const double x35 = MY3*l1;
  const double x37 = x15*x20;
  const double x38 = x15*x21;
  const double x39 = x30 + x37 + x38;
  const double x40 = x34*T.s2p3 - x34*T.s2m3 + x35*T.c2p3 + x35*T.c2m3 + x39;
  const double x41 = (1.0/2.0)*dq2;
  const double x42 = XZ3*x9;
  const double x43 = YZ3*x3;
  const double x44 = 2*dq3;
  const double x45 = (1.0/2.0)*dq3;
  const double x46 = 2*dq1;
  const double x47 = x1*x46;
  const double x48 = x46*x6;
  const double x49 = r3*x44;
  const double x50 = -dq1*x28 - dq1*x29 + dq1*x37 + dq1*x38 - dq2*x28 - dq2*x29 + dq2*x37 + dq2*x38;
  M(0, 0) = ZZ1R + x10*x7 + x14 - 2*x2 - x4*x7 + 2*x8;
  M(0, 1) = x10*x16 + x14 - x16*x4 - x2 + x8;
  M(0, 2) = -x17 - x18 - x19*x20 - x19*x21;
  M(1, 1) = x10*x15 + x14 - x15*x4;
  M(1, 2) = r3*x20 + r3*x21 - x17 - x18;
  M(2, 2) = ZZ3;
  h(0) = g*(MX1R*T.s1 + MY1*T.c1 + x25) - x32*(dq3*x31 + x27) - x41*(dq1*x26 + dq3*x40 + x27) - x45*(dq1*x31 + dq2*x40 + x44*(x10*x19 - x19*x4 + x42 - x43));
  h(1) = -dq3*x39*x41 + g*x25 + x32*(MX2R*x47 + MY2R*x48 + dq3*x28 + dq3*x29 - dq3*x37 - dq3*x38 + x10*x47 - x4*x47) - x45*(-x10*x49 + x4*x49 + x42*x44 - x43*x44 + x50);
  h(2) = g*x24*(x20 + x21) + x32*(x20*x48 + x21*x48 + x50) + x41*x50;
  M(1, 0) = M(0, 1); M(2, 0) = M(0, 2); M(2, 1) = M(1, 2);
  // clang-format on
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
