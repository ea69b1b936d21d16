// Tests of the ch. 3 adaptive controller (eqs. 3.10-3.12) on an exact-model
// simulation (tests/core/exact_model_sim.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "exact_model_sim.hpp"
#include "ulel/control/adaptive_controller.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/model/dynamics.hpp"

using namespace ulel;
using control::AdaptiveController;
using control::AdaptiveControllerConfig;

namespace {
model::NominalModel nominal() { return model::NominalModel::fromDevice(model::defaultDeviceConfig()); }

trajectory::ReferenceSample reference(double t) {
  trajectory::ReferenceSample r;
  chsim::SumOfSines traj;
  traj.sample(t, r.q_rad, r.dq_radps, r.ddq_radps2);
  return r;
}
}  // namespace

TEST(AdaptiveController, NamesFollowGamma) {
  EXPECT_EQ(std::string(AdaptiveController(control::thesisE1AdaptiveConfig(nominal())).name()), "adaptive");
  EXPECT_EQ(std::string(AdaptiveController(control::thesisE1AdaptiveConfig(nominal(), 0.0)).name()), "adaptive-noest");
}

TEST(AdaptiveController, GammaZeroEqualsConventionalSlotineLiAdaptiveControl) {
  // Independent few-line conventional adaptive controller (Slotine-Li with the
  // ch. 3 sign convention), run in lockstep on the same exact-model plant.
  const auto cfg = control::thesisE1AdaptiveConfig(nominal(), 0.0);
  AdaptiveController ctrl(cfg);
  chsim::ExactModelSim sim;
  sim.chi = model::nominalChi();
  sim.Ia = model::defaultDeviceConfig().reflectedInertia();  // the real device has it (model card)
  sim.q = reference(0.0).q_rad;
  ctrl.reset(sim.q);
  Chi a = Chi::Zero();
  Chi mask = Chi::Ones();
  mask[8] = mask[9] = mask[12] = 0.0;
  const double dt = 1e-3;
  double max_diff = 0.0;
  for (int k = 0; k < 5000; ++k) {
    control::ControlInput in;
    in.t_s = k * dt;
    in.dt_s = dt;
    in.q_rad = sim.q;
    in.dq_radps = sim.dq;
    in.ref = reference(in.t_s);
    const Vec3 e = in.q_rad - in.ref.q_rad, de = in.dq_radps - in.ref.dq_radps;
    const Vec3 s = de + 10.0 * e;
    const Regressor Wr = model::slotineLiRegressor(sim.geo, in.q_rad, in.dq_radps, in.ref.dq_radps - 10.0 * e,
                                                   in.ref.ddq_radps2 - 10.0 * de);
    const Vec3 tau_ref = Wr * a - 10.0 * s;
    a -= dt * 0.5 * (Wr.transpose() * s).cwiseProduct(mask);
    const Vec3 tau = ctrl.update(in);
    max_diff = std::max(max_diff, (tau - tau_ref).cwiseAbs().maxCoeff());
    sim.step(tau, dt);
  }
  EXPECT_LT(max_diff, 1e-9);
  EXPECT_LT((ctrl.adaptationEstimate() - a).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(AdaptiveController, EstimatorLoopConvergesAndPullsAdaptationTowardsTrueChi) {
  // Exact plant with Ia known to the controller, exciting trajectory, no noise:
  // chi_i should approach chi on the well-excited parameters, chi_a should follow
  // it (gamma coupling), and tracking should be tight.
  auto device = model::defaultDeviceConfig();
  device.nominal_model_includes_reflected_inertia = true;
  AdaptiveController ctrl(control::thesisE1AdaptiveConfig(model::NominalModel::fromDevice(device)));
  chsim::ExactModelSim sim;
  sim.chi = model::nominalChi();
  sim.Ia = device.reflectedInertia();
  sim.q = reference(0.0).q_rad;
  sim.dq = reference(0.0).dq_radps;
  ctrl.reset(sim.q);
  const double dt = 1e-3;
  double e2 = 0.0, q2 = 0.0;
  for (int k = 0; k < 40000; ++k) {
    control::ControlInput in;
    in.t_s = k * dt;
    in.q_rad = sim.q;
    in.dq_radps = sim.dq;
    in.ref = reference(in.t_s);
    const Vec3 tau = ctrl.update(in);
    sim.step(tau, dt);
    if (k > 30000) {
      e2 += (sim.q - reference((k + 1) * dt).q_rad).squaredNorm();
      q2 += sim.q.squaredNorm();
    }
  }
  for (int i : {1, 4})  // MX1R, MX2R (gravity, dominant)
    EXPECT_NEAR(ctrl.identificationEstimate()[i], sim.chi[i], 0.1 * std::abs(sim.chi[i])) << i;
  EXPECT_LT((ctrl.adaptationEstimate() - ctrl.identificationEstimate()).norm(),
            0.2 * ctrl.identificationEstimate().norm());
  EXPECT_LT(std::sqrt(e2 / q2), 0.005);
}

TEST(AdaptiveController, UpdateDoesNotAllocate) {
  AdaptiveController ctrl(control::thesisE1AdaptiveConfig(nominal()));
  ctrl.reset(Vec3::Zero());
  control::ControlInput in;
  in.ref = reference(0.0);
  Vec3 tau = Vec3::Zero();
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 10; ++k) {
    in.t_s = k * 1e-3;
    tau += ctrl.update(in);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(tau.allFinite());
}

TEST(AdaptiveController, RejectsBadGainsNamingTheField) {
  auto cfg = control::thesisE1AdaptiveConfig(nominal());
  cfg.gamma = -1.0;
  try {
    AdaptiveController c(cfg);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gamma"), std::string::npos);
  }
  cfg = control::thesisE1AdaptiveConfig(nominal());
  cfg.kv_Nmsprad[2] = 0.0;
  EXPECT_THROW(AdaptiveController{cfg}, std::invalid_argument);
}
