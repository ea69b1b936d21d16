// Geometric model: hand position by hand at simple poses, frames against KDL's
// forward kinematics, and the hand Jacobian against finite differences.
#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>

#include <algorithm>
#include <numbers>

#include "kdl_reference_model.hpp"
#include "model_test_states.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/model/kinematics.hpp"

namespace {
using ulel::Mat3;
using ulel::Vec3;
namespace model = ulel::model;
constexpr double kHalfPi = std::numbers::pi / 2.0;

model::Geometry testGeometry() {
  model::Geometry g;  // defaults l1 = 0.30, l2 = 0.25, r3 = 0.02, l3 = 0.08; l4 != 0 to see it
  g.l4_m = 0.015;
  return g;
}

void expectNear(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), tol) << a.transpose() << " vs " << b.transpose();
}

TEST(Kinematics, HandAtZeroHangsDownAlongX0) {
  // q = 0: the arm and forearm hang along +x0 (down, the gravity direction).
  // Frame 3's origin is O2 + l2 x2 + r3 Rot(x, -pi/2) z = (l1 + l2, r3, 0); x3 = x0, z3 = y0.
  // P = O3 + l3 x3 + l4 z3.
  const auto g = testGeometry();
  expectNear(model::handPosition(g, Vec3::Zero()), Vec3(g.l1_m + g.l2_m + g.l3_m, g.r3_m + g.l4_m, 0.0), 1e-15);
  const model::Transform T3 = model::frameTransform(g, Vec3::Zero(), 3);
  expectNear(T3.block<3, 1>(0, 2), Vec3(0, 1, 0), 1e-15);  // wrist axis perpendicular to the shoulder axis z0
  expectNear(T3.block<3, 1>(0, 0), Vec3(1, 0, 0), 1e-15);
}

TEST(Kinematics, HandAtQuarterTurnsByHand) {
  const auto g = testGeometry();
  const double L = g.l1_m + g.l2_m + g.l3_m, w = g.r3_m + g.l4_m;
  // Shoulder at 90°: the whole arm turns about z0, x0 -> y0.
  expectNear(model::handPosition(g, Vec3(kHalfPi, 0, 0)), Vec3(-w, L, 0.0), 1e-15);
  // Elbow at 90°: forearm along y0 from the elbow at (l1, 0, 0).
  expectNear(model::handPosition(g, Vec3(0, kHalfPi, 0)), Vec3(g.l1_m - w, g.l2_m + g.l3_m, 0.0), 1e-15);
  // Wrist at 90°: x3 turns about z3 = y0 from x0 to -z0.
  expectNear(model::handPosition(g, Vec3(0, 0, kHalfPi)), Vec3(g.l1_m + g.l2_m, w, -g.l3_m), 1e-15);
}

TEST(Kinematics, FramesMatchKdlForwardKinematics) {
  const auto g = testGeometry();
  const auto config = model::defaultDeviceConfig();
  const KDL::Chain chain = ulel::test::makeKdlChain(g, ulel::test::standardSetFor(g, config.chi));
  KDL::ChainFkSolverPos_recursive fk(chain);
  ulel::test::StateSampler sampler(21);
  double max_err = 0.0;
  for (int k = 0; k < 500; ++k) {
    const Vec3 q = sampler.uniform3(-6.3, 6.3);
    for (int frame = 1; frame <= 3; ++frame) {
      KDL::Frame F;
      ASSERT_GE(fk.JntToCart(ulel::test::toJnt(q), F, 2 * frame), 0);  // tip of the RotZ segment = frame i
      const model::Transform T = model::frameTransform(g, q, frame);
      for (int r = 0; r < 3; ++r) {
        max_err = std::max(max_err, std::abs(T(r, 3) - F.p(static_cast<unsigned>(r))));
        for (int c = 0; c < 3; ++c)
          max_err = std::max(max_err, std::abs(T(r, c) - F.M(static_cast<unsigned>(r), static_cast<unsigned>(c))));
      }
      EXPECT_EQ(T.row(3), Eigen::RowVector4d(0, 0, 0, 1));
    }
  }
  EXPECT_LT(max_err, 1e-14);
}

TEST(Kinematics, HandJacobianMatchesCentralDifferences) {
  const auto g = testGeometry();
  ulel::test::StateSampler sampler(22);
  const double h = 1e-6;
  double max_err = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const Vec3 q = sampler.uniform3(-6.3, 6.3);
    Mat3 J_fd;
    for (int i = 0; i < 3; ++i) {
      const Vec3 e = h * Vec3::Unit(i);
      J_fd.col(i) = (model::handPosition(g, q + e) - model::handPosition(g, q - e)) / (2.0 * h);
    }
    max_err = std::max(max_err, (model::handJacobian(g, q) - J_fd).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(max_err, 1e-9);
}

TEST(Kinematics, HandJacobianColumnsAtZeroByHand) {
  // q = 0: joints 1, 2 turn about z0 (in-plane velocity along +y0), joint 3 about y0.
  const auto g = testGeometry();
  const Mat3 J = model::handJacobian(g, Vec3::Zero());
  const double w = g.r3_m + g.l4_m;
  expectNear(J.col(0), Vec3(-w, g.l1_m + g.l2_m + g.l3_m, 0), 1e-15);
  expectNear(J.col(1), Vec3(-w, g.l2_m + g.l3_m, 0), 1e-15);
  expectNear(J.col(2), Vec3(0, 0, -g.l3_m), 1e-15);
}

}  // namespace
