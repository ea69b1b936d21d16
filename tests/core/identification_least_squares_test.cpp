// Off-line least squares of §2.6: friction (eq. 2.26) and the box-constrained
// inertial problem, checked against closed forms and independent solvers.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "exact_model_sim.hpp"
#include "ulel/identify/least_squares.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/model/dynamics.hpp"

using namespace ulel;

TEST(IdentificationLeastSquares, FrictionFitIsExactOnNoiseFreeRampsAndRejectsDegenerateData) {
  std::vector<double> v, tau;
  for (double s : {-0.6, -0.4, -0.2, -0.1, 0.1, 0.2, 0.4, 0.6}) {
    v.push_back(s);
    tau.push_back(3.1085 * (s > 0 ? 1 : -1) + 7.9407 * s);  // Table 2.4, joint 1
  }
  const auto f = identify::fitFriction(v, tau);
  EXPECT_NEAR(f.coulomb_Nm, 3.1085, 1e-12);
  EXPECT_NEAR(f.viscous_Nmsprad, 7.9407, 1e-12);
  EXPECT_LT(f.rms_residual_Nm, 1e-12);
  EXPECT_THROW((void)identify::fitFriction({0.2, 0.2}, {1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW((void)identify::fitFriction({0.2}, {1.0, 1.0}), std::invalid_argument);
}

TEST(IdentificationLeastSquares, FrictionRecoveredFromSimulatedConstantVelocityRamps) {
  // Exact-model plant without gravity (the thesis turns each axis vertical,
  // Fig. 2.8), PD-tracked constant-velocity sweeps of one joint at a time; the
  // mean command over the steady part of each sweep is one row of eq. 2.26.
  for (int j = 0; j < 3; ++j) {
    chsim::ExactModelSim sim;
    sim.geo.gravity_mps2 = 0.0;
    sim.chi = model::nominalChi();
    sim.Ia = model::defaultDeviceConfig().reflectedInertia();
    sim.q = Vec3(0.0, 0.5, 0.0);
    std::vector<double> v, tau;
    const double kp = 400.0, kd = 40.0, dt = 1e-3;
    for (double speed : {0.1, 0.2, 0.35, 0.5}) {
      for (double dir : {1.0, -1.0}) {
        const double vel = dir * speed, T = 1.2 / speed;
        const Vec3 q_start = sim.q;
        double sum_tau = 0.0, sum_v = 0.0;
        int n = 0;
        for (int k = 0; k < static_cast<int>(T / dt); ++k) {
          const double t = k * dt;
          Vec3 qd = q_start, dqd = Vec3::Zero();
          qd[j] += vel * t;
          dqd[j] = vel;
          const Vec3 tau_cmd = kp * (qd - sim.q) + kd * (dqd - sim.dq);
          if (t > 0.5 * T) sum_tau += tau_cmd[j], sum_v += sim.dq[j], ++n;
          sim.step(tau_cmd, dt);
        }
        v.push_back(sum_v / n);
        tau.push_back(sum_tau / n);
      }
    }
    const auto f = identify::fitFriction(v, tau);
    EXPECT_NEAR(f.coulomb_Nm, model::nominalChi()[13 + j], 0.02 * model::nominalChi()[13 + j]) << j;
    EXPECT_NEAR(f.viscous_Nmsprad, model::nominalChi()[16 + j], 0.02 * model::nominalChi()[16 + j]) << j;
  }
}

TEST(IdentificationLeastSquares, UnconstrainedBoxGivesOrdinaryLeastSquares) {
  // Wide box: the answer must equal a QR solution of the stacked system.
  const model::Geometry geo{};
  const Chi chi = model::nominalChi();
  chsim::SumOfSines traj;
  identify::LeastSquaresAccumulator acc;
  Eigen::MatrixXd A(3 * 2000, kParams);
  Eigen::VectorXd b(3 * 2000);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.1);
  Vec3 q, dq, ddq;
  for (int k = 0; k < 2000; ++k) {
    traj.sample(k * 0.01, q, dq, ddq);
    const Regressor W = model::regressor(geo, q, dq, ddq);
    Vec3 tau = W * chi;
    for (int r = 0; r < 3; ++r) tau[r] += noise(rng);
    acc.add(W, tau);
    A.middleRows(3 * k, 3) = W;
    b.segment(3 * k, 3) = tau;
  }
  identify::ParameterBounds box;
  box.lower = Chi::Constant(-100.0);
  box.upper = Chi::Constant(100.0);
  const auto res = identify::boundedLeastSquares(acc, box, Chi::Zero(), 0.0);
  ASSERT_TRUE(res.converged);
  EXPECT_EQ(res.active_bounds, 0);
  const Eigen::VectorXd ref = A.colPivHouseholderQr().solve(b);
  EXPECT_LT((res.chi - ref).norm() / ref.norm(), 1e-8);
  EXPECT_NEAR(acc.residualSquaredSum(res.chi), (A * ref - b).squaredNorm(), 1e-6 * (A * ref - b).squaredNorm());
}

TEST(IdentificationLeastSquares, BoxConstrainedSolutionSatisfiesKktAndMatchesProjectedGradient) {
  // Random well-posed problem whose unconstrained optimum lies outside the box.
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  identify::LeastSquaresAccumulator acc;
  Chi truth;
  for (int i = 0; i < kParams; ++i) truth[i] = 2.0 * n(rng);
  for (int k = 0; k < 200; ++k) {
    Regressor W;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < kParams; ++c) W(r, c) = n(rng);
    acc.add(W, W * truth);
  }
  identify::ParameterBounds box;
  box.lower = Chi::Constant(-1.0);
  box.upper = Chi::Constant(1.0);
  const auto res = identify::boundedLeastSquares(acc, box, Chi::Zero(), 0.0);
  ASSERT_TRUE(res.converged);
  EXPECT_GT(res.active_bounds, 0);
  // KKT: gradient zero on free entries, pointing outward on active ones.
  const Chi grad = acc.normalMatrix() * res.chi - acc.normalVector();
  const double scale = acc.normalVector().cwiseAbs().maxCoeff();
  for (int i = 0; i < kParams; ++i) {
    ASSERT_GE(res.chi[i], -1.0);
    ASSERT_LE(res.chi[i], 1.0);
    if (res.chi[i] > -1.0 && res.chi[i] < 1.0) {
      EXPECT_NEAR(grad[i], 0.0, 1e-9 * scale) << i;
    } else if (res.chi[i] == -1.0) {
      EXPECT_GE(grad[i], -1e-9 * scale) << i;
    } else {
      EXPECT_LE(grad[i], 1e-9 * scale) << i;
    }
  }
  // Independent solver: projected gradient with step 1/L, many iterations.
  Eigen::SelfAdjointEigenSolver<ChiMatrix> es(acc.normalMatrix());
  const double L = es.eigenvalues().maxCoeff();
  Chi x = Chi::Zero();
  for (int it = 0; it < 200000; ++it)
    x = (x - (acc.normalMatrix() * x - acc.normalVector()) / L).cwiseMax(box.lower).cwiseMin(box.upper);
  EXPECT_LT((x - res.chi).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(IdentificationLeastSquares, CadBoundsFollowThesisRangesAndBadInputIsRefused) {
  const Chi cad = model::nominalChi();
  const auto b = identify::cadBounds(cad, 0.01);
  EXPECT_DOUBLE_EQ(b.lower[0], 1e-6);  // ZZ1R in (0, 2x]
  EXPECT_DOUBLE_EQ(b.upper[0], 2.0 * cad[0]);
  EXPECT_DOUBLE_EQ(b.lower[1], cad[1] - 2.0 * cad[1]);  // MX1R +- 2|x|
  EXPECT_DOUBLE_EQ(b.upper[2], cad[2] + 2.0 * std::abs(cad[2]));
  EXPECT_DOUBLE_EQ(b.upper[8], 0.01);  // XZ3 = 0: min half width
  identify::LeastSquaresAccumulator empty;
  EXPECT_THROW((void)identify::boundedLeastSquares(empty, b, cad), std::invalid_argument);
  identify::LeastSquaresAccumulator one;
  one.add(Regressor::Ones(), Vec3::Ones());
  Chi outside = cad;
  outside[0] = -1.0;
  try {
    (void)identify::boundedLeastSquares(one, b, outside);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ZZ1R"), std::string::npos);
  }
}
