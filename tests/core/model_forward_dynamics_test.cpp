// forwardDynamics inverts inverseDynamics; solveSpd3 agrees with Eigen's LDLT;
// the RT functions do not touch Eigen's heap.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "model_test_states.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/model/dynamics.hpp"
#include "ulel/model/kinematics.hpp"

namespace {
using ulel::Mat3;
using ulel::Vec3;
namespace model = ulel::model;

TEST(ModelForwardDynamics, InvertsInverseDynamicsWithoutReflectedInertia) {
  const auto config = model::defaultDeviceConfig();
  ulel::test::StateSampler sampler(11);
  double max_err = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const auto s = sampler.inside(config);  // M alone is SPD over the range of motion
    const Vec3 tau = model::inverseDynamics(config.geometry, config.chi, s.q, s.dq, s.ddq);
    const Vec3 ddq = model::forwardDynamics(config.geometry, config.chi, Vec3::Zero(), s.q, s.dq, tau);
    max_err = std::max(max_err, (ddq - s.ddq).cwiseAbs().maxCoeff());
  }
  // cond(M) is about 1e3 over the range: 1e-9 rad/s² on |ddq| <= 20 is ample margin.
  EXPECT_LT(max_err, 1e-9);
}

TEST(ModelForwardDynamics, InvertsInverseDynamicsWithReflectedInertia) {
  const auto config = model::defaultDeviceConfig();
  const Vec3 Ia = config.reflectedInertia();
  ASSERT_GT(Ia.minCoeff(), 0.01);  // Ia ≈ [3.42, 0.376, 0.0297] kg·m² (model card)
  ulel::test::StateSampler sampler(12);
  double max_err = 0.0;
  for (const auto& s : sampler.mixed(config, 1000)) {
    const Vec3 tau = model::inverseDynamics(config.geometry, config.chi, s.q, s.dq, s.ddq) + Ia.cwiseProduct(s.ddq);
    const Vec3 ddq = model::forwardDynamics(config.geometry, config.chi, Ia, s.q, s.dq, tau);
    max_err = std::max(max_err, (ddq - s.ddq).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(max_err, 1e-10);
}

TEST(ModelForwardDynamics, ReflectedInertiaChangesTheAcceleration) {
  // Not a tautology: the same torque accelerates the geared arm much less.
  const auto config = model::defaultDeviceConfig();
  const Vec3 q(0.5, 1.0, 0.1), dq(0.2, -0.3, 0.4), tau(30.0, 10.0, 1.0);
  const Vec3 a0 = model::forwardDynamics(config.geometry, config.chi, Vec3::Zero(), q, dq, tau);
  const Vec3 a1 = model::forwardDynamics(config.geometry, config.chi, config.reflectedInertia(), q, dq, tau);
  EXPECT_GT((a0 - a1).norm(), 1.0);
}

TEST(ModelForwardDynamics, SolveSpd3AgreesWithEigenLdlt) {
  ulel::test::StateSampler sampler(13);
  for (int k = 0; k < 2000; ++k) {
    Mat3 B;
    for (int i = 0; i < 9; ++i) B(i / 3, i % 3) = sampler.uniform(-1.0, 1.0);
    // SPD with condition numbers up to about 1e6.
    const Mat3 A = B * B.transpose() + std::pow(10.0, sampler.uniform(-6.0, 0.0)) * Mat3::Identity();
    const Vec3 eig = Eigen::SelfAdjointEigenSolver<Mat3>(A).eigenvalues();
    const double cond = eig.maxCoeff() / eig.minCoeff();
    const Vec3 b = sampler.uniform3(-10.0, 10.0);
    const Vec3 x_ref = A.ldlt().solve(b);
    const Vec3 x = model::solveSpd3(A, b);
    // Both are backward stable: forward error within a small multiple of cond(A)·eps.
    EXPECT_LT((x - x_ref).norm() / x_ref.norm(), 1e-13 * cond) << "A =\n" << A;
  }
}

TEST(ModelForwardDynamics, SolveSpd3OnTheModelsInertia) {
  const auto config = model::defaultDeviceConfig();
  ulel::test::StateSampler sampler(14);
  for (int k = 0; k < 500; ++k) {
    const Mat3 M = model::inertiaMatrix(config.geometry, config.chi, sampler.insideRange(config));
    const Vec3 b = sampler.uniform3(-50.0, 50.0);
    const Vec3 x_ref = M.ldlt().solve(b);
    EXPECT_LT((model::solveSpd3(M, b) - x_ref).norm(), 1e-11 * x_ref.norm());
  }
}

TEST(ModelRtSafety, EigenMallocGuardIsActiveInThisBuild) {
#ifdef NDEBUG
  GTEST_SKIP() << "Eigen's malloc guard is an eigen_assert and is compiled out under NDEBUG; "
                  "the no-allocation test below only bites in builds without NDEBUG (Debug preset).";
#else
  EXPECT_DEATH(
      {
        Eigen::internal::set_is_malloc_allowed(false);
        Eigen::MatrixXd heap(8, 8);
        heap.setZero();
      },
      "heap allocation is forbidden");
#endif
}

TEST(ModelRtSafety, RtFunctionsDoNotAllocate) {
  const auto config = model::defaultDeviceConfig();
  const auto& geo = config.geometry;
  const Vec3 Ia = config.reflectedInertia();
  const Vec3 q(0.4, 0.9, -0.2), dq(0.3, -0.6, 1.1), ddq(1.0, -2.0, 3.0);
  Mat3 M;
  Vec3 h;
  double sink = 0.0;
  Eigen::internal::set_is_malloc_allowed(false);
  sink += model::inertiaMatrix(geo, config.chi, q).sum();
  sink += model::coriolisMatrix(geo, config.chi, q, dq).sum();
  sink += model::gravityVector(geo, config.chi, q).sum();
  sink += model::frictionVector(config.chi, dq).sum();
  model::massAndBias(geo, config.chi, q, dq, M, h);
  sink += M.sum() + h.sum();
  sink += (model::regressor(geo, q, dq, ddq) * config.chi).sum();
  sink += (model::slotineLiRegressor(geo, q, dq, dq, ddq) * config.chi).sum();
  sink += model::inverseDynamics(geo, config.chi, q, dq, ddq).sum();
  sink += model::forwardDynamics(geo, config.chi, Ia, q, dq, Vec3(1, 2, 3)).sum();
  sink += model::solveSpd3(model::addReflectedInertia(M, Ia), h).sum();
  sink += model::handPosition(geo, q).sum() + model::handJacobian(geo, q).sum();
  sink += model::frameTransform(geo, q, 3).sum();
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
