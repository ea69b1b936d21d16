// Structural properties of the closed-form model that any correct Lagrangian
// model must have: M symmetric positive definite over the range of motion,
// C from Christoffel symbols (dM/dt - 2C skew-symmetric), the regressors
// consistent with M, C, G, D.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <iostream>

#include "model_test_states.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/model/dynamics.hpp"

namespace {
using ulel::Chi;
using ulel::Mat3;
using ulel::Vec3;
namespace model = ulel::model;

double minEigenvalue(const Mat3& M) { return Eigen::SelfAdjointEigenSolver<Mat3>(M).eigenvalues().minCoeff(); }

TEST(ModelProperties, InertiaMatrixIsSymmetricPositiveDefiniteOverRangeOfMotion) {
  const auto config = model::defaultDeviceConfig();
  const auto& geo = config.geometry;
  const auto& j = config.joints;
  double min_eig = 1e9;
  Vec3 argmin = Vec3::Zero();
  auto visit = [&](const Vec3& q) {
    const Mat3 M = model::inertiaMatrix(geo, config.chi, q);
    ASSERT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-15) << q.transpose();
    const double e = minEigenvalue(M);
    if (e < min_eig) {
      min_eig = e;
      argmin = q;
    }
  };
  // Grid over Table 2.2 (bounds included), 21 points per joint.
  constexpr int kN = 21;
  for (int a = 0; a < kN; ++a)
    for (int b = 0; b < kN; ++b)
      for (int c = 0; c < kN; ++c) {
        auto at = [](const model::JointSpec& s, int k) {
          return s.q_min_rad + (s.q_max_rad - s.q_min_rad) * k / (kN - 1);
        };
        visit(Vec3(at(j[0], a), at(j[1], b), at(j[2], c)));
      }
  ulel::test::StateSampler sampler(1);
  for (int k = 0; k < 5000; ++k) visit(sampler.insideRange(config));
  std::cout << "[ M over range ] smallest eigenvalue " << min_eig << " kg·m² at q = " << argmin.transpose() << "\n";
  // Model card: about 0.0025 kg·m² (the wrist, ZZ3 = 0.0026 minus coupling).
  EXPECT_GT(min_eig, 0.001);
  EXPECT_LT(min_eig, 0.01);
  // The bound is attained: M's smallest eigenvalue cannot exceed M33 = ZZ3.
  EXPECT_LE(min_eig, config.chi[10]);
}

TEST(ModelProperties, InertiaMatrixDoesNotDependOnShoulderAngle) {
  // q1 is cyclic (joint 1 axis fixed in the base): M depends on q2, q3 only.
  const auto config = model::defaultDeviceConfig();
  ulel::test::StateSampler sampler(2);
  for (int k = 0; k < 200; ++k) {
    Vec3 q = sampler.uniform3(-3.0, 3.0);
    const Mat3 M0 = model::inertiaMatrix(config.geometry, config.chi, q);
    q[0] = sampler.uniform(-3.0, 3.0);
    EXPECT_LT((model::inertiaMatrix(config.geometry, config.chi, q) - M0).cwiseAbs().maxCoeff(), 1e-14);
  }
}

/// dM/dt along dq: central differences of M(q + s dq) in s with Richardson
/// extrapolation (steps h and h/2), truncation error O(h^4).
Mat3 inertiaRate(const model::Geometry& geo, const Chi& chi, const Vec3& q, const Vec3& dq, double h) {
  auto central = [&](double step) -> Mat3 {
    return (model::inertiaMatrix(geo, chi, q + step * dq) - model::inertiaMatrix(geo, chi, q - step * dq)) /
           (2.0 * step);
  };
  return (4.0 * central(h / 2.0) - central(h)) / 3.0;
}

TEST(ModelProperties, InertiaRateMinusTwoCoriolisIsSkewSymmetric) {
  const auto config = model::defaultDeviceConfig();
  ulel::test::StateSampler sampler(3);
  double max_sym = 0.0, max_rate = 0.0;
  for (const auto& s : sampler.mixed(config, 1000)) {
    const Mat3 Mdot = inertiaRate(config.geometry, config.chi, s.q, s.dq, 2e-3);
    const Mat3 N = Mdot - 2.0 * model::coriolisMatrix(config.geometry, config.chi, s.q, s.dq);
    max_sym = std::max(max_sym, (N + N.transpose()).cwiseAbs().maxCoeff());
    max_rate = std::max(max_rate, Mdot.cwiseAbs().maxCoeff());
  }
  std::cout << "[ skew ] max |N + N^T| = " << max_sym << " (max |dM/dt| = " << max_rate << ")\n";
  EXPECT_GT(max_rate, 0.5);   // the test is not vacuous
  EXPECT_LT(max_sym, 3e-10);  // observed ~5e-11 (finite-difference error)
}

TEST(ModelProperties, CoriolisMatrixIsTheChristoffelForm) {
  // C_ij = sum_k c_ijk dq_k, c_ijk = (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) / 2,
  // with the partial derivatives by central differences.
  const auto config = model::defaultDeviceConfig();
  const auto& geo = config.geometry;
  ulel::test::StateSampler sampler(4);
  const double h = 1e-5;
  double max_err = 0.0;
  for (const auto& s : sampler.mixed(config, 300)) {
    std::array<Mat3, 3> dM;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = h * Vec3::Unit(k);
      dM[static_cast<size_t>(k)] =
          (model::inertiaMatrix(geo, config.chi, s.q + e) - model::inertiaMatrix(geo, config.chi, s.q - e)) / (2 * h);
    }
    Mat3 C_ref = Mat3::Zero();
    for (int i = 0; i < 3; ++i)
      for (int jj = 0; jj < 3; ++jj)
        for (int k = 0; k < 3; ++k) {
          const auto uk = static_cast<size_t>(k), uj = static_cast<size_t>(jj), ui = static_cast<size_t>(i);
          C_ref(i, jj) += 0.5 * (dM[uk](i, jj) + dM[uj](i, k) - dM[ui](jj, k)) * s.dq[k];
        }
    max_err = std::max(max_err, (model::coriolisMatrix(geo, config.chi, s.q, s.dq) - C_ref).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(max_err, 1e-8);
}

TEST(ModelProperties, SlotineLiRegressorReducesToRegressor) {
  const auto config = model::defaultDeviceConfig();
  ulel::test::StateSampler sampler(5);
  double max_err = 0.0;
  for (const auto& s : sampler.mixed(config, 1000)) {
    const ulel::Regressor W = model::regressor(config.geometry, s.q, s.dq, s.ddq);
    const ulel::Regressor Wr = model::slotineLiRegressor(config.geometry, s.q, s.dq, s.dq, s.ddq);
    max_err = std::max(max_err, (W - Wr).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(max_err, 1e-12);
}

TEST(ModelProperties, SlotineLiRegressorTimesChiIsItsDefinition) {
  // W_r chi = M ddq_r + C(q, dq) dq_r + G + D(dq), for chi_nom and for random chi
  // (the regressor does not depend on chi, so every column is exercised).
  const auto config = model::defaultDeviceConfig();
  const auto& geo = config.geometry;
  ulel::test::StateSampler sampler(6);
  double max_err = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const auto s = k % 2 ? sampler.anywhere() : sampler.inside(config);
    const Vec3 dq_r = sampler.uniform3(-4.0, 4.0), ddq_r = sampler.uniform3(-20.0, 20.0);
    Chi chi = config.chi;
    if (k % 3 == 0) {
      for (int i = 0; i < ulel::kParams; ++i) chi[i] = sampler.uniform(-1.0, 1.0);
    }
    const Vec3 lhs = model::slotineLiRegressor(geo, s.q, s.dq, dq_r, ddq_r) * chi;
    const Vec3 rhs = model::inertiaMatrix(geo, chi, s.q) * ddq_r + model::coriolisMatrix(geo, chi, s.q, s.dq) * dq_r +
                     model::gravityVector(geo, chi, s.q) + model::frictionVector(chi, s.dq);
    max_err = std::max(max_err, (lhs - rhs).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(max_err, 1e-10);
}

TEST(ModelProperties, MassAndBiasMatchesSeparateTerms) {
  const auto config = model::defaultDeviceConfig();
  const auto& geo = config.geometry;
  ulel::test::StateSampler sampler(7);
  for (const auto& s : sampler.mixed(config, 500)) {
    Mat3 M;
    Vec3 h;
    model::massAndBias(geo, config.chi, s.q, s.dq, M, h);
    EXPECT_LT((M - model::inertiaMatrix(geo, config.chi, s.q)).cwiseAbs().maxCoeff(), 1e-13);
    const Vec3 h_ref =
        model::coriolisMatrix(geo, config.chi, s.q, s.dq) * s.dq + model::gravityVector(geo, config.chi, s.q);
    EXPECT_LT((h - h_ref).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(ModelProperties, FrictionIsCoulombPlusViscousWithExactSign) {
  const Chi chi = model::nominalChi();
  const Vec3 D = model::frictionVector(chi, Vec3(0.5, -2.0, 0.0));
  EXPECT_DOUBLE_EQ(D[0], 3.1 + 7.94 * 0.5);
  EXPECT_DOUBLE_EQ(D[1], -1.81 - 4.12 * 2.0);
  EXPECT_DOUBLE_EQ(D[2], 0.0);  // sign(0) = 0: no Coulomb torque at rest
}

}  // namespace
