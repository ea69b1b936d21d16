// The closed-form ULEL dynamics against an independent rigid-body library:
// KDL's recursive Newton-Euler (ChainIdSolver_RNE) and ChainDynParam, fed with
// standard inertial parameters that group to chi (see kdl_reference_model.hpp).
#include <gtest/gtest.h>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <iostream>

#include "kdl_reference_model.hpp"
#include "model_test_states.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/model/dynamics.hpp"
#include "ulel/model/standard_parameters.hpp"

namespace {
using ulel::Chi;
using ulel::Mat3;
using ulel::Vec3;
using ulel::test::Bodies;
using ulel::test::fromJnt;
using ulel::test::toJnt;
namespace model = ulel::model;

constexpr double kTolNm = 1e-9;  // absolute, N·m (the brief's bound)

model::JointFriction frictionOf(const Chi& chi) {
  model::JointFriction f;
  f.coulomb_Nm = chi.segment<3>(13);
  f.viscous_Nmsprad = chi.segment<3>(16);
  return f;
}

/// KDL's RNE torque plus the friction KDL does not model, D = Fc sign(dq) + Fv dq.
class KdlInverseDynamics {
 public:
  KdlInverseDynamics(const model::Geometry& geo, const Bodies& bodies)
      : chain_(ulel::test::makeKdlChain(geo, bodies)),
        solver_(chain_, ulel::test::kdlGravity(geo)),
        wrenches_(chain_.getNrOfSegments(), KDL::Wrench::Zero()) {}

  Vec3 torque(const Vec3& q, const Vec3& dq, const Vec3& ddq, const Chi& chi) {
    KDL::JntArray tau(ulel::kJoints);
    EXPECT_GE(solver_.CartToJnt(toJnt(q), toJnt(dq), toJnt(ddq), wrenches_, tau), 0);
    return fromJnt(tau) + model::frictionVector(chi, dq);
  }
  const KDL::Chain& chain() const { return chain_; }

 private:
  KDL::Chain chain_;
  KDL::ChainIdSolver_RNE solver_;
  KDL::Wrenches wrenches_;
};

/// A physically consistent random body: mass, COM, and a centroidal inertia
/// R diag(a, b, c) Rᵀ with the triangle inequality on a, b, c.
ulel::test::CentroidalBody randomBody(ulel::test::StateSampler& s) {
  ulel::test::CentroidalBody b;
  b.mass_kg = s.uniform(0.3, 5.0);
  b.com_m = s.uniform3(-0.15, 0.15);
  const double a = s.uniform(0.001, 0.05), bb = s.uniform(0.001, 0.05);
  const double c = s.uniform(std::abs(a - bb), a + bb);
  Eigen::Vector4d coeffs;
  for (int i = 0; i < 4; ++i) coeffs[i] = s.uniform(-1.0, 1.0);
  const Eigen::Quaterniond rot(coeffs.normalized());
  const Mat3 R = rot.toRotationMatrix();
  b.inertia_com_kgm2 = R * Vec3(a, bb, c).asDiagonal() * R.transpose();
  return b;
}

TEST(ModelKdl, StandardSetGroupsToChiNom) {
  const auto config = model::defaultDeviceConfig();
  const Bodies bodies = ulel::test::standardSetFor(config.geometry, config.chi);
  const Chi grouped =
      model::groupBaseParameters(config.geometry, ulel::test::toLinkInertias(bodies), frictionOf(config.chi));
  EXPECT_LT((grouped - config.chi).cwiseAbs().maxCoeff(), 1e-12) << grouped.transpose();
  // The free choices really are physical where chi allows it: links 1 and 2 have
  // positive masses and COMs a hand's width from their origins.
  for (const auto& b : bodies) EXPECT_GT(b.mass_kg, 0.0);
  EXPECT_LT(bodies[0].com_m.norm(), 0.25);
  EXPECT_LT(bodies[1].com_m.norm(), 0.25);
}

TEST(ModelKdl, RneMatchesRegressorAndClosedFormForChiNom) {
  const auto config = model::defaultDeviceConfig();
  const auto& geo = config.geometry;
  KdlInverseDynamics kdl(geo, ulel::test::standardSetFor(geo, config.chi));
  ulel::test::StateSampler sampler(20261213);
  double max_err_W = 0.0, max_err_closed = 0.0, max_tau = 0.0;
  const auto states = sampler.mixed(config, 2000);
  for (const auto& s : states) {
    const Vec3 tau_kdl = kdl.torque(s.q, s.dq, s.ddq, config.chi);
    const Vec3 tau_W = model::regressor(geo, s.q, s.dq, s.ddq) * config.chi;
    const Vec3 tau_closed = model::inverseDynamics(geo, config.chi, s.q, s.dq, s.ddq);
    max_err_W = std::max(max_err_W, (tau_W - tau_kdl).cwiseAbs().maxCoeff());
    max_err_closed = std::max(max_err_closed, (tau_closed - tau_kdl).cwiseAbs().maxCoeff());
    max_tau = std::max(max_tau, tau_kdl.cwiseAbs().maxCoeff());
  }
  std::cout << "[ KDL chi_nom ] " << states.size() << " states, max |tau| = " << max_tau
            << " N·m, max |W chi - RNE| = " << max_err_W << ", max |M ddq + C dq + G + D - RNE| = " << max_err_closed
            << " N·m\n";
  EXPECT_GT(max_tau, 10.0);  // the states exercise the model (not all near zero)
  EXPECT_LT(max_err_W, kTolNm);
  EXPECT_LT(max_err_closed, kTolNm);
}

TEST(ModelKdl, RneMatchesGroupedRandomPhysicalBodies) {
  // Random, physically consistent standard parameters (not tuned to chi_nom):
  // this checks the grouping relations of eq. 2.24 and their sign conventions
  // (products of inertia, MZ3, r3 terms) against KDL.
  const auto config = model::defaultDeviceConfig();
  const auto& geo = config.geometry;
  ulel::test::StateSampler sampler(4242);
  double max_err = 0.0;
  for (int set = 0; set < 30; ++set) {
    const Bodies bodies = {randomBody(sampler), randomBody(sampler), randomBody(sampler)};
    model::JointFriction friction;
    friction.coulomb_Nm = sampler.uniform3(0.0, 3.0);
    friction.viscous_Nmsprad = sampler.uniform3(0.0, 8.0);
    const Chi chi = model::groupBaseParameters(geo, ulel::test::toLinkInertias(bodies), friction);
    KdlInverseDynamics kdl(geo, bodies);
    for (int k = 0; k < 50; ++k) {
      const auto s = k % 2 ? sampler.anywhere() : sampler.inside(config);
      const Vec3 tau_kdl = kdl.torque(s.q, s.dq, s.ddq, chi);
      const Vec3 tau_W = model::regressor(geo, s.q, s.dq, s.ddq) * chi;
      max_err = std::max(max_err, (tau_W - tau_kdl).cwiseAbs().maxCoeff());
    }
  }
  std::cout << "[ KDL random bodies ] max |W chi - RNE| = " << max_err << " N·m\n";
  EXPECT_LT(max_err, kTolNm);
}

TEST(ModelKdl, RneMatchesForOtherGeometry) {
  // The geometry is data: a different l1, l2, r3 (and g) must agree too.
  auto config = model::defaultDeviceConfig();
  config.geometry.l1_m = 0.34;
  config.geometry.l2_m = 0.21;
  config.geometry.r3_m = -0.035;
  config.geometry.gravity_mps2 = 9.80665;
  const auto& geo = config.geometry;
  KdlInverseDynamics kdl(geo, ulel::test::standardSetFor(geo, config.chi));
  ulel::test::StateSampler sampler(77);
  double max_err = 0.0;
  for (const auto& s : sampler.mixed(config, 400)) {
    const Vec3 tau_kdl = kdl.torque(s.q, s.dq, s.ddq, config.chi);
    max_err = std::max(max_err, (model::regressor(geo, s.q, s.dq, s.ddq) * config.chi - tau_kdl).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(max_err, kTolNm);
}

TEST(ModelKdl, ChainDynParamMatchesInertiaCoriolisGravity) {
  const auto config = model::defaultDeviceConfig();
  const auto& geo = config.geometry;
  const KDL::Chain chain = ulel::test::makeKdlChain(geo, ulel::test::standardSetFor(geo, config.chi));
  KDL::ChainDynParam dyn(chain, ulel::test::kdlGravity(geo));
  ulel::test::StateSampler sampler(99);
  double err_M = 0.0, err_G = 0.0, err_C = 0.0;
  for (const auto& s : sampler.mixed(config, 1000)) {
    KDL::JntSpaceInertiaMatrix H(ulel::kJoints);
    KDL::JntArray grav(ulel::kJoints), cor(ulel::kJoints);
    ASSERT_GE(dyn.JntToMass(toJnt(s.q), H), 0);
    ASSERT_GE(dyn.JntToGravity(toJnt(s.q), grav), 0);
    ASSERT_GE(dyn.JntToCoriolis(toJnt(s.q), toJnt(s.dq), cor), 0);
    const Mat3 M_kdl = H.data;
    err_M = std::max(err_M, (model::inertiaMatrix(geo, config.chi, s.q) - M_kdl).cwiseAbs().maxCoeff());
    err_G = std::max(err_G, (model::gravityVector(geo, config.chi, s.q) - fromJnt(grav)).cwiseAbs().maxCoeff());
    const Vec3 Cdq = model::coriolisMatrix(geo, config.chi, s.q, s.dq) * s.dq;
    err_C = std::max(err_C, (Cdq - fromJnt(cor)).cwiseAbs().maxCoeff());
  }
  std::cout << "[ KDL ChainDynParam ] max |M - H| = " << err_M << " kg·m², max |G - g| = " << err_G
            << " N·m, max |C dq - c| = " << err_C << " N·m\n";
  EXPECT_LT(err_M, 1e-10);
  EXPECT_LT(err_G, kTolNm);
  EXPECT_LT(err_C, kTolNm);
}

}  // namespace
