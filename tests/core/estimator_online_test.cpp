// Tests of the eq. 3.3 on-line estimator (identify::OnlineEstimator) and of the
// state-variable filter it relies on for the acceleration.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include "exact_model_sim.hpp"
#include "ulel/identify/filtered_regressor.hpp"
#include "ulel/identify/online_estimator.hpp"
#include "ulel/identify/state_variable_filter.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/model/dynamics.hpp"

using namespace ulel;
using identify::OnlineEstimator;
using identify::OnlineEstimatorConfig;

namespace {
Eigen::Matrix<double, kParams, 1> eigenvalues(const ChiMatrix& A) {
  Eigen::SelfAdjointEigenSolver<ChiMatrix> es(A);
  return es.eigenvalues();
}
}  // namespace

TEST(EstimatorOnline, ConvergesToTrueChiOnExactNoiseFreeExcitingTrajectory) {
  const model::Geometry geo{};
  const Chi chi = model::nominalChi();
  OnlineEstimatorConfig cfg;
  cfg.alpha_per_s = 0.5;
  cfg.k0 = 20.0;
  cfg.k_max = 20.0;
  OnlineEstimator est(cfg, Chi::Zero());
  chsim::SumOfSines traj;
  const double dt = 1e-3;
  Vec3 q, dq, ddq;
  for (int k = 0; k < 60000; ++k) {
    traj.sample(k * dt, q, dq, ddq);
    const Regressor W = model::regressor(geo, q, dq, ddq);
    est.update(W, model::inverseDynamics(geo, chi, q, dq, ddq), dt);
  }
  const Chi err = est.chi() - chi;
  for (int i = 0; i < kParams; ++i)
    EXPECT_NEAR(est.chi()[i], chi[i], 1e-4 + 1e-3 * std::abs(chi[i])) << model::chiNames()[static_cast<size_t>(i)];
  EXPECT_LT(err.norm() / chi.norm(), 1e-4);
}

TEST(EstimatorOnline, ConvergesWithFilteredRegressorInsteadOfTrueAcceleration) {
  // Same trajectory, but W and tau come from identify::FilteredRegressor: ddq is never read.
  const model::Geometry geo{};
  const Chi chi = model::nominalChi();
  OnlineEstimatorConfig cfg;
  cfg.alpha_per_s = 0.5;
  OnlineEstimator est(cfg, Chi::Zero());
  identify::FilteredRegressor freg(8.0);
  chsim::SumOfSines traj;
  const double dt = 1e-3;
  Vec3 q, dq, ddq;
  traj.sample(0.0, q, dq, ddq);
  freg.reset(q, model::inverseDynamics(geo, chi, q, dq, ddq));
  double num = 0.0, den = 0.0;
  for (int k = 1; k < 60000; ++k) {
    traj.sample(k * dt, q, dq, ddq);
    freg.update(geo, q, dq, model::inverseDynamics(geo, chi, q, dq, ddq), dt);
    est.update(freg.regressor(), freg.torque(), dt);
    if (k > 50000) {
      const Vec3 tau_true = model::inverseDynamics(geo, chi, q, dq, ddq);
      num += (tau_true - model::regressor(geo, q, dq, ddq) * est.chi()).squaredNorm();
      den += tau_true.squaredNorm();
    }
  }
  // Relative torque error with true states; thesis reports < 0.2 % at convergence.
  EXPECT_LT(std::sqrt(num / den), 0.005);
  for (int i : {0, 1, 3, 4, 5, 13, 14, 16, 17})  // the well-excited large parameters
    EXPECT_NEAR(est.chi()[i], chi[i], 0.03 * std::abs(chi[i])) << model::chiNames()[static_cast<size_t>(i)];
}

TEST(EstimatorOnline, GainStaysSymmetricPositiveDefiniteAndBoundedWithoutExcitation) {
  OnlineEstimatorConfig cfg;  // alpha = 2, k0 = k_max = 20
  OnlineEstimator est(cfg, model::nominalChi());
  // 1000 s with W = 0: eq. 3.3 would give K = 20 e^{2000} I.
  for (int k = 0; k < 1000000; ++k) est.update(Regressor::Zero(), Vec3::Zero(), 1e-3);
  const ChiMatrix K = est.gain();
  EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  const auto ev = eigenvalues(K);
  EXPECT_GT(ev.minCoeff(), 0.0);
  EXPECT_LE(ev.maxCoeff(), cfg.k_max * (1.0 + 1e-9));
  EXPECT_TRUE(est.chi().isApprox(model::nominalChi()));  // nothing to learn, nothing changed
}

TEST(EstimatorOnline, GainBoundsHoldAfterLongRandomRunWithBurstsAndSilences) {
  OnlineEstimatorConfig cfg;
  cfg.k_max = 50.0;
  cfg.p_trace_max = 200.0;
  OnlineEstimator est(cfg, Chi::Zero());
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 200000; ++k) {
    Regressor W = Regressor::Zero();
    const int phase = (k / 20000) % 3;  // excitation, huge excitation, silence
    if (phase < 2) {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < kParams; ++c) W(r, c) = n(rng) * (phase == 1 ? 100.0 : 1.0);
    }
    est.update(W, W * model::nominalChi(), 1e-3);
    if (k % 9973 == 0) {
      const ChiMatrix& P = est.information();
      ASSERT_LT((P - P.transpose()).cwiseAbs().maxCoeff(), 1e-9 * P.cwiseAbs().maxCoeff());
      ASSERT_LE(P.trace(), cfg.p_trace_max * (1.0 + 1e-9));
      const auto ev = eigenvalues(est.gain());
      ASSERT_GT(ev.minCoeff(), 1.0 / cfg.p_trace_max * (1.0 - 1e-6)) << k;
      ASSERT_LE(ev.maxCoeff(), cfg.k_max * (1.0 + 1e-6)) << k;
    }
  }
}

TEST(EstimatorOnline, InformationStepMatchesRiccatiOdeOfEq33) {
  // Constant W: integrate dK/dt = -2 K W^T W K + alpha K by fine RK4 (the
  // thesis's equation) and compare with the estimator's exact information step
  // at a coarse 10 ms period. k_max huge: the floor is negligible.
  Regressor W;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < kParams; ++c) W(r, c) = std::sin(1.0 + r * 19 + c) * 0.3;
  OnlineEstimatorConfig cfg;
  cfg.alpha_per_s = 2.0;
  cfg.k0 = 20.0;
  cfg.k_max = 1e12;
  OnlineEstimator est(cfg);
  for (int k = 0; k < 100; ++k) est.update(W, Vec3::Zero(), 1e-2);  // 1 s
  ChiMatrix K = 20.0 * ChiMatrix::Identity();
  const ChiMatrix WtW = W.transpose() * W;
  const auto f = [&](const ChiMatrix& X) -> ChiMatrix { return -2.0 * X * WtW * X + 2.0 * X; };
  const double h = 1e-5;
  for (int k = 0; k < 100000; ++k) {
    const ChiMatrix k1 = f(K), k2 = f(K + 0.5 * h * k1), k3 = f(K + 0.5 * h * k2), k4 = f(K + h * k3);
    K += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  EXPECT_LT((est.gain() - K).norm() / K.norm(), 1e-6);
}

TEST(EstimatorOnline, FrozenParametersKeepTheirInitialValue) {
  OnlineEstimatorConfig cfg;
  cfg.active = identify::sixteenParameters();
  Chi chi0 = Chi::Zero();
  chi0[8] = 0.5;
  OnlineEstimator est(cfg, chi0);
  chsim::SumOfSines traj;
  Vec3 q, dq, ddq;
  const model::Geometry geo{};
  for (int k = 0; k < 5000; ++k) {
    traj.sample(k * 1e-3, q, dq, ddq);
    est.update(model::regressor(geo, q, dq, ddq), model::inverseDynamics(geo, model::nominalChi(), q, dq, ddq), 1e-3);
  }
  EXPECT_EQ(est.chi()[8], 0.5);
  EXPECT_EQ(est.chi()[9], 0.0);
  EXPECT_EQ(est.chi()[12], 0.0);
  EXPECT_NE(est.chi()[0], 0.0);
}

TEST(EstimatorOnline, UpdateDoesNotAllocate) {
  OnlineEstimator est;
  const model::Geometry geo{};
  const Regressor W = model::regressor(geo, Vec3(0.3, 0.5, 0.1), Vec3(0.1, 0.2, 0.3), Vec3(1, 2, 3));
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 10; ++k) est.update(W, Vec3(1, 2, 3), 1e-3);
  const ChiMatrix K = est.gain();
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(K.allFinite());
}

TEST(EstimatorOnline, RejectsBadConfigurationNamingTheField) {
  OnlineEstimatorConfig cfg;
  cfg.alpha_per_s = 0.0;
  try {
    OnlineEstimator e(cfg);
    FAIL();
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("alpha_per_s"), std::string::npos);
  }
  cfg = {};
  cfg.k_max = 1.0;  // below k0
  EXPECT_THROW(OnlineEstimator{cfg}, std::invalid_argument);
}

TEST(EstimatorStateVariableFilter, DerivativesOfSlowSineMatchClosedForm) {
  identify::StateVariableFilter f(8.0);
  const double w = 2.0, dt = 1e-3;
  f.reset(Vec3::Zero());
  for (int k = 1; k <= 10000; ++k) f.update(Vec3::Constant(std::sin(w * k * dt)), dt);
  const double t = 10.0;
  // H(jw) = wc/(jw + wc) * wc^2/(wc^2 - w^2 + 2 j zeta wc w), steady state.
  const double wc = 2.0 * std::numbers::pi * 8.0, z = std::sqrt(0.5);
  const std::complex<double> H =
      wc * wc / std::complex<double>(wc * wc - w * w, 2.0 * z * wc * w) * wc / std::complex<double>(wc, w);
  const double ph = std::arg(H), g = std::abs(H);
  EXPECT_NEAR(f.value()[0], g * std::sin(w * t + ph), 1e-4);
  EXPECT_NEAR(f.rate()[0], g * w * std::cos(w * t + ph), 1e-3);
  EXPECT_NEAR(f.acceleration()[0], -g * w * w * std::sin(w * t + ph), 5e-3);
}
