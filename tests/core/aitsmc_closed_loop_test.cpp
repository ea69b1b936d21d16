// AITSMC in closed loop on the tests' own exact-model plant (aitsmc_test_plant.hpp):
// the control law against inverse dynamics, convergence of e and s, the adaptation's
// dead zone, the wrist-stability note of the model card, and no heap in update().
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "aitsmc_test_plant.hpp"
#include "ulel/control/aitsmc.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/model/dynamics.hpp"
#include "ulel/trajectory/thesis_trajectories.hpp"

namespace {
using ulel::Vec3;
using namespace ulel;
using control::AitsmcController;
using control::AitsmcGains;
using control::AitsmcVec;

constexpr double kDt = 1e-3;

model::NominalModel nominalModel(bool with_ia) {
  auto cfg = model::defaultDeviceConfig();
  cfg.nominal_model_includes_reflected_inertia = with_ia;
  return model::NominalModel::fromDevice(cfg);
}

test_support::ExactPlant exactPlant(bool with_ia) {
  const auto cfg = model::defaultDeviceConfig();
  test_support::ExactPlant p;
  p.geo = cfg.geometry;
  p.chi = cfg.chi;
  if (with_ia) p.Ia = cfg.reflectedInertia();
  p.q = Vec3(0.0, std::numbers::pi / 2.0, 0.0);  // thesis q(0)
  return p;
}

control::ControlInput inputAt(double t, const Vec3& q, const Vec3& dq) {
  static const trajectory::Thesis429Trajectory traj;
  control::ControlInput in;
  in.t_s = t;
  in.dt_s = kDt;
  in.q_rad = q;
  in.dq_radps = dq;
  in.ref = traj.sample(t);
  return in;
}

TEST(AitsmcControlLaw, FirstCycleEqualsInverseDynamicsOfTheDesiredAcceleration) {
  // With exact sign friction, (4.24) is u = M_N v + C_N dq + G_N + D_N(dq) = inverseDynamics(q, dq, v),
  // v = ddq_d + alpha de^g + beta e^g' + lambda s + psi^T A_hat sigma(s): check it with A_hat(0) != 0.
  AitsmcGains g;
  g.friction_sign_width_radps = 0.0;
  g.a_hat0 << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7;
  const auto nominal = nominalModel(false);
  AitsmcController c(nominal, g);
  const Vec3 q(0.3, 1.2, -0.1), dq(0.1, -0.2, 0.3);
  const auto in = inputAt(0.7, q, dq);
  const Vec3 u = c.update(in);

  const Vec3 e = in.ref.q_rad - q, de = in.ref.dq_radps - dq;
  Vec3 dep, ep;
  for (int i = 0; i < 3; ++i) {
    dep[i] = std::copysign(std::pow(std::abs(de[i]), 7.0 / 9.0), de[i]);
    ep[i] = std::copysign(std::pow(std::abs(e[i]), 7.0 / 11.0), e[i]);
  }
  const Vec3 rate = 3.0 * dep + 1.0 * ep;
  const Vec3 s = de + kDt * rate;  // integral after one rectangle step
  EXPECT_NEAR((c.surface() - s).norm(), 0.0, 1e-14);
  AitsmcVec psi;
  psi << 1, 1 + q.norm(), 1 + dq.norm(), 1 + dq.squaredNorm(), 1 + dep.norm(), 1 + ep.norm(), 1 + s.norm();
  EXPECT_NEAR((c.psi() - psi).norm(), 0.0, 1e-14);
  const double k = psi.dot(g.a_hat0);
  const Vec3 sigma = s.norm() > 0.2 ? Vec3(s / s.norm()) : Vec3(s / 0.2);
  const Vec3 v = in.ref.ddq_radps2 + rate + Vec3(100, 300, 3000).cwiseProduct(s) + k * sigma;
  const Vec3 expected = model::inverseDynamics(nominal.geometry, nominal.chi, q, dq, v);
  EXPECT_NEAR((u - expected).norm(), 0.0, 1e-9 * expected.norm());

  // Adaptation: A_hat(1) = A_hat(0) + dt Gamma psi chi_delta(s).
  const double chi = s.norm() > 0.2 ? s.norm() + 0.1 : 0.0;
  EXPECT_NEAR((c.adaptiveBounds() - (g.a_hat0 + kDt * 100.0 * chi * psi)).norm(), 0.0, 1e-14);
}

TEST(AitsmcControlLaw, SurfaceIntegralIsTheRectangleSumAtEachGivenPeriod) {
  // s_k = de_k + sum_{j <= k} dt_j (alpha de_j^g + beta e_j^g'), with dt varying per call.
  AitsmcGains g;
  g.alpha = Vec3(3.0, 2.0, 1.0);
  g.beta = Vec3(1.0, 0.5, 2.0);
  AitsmcController c(nominalModel(false), g);
  Vec3 sum = Vec3::Zero();
  for (int k = 0; k < 50; ++k) {
    const double t = 0.37 * k;
    auto in =
        inputAt(t, Vec3(0.2 * std::sin(t), 1.0 + 0.3 * std::cos(t), -0.2), Vec3(0.3 * std::cos(2 * t), -0.1, 0.2));
    in.dt_s = 1e-3 * (1 + k % 3);
    (void)c.update(in);
    const Vec3 e = in.ref.q_rad - in.q_rad, de = in.ref.dq_radps - in.dq_radps;
    for (int i = 0; i < 3; ++i)
      sum[i] += in.dt_s * (g.alpha[i] * std::copysign(std::pow(std::abs(de[i]), 7.0 / 9.0), de[i]) +
                           g.beta[i] * std::copysign(std::pow(std::abs(e[i]), 7.0 / 11.0), e[i]));
    ASSERT_NEAR((c.surfaceIntegral() - sum).norm(), 0.0, 1e-13) << k;
    ASSERT_NEAR((c.surface() - (de + sum)).norm(), 0.0, 1e-13) << k;
  }
}

TEST(AitsmcControlLaw, ReflectedInertiaInTheModelAddsDiagIaTimesV) {
  AitsmcGains g;
  g.friction_sign_width_radps = 0.0;
  AitsmcController without(nominalModel(false), g), with(nominalModel(true), g);
  const auto in = inputAt(2.0, Vec3(0.4, 1.0, 0.2), Vec3(-0.1, 0.2, 0.05));
  const Vec3 u0 = without.update(in), u1 = with.update(in);
  // Same s, so u1 - u0 = diag(Ia) v; recover v from u0 via M_N^{-1}(u0 - H_N).
  const auto nm = nominalModel(false);
  const Vec3 h = model::inverseDynamics(nm.geometry, nm.chi, in.q_rad, in.dq_radps, Vec3::Zero());
  const Vec3 v = model::solveSpd3(model::inertiaMatrix(nm.geometry, nm.chi, in.q_rad), u0 - h);
  const Vec3 Ia = model::defaultDeviceConfig().reflectedInertia();
  EXPECT_NEAR(((u1 - u0) - Ia.cwiseProduct(v)).norm(), 0.0, 1e-9 * u1.norm());
}

TEST(AitsmcControlLaw, ResetClearsIntegralAndAdaptiveBounds) {
  AitsmcGains g;
  g.a_hat0.setConstant(0.05);
  AitsmcController c(nominalModel(false), g);
  const auto in = inputAt(1.0, Vec3(0.0, 1.5, 0.0), Vec3(1.0, -1.0, 1.0));  // |s| > delta: A_hat moves
  const Vec3 u_first = c.update(in);
  (void)c.update(in);
  ASSERT_NE(c.adaptiveBounds(), g.a_hat0);
  ASSERT_NE(c.surfaceIntegral(), Vec3::Zero());
  c.reset(Vec3::Zero());
  EXPECT_EQ(c.adaptiveBounds(), g.a_hat0);
  EXPECT_EQ(c.surfaceIntegral(), Vec3::Zero());
  EXPECT_EQ(c.update(in), u_first);  // the state after reset is the state after construction
}

TEST(AitsmcControlLaw, InvalidInputGivesZeroTorqueAndKeepsState) {
  AitsmcController c(nominalModel(false));
  auto in = inputAt(1.0, Vec3(0.0, 1.5, 0.0), Vec3(1.0, -1.0, 1.0));
  (void)c.update(in);
  const AitsmcVec a = c.adaptiveBounds();
  const Vec3 integral = c.surfaceIntegral();
  in.q_rad[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(c.update(in), Vec3::Zero());
  EXPECT_FALSE(c.lastInputValid());
  in = inputAt(1.0, Vec3(0.0, 1.5, 0.0), Vec3(1.0, -1.0, 1.0));
  in.dt_s = 0.0;
  EXPECT_EQ(c.update(in), Vec3::Zero());
  EXPECT_EQ(c.adaptiveBounds(), a);
  EXPECT_EQ(c.surfaceIntegral(), integral);
}

TEST(AitsmcControlLaw, UpdateDoesNotAllocate) {
  AitsmcController c(nominalModel(true), AitsmcGains::withReflectedInertiaModel());
  auto in = inputAt(1.0, Vec3(0.1, 1.4, 0.1), Vec3(1.0, -1.0, 1.0));
  Vec3 u = Vec3::Zero();
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 100; ++k) u += c.update(in);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(u.allFinite());
}

TEST(AitsmcControlLaw, ProjectionCapsTheAdaptiveBounds) {
  // |s| stays far outside the layer (constant large velocity error): without a cap
  // A_hat grows by dt Gamma psi (|s| + mu) per cycle; with a_hat_max it stops there.
  AitsmcGains g;
  g.a_hat_max = 0.5;
  AitsmcController capped(nominalModel(false), g), uncapped(nominalModel(false));
  const auto in = inputAt(1.0, Vec3(0.0, 1.5, 0.0), Vec3(2.0, -2.0, 2.0));
  for (int k = 0; k < 2000; ++k) {
    (void)capped.update(in);
    (void)uncapped.update(in);
  }
  EXPECT_EQ(capped.adaptiveBounds(), AitsmcVec::Constant(0.5));
  EXPECT_GT(uncapped.adaptiveBounds().minCoeff(), 10.0);  // >= 2000 * 1e-3 * 100 * 1 * (|s| + mu)
}

struct RunRecord {
  bool finite = true;
  double max_error_after_20s = 0.0;    ///< max_i |e_i| for t in [20, T]
  double max_error_at_10s = 0.0;       ///< max_i |e_i| at t = 10 s
  double max_surface_after_10s = 0.0;  ///< max |s| for t in [10, T]
  double wrist_error_peak = 0.0;
  bool a_hat_changed_inside_layer = false;
  bool a_hat_step_mismatch = false;  ///< outside the layer the step is not dt Gamma psi (|s| + mu)
  int layer_entries = 0;
  AitsmcVec a_hat_final = AitsmcVec::Zero();
};

RunRecord runExact(bool plant_ia, bool model_ia, const AitsmcGains& g, double duration_s, const Vec3& dq0) {
  auto plant = exactPlant(plant_ia);
  plant.dq = dq0;
  AitsmcController c(nominalModel(model_ia), g);
  RunRecord r;
  bool inside_prev = false;
  const long n = std::lround(duration_s / kDt);
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * kDt;
    const auto in = inputAt(t, plant.q, plant.dq);
    const AitsmcVec a_before = c.adaptiveBounds();
    const Vec3 u = c.update(in);
    const double sn = c.surface().norm();
    const AitsmcVec step = c.adaptiveBounds() - a_before;
    if (sn <= g.delta) {
      if (step != AitsmcVec::Zero()) r.a_hat_changed_inside_layer = true;
      if (!inside_prev) ++r.layer_entries;
    } else if ((step - kDt * (sn + g.mu) * g.gamma_adapt.cwiseProduct(c.psi())).norm() > 1e-12) {
      r.a_hat_step_mismatch = true;
    }
    inside_prev = sn <= g.delta;
    const Vec3 e = in.ref.q_rad - plant.q;
    r.wrist_error_peak = std::max(r.wrist_error_peak, std::abs(e[2]));
    if (k == 10000) r.max_error_at_10s = e.cwiseAbs().maxCoeff();
    if (t >= 10.0) r.max_surface_after_10s = std::max(r.max_surface_after_10s, sn);
    if (t >= 20.0) r.max_error_after_20s = std::max(r.max_error_after_20s, e.cwiseAbs().maxCoeff());
    if (!u.allFinite() || !plant.q.allFinite() || plant.q.cwiseAbs().maxCoeff() > 50.0) {
      r.finite = false;
      break;
    }
    plant.step(u, kDt);
  }
  r.a_hat_final = c.adaptiveBounds();
  return r;
}

TEST(AitsmcExactPlant, TrackingConvergesAndSurfaceSettlesInTheBoundaryLayer) {
  // Exact nominal plant (chi_nom + Ia) and the same nominal model; wrist gain retuned
  // for the model with Ia (lambda_3 h M_N33/M_33 = 300 * 1e-3 * 1 = 0.3 < 2).
  // dq(0) != 0 puts s(0) outside the boundary layer so the adaptation is exercised.
  const Vec3 dq0(0.6, -0.6, 0.6);
  const auto g = AitsmcGains::withReflectedInertiaModel();
  const auto r = runExact(true, true, g, 30.0, dq0);
  ASSERT_TRUE(r.finite);
  // The elbow starts 0.73 rad off (q2(0) = pi/2, q_d2(0) = 0.84): with alpha = 3, beta = 1
  // the sliding dynamics (B.5) need ~15 s, so at 10 s (the thesis's "< 10 s") the
  // error is down to a few percent of it, and below 1 mrad from 20 s on.
  EXPECT_LT(r.max_error_at_10s, 0.05 * 0.733);
  EXPECT_LT(r.max_error_after_20s, 1e-3);
  EXPECT_LE(r.max_surface_after_10s, g.delta);
  EXPECT_EQ(r.layer_entries, 1);  // enters once and stays
  EXPECT_FALSE(r.a_hat_changed_inside_layer);
  EXPECT_FALSE(r.a_hat_step_mismatch);
  EXPECT_GT(r.a_hat_final.minCoeff(), 0.0);  // adapted while outside
  EXPECT_TRUE((r.a_hat_final.array() >= 0.0).all());
}

TEST(AitsmcExactPlant, ThesisGainsWithIaInPlantOnlyAreStable) {
  // The model card's note: chi_nom in the controller (no Ia), Ia in the plant,
  // lambda_3 = 3000: lambda_3 h M_N33/M_33 = 3 * 0.0026/0.0323 ~ 0.24 < 2.
  const auto r = runExact(true, false, AitsmcGains{}, 30.0, Vec3::Zero());
  ASSERT_TRUE(r.finite);
  // M_N != M (Ia missing from the model) is an uncertainty xi that keeps s inside the
  // layer but not at 0: a few mrad of error remain, well below 10 mrad.
  EXPECT_LT(r.max_error_at_10s, 0.05 * 0.733);
  EXPECT_LT(r.max_error_after_20s, 1e-2);
  EXPECT_LE(r.max_surface_after_10s, 0.2);
  EXPECT_FALSE(r.a_hat_changed_inside_layer);
}

TEST(AitsmcExactPlant, WristDivergesWithThesisGainsOnAPlantWithoutIa) {
  // Exact model, no Ia anywhere: the wrist's discrete loop has lambda_3 h = 3 > 2,
  // so s_3 is multiplied by about (1 - 3) = -2 per cycle and diverges (model card).
  const auto r = runExact(false, false, AitsmcGains{}, 5.0, Vec3::Zero());
  EXPECT_TRUE(!r.finite || r.wrist_error_peak > 1.0) << "wrist peak error " << r.wrist_error_peak;
  // The same plant with the wrist gain brought below the bound tracks.
  auto g = AitsmcGains{};
  g.lambda[2] = 300.0;  // lambda_3 h = 0.3
  const auto ok = runExact(false, false, g, 30.0, Vec3::Zero());
  ASSERT_TRUE(ok.finite);
  EXPECT_LT(ok.max_error_after_20s, 1e-2);
}

}  // namespace
