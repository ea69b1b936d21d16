// Third-order sliding mode observer (thesis ch. 5, erratum 8) on the exact-model
// simulation: convergence, the thesis acceptance targets, the discretization
// comparison, RT safety and reset.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "observer_test_support.hpp"
#include "ulel/observe/sliding_mode_observer.hpp"

namespace {
using ulel::Vec3;
using ulel::observe::SlidingModeObserver;
using ulel::observe::SlidingModeObserverConfig;
using ulel::observe::SmoDiscretization;
namespace t = ulel::test;

SlidingModeObserverConfig exactConfig(SmoDiscretization d = SmoDiscretization::ImplicitTaylor) {
  SlidingModeObserverConfig c;
  c.discretization = d;
  c.friction_width_radps = t::kFrictionWidth;
  return c;
}

TEST(ObserverSmo, GainsFollowEquation516) {
  const SlidingModeObserver smo(t::exactNominalModel());
  // xi = 100: K1 = 3 * 100^(1/3), K2 = 1.5 * 10, K3 = 1.1 * 100.
  EXPECT_NEAR(smo.gainK1()[0], 3.0 * 4.641588833612779, 1e-12);
  EXPECT_NEAR(smo.gainK2()[1], 15.0, 1e-12);
  EXPECT_NEAR(smo.gainK3()[2], 110.0, 1e-12);
}

TEST(ObserverSmo, InvalidConfigurationIsRejected) {
  SlidingModeObserverConfig c;
  c.xi_bar[1] = 0.0;
  EXPECT_THROW(SlidingModeObserver(t::exactNominalModel(), c), std::invalid_argument);
  c = {};
  c.euler_substeps = 0;
  EXPECT_THROW(SlidingModeObserver(t::exactNominalModel(), c), std::invalid_argument);
  c = {};
  c.friction_width_radps = -1.0;
  EXPECT_THROW(SlidingModeObserver(t::exactNominalModel(), c), std::invalid_argument);
  c = {};
  c.boundary_layer_rad[0] = -1e-3;
  EXPECT_THROW(SlidingModeObserver(t::exactNominalModel(), c), std::invalid_argument);
}

TEST(ObserverSmo, ConvergesToConstantExternalTorque) {
  const auto m = t::exactNominalModel();
  SlidingModeObserver smo(m, exactConfig());
  const auto tr = t::runExact(m, smo, 6.0, t::constantExternalTorque, t::kFrictionWidth);
  Vec3 rms, peak;
  t::windowErrors(tr, 2.0, 6.0, rms, peak);
  // Within 1 % of each joint's step one second after it.
  const Vec3 step(1.0, 0.5, 0.05);
  for (int i = 0; i < 2; ++i) EXPECT_LT(peak[i], 0.01 * step[i]) << "joint " << i;
  // The wrist's smooth Coulomb band (Fc3 / width = 33 N·m·s/rad) turns tiny
  // velocity errors at its reversals into short torque spikes: RMS and a looser peak.
  EXPECT_LT(rms[2], 0.01 * step[2]);
  EXPECT_LT(peak[2], 0.2 * step[2]);
}

TEST(ObserverSmo, ThesisTorqueNoiseFreeBelowFivePercentOfAmplitude) {
  const auto m = t::exactNominalModel();
  SlidingModeObserver smo(m, exactConfig());
  const auto tr = t::runExact(m, smo, 30.0, t::thesisExternalTorque, t::kFrictionWidth);
  Vec3 rms, peak;
  t::windowErrors(tr, 6.0, 30.0, rms, peak);
  EXPECT_LT(rms[0], 0.05 * 3.0);
  EXPECT_LT(rms[1], 0.05 * 2.0);
  EXPECT_LT(rms[2], 0.05 * 0.1);
  // The velocity estimate is usable by a controller: error far below the motion's speed.
  double dq_err = 0.0;
  for (std::size_t k = 6000; k < tr.t_s.size(); ++k) {
    dq_err = std::max(dq_err, (tr.dq_hat_radps[k] - tr.dq_true_radps[k]).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(dq_err, 1e-2);
}

TEST(ObserverSmoDiscretization, ImplicitChattersLessAndTracksBetterThanExplicitEuler) {
  const auto m = t::exactNominalModel();
  SlidingModeObserver implicit_smo(m, exactConfig(SmoDiscretization::ImplicitTaylor));
  SlidingModeObserver explicit_smo(m, exactConfig(SmoDiscretization::ExplicitEuler));
  const auto ti = t::runExact(m, implicit_smo, 12.0, t::thesisExternalTorque, t::kFrictionWidth);
  const auto te = t::runExact(m, explicit_smo, 12.0, t::thesisExternalTorque, t::kFrictionWidth);
  const Vec3 inc_i = t::incrementRms(ti, 6.0, 12.0);
  const Vec3 inc_e = t::incrementRms(te, 6.0, 12.0);
  // The true torque changes by at most 3 N·m/s * 1 ms = 3e-3 N·m per step; the
  // explicit sign term moves the estimate by h M_ii K3 (0.48 N·m at the shoulder).
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(inc_i[i], 0.1 * inc_e[i]) << "joint " << i;
    EXPECT_LT(inc_i[i], 5e-3) << "joint " << i;
  }
  Vec3 rms_i, rms_e, peak;
  t::windowErrors(ti, 6.0, 12.0, rms_i, peak);
  t::windowErrors(te, 6.0, 12.0, rms_e, peak);
  for (int i = 0; i < 2; ++i) EXPECT_LT(rms_i[i], 0.2 * rms_e[i]) << "joint " << i;
}

TEST(ObserverSmoDiscretization, EulerSubstepsReduceChattering) {
  const auto m = t::exactNominalModel();
  auto c1 = exactConfig(SmoDiscretization::ExplicitEuler);
  auto c8 = c1;
  c8.euler_substeps = 8;
  SlidingModeObserver s1(m, c1), s8(m, c8);
  const Vec3 inc1 = t::incrementRms(t::runExact(m, s1, 8.0, t::thesisExternalTorque, t::kFrictionWidth), 6.0, 8.0);
  const Vec3 inc8 = t::incrementRms(t::runExact(m, s8, 8.0, t::thesisExternalTorque, t::kFrictionWidth), 6.0, 8.0);
  EXPECT_LT(inc8[0], 0.5 * inc1[0]);
}

/// Shoulder RMS torque error over 6-15 s with white noise of sigma on the positions.
double shoulderErrorWithPositionNoise(const SlidingModeObserverConfig& c, double sigma) {
  const auto m = t::exactNominalModel();
  SlidingModeObserver smo(m, c);
  t::ExactModelSim sim(m, t::kFrictionWidth);
  smo.reset(sim.q, sim.dq);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, sigma);
  double acc = 0.0;
  long n = 0;
  for (int k = 0; k < 15000; ++k) {
    const double tt = 1e-3 * k;
    const Vec3 u = t::thesisOpenLoopCommand(tt);
    const Vec3 ext = t::thesisExternalTorque(tt);
    sim.step(u, ext, 1e-3);
    ulel::observe::ObserverInput in;
    in.q_rad = sim.q + Vec3(normal(rng), normal(rng), normal(rng));
    in.tau_cmd_Nm = u;
    const auto& e = smo.update(in);
    if (tt >= 6.0) {
      acc += std::pow(e.tau_h_Nm[0] - ext[0], 2);
      ++n;
    }
  }
  return std::sqrt(acc / static_cast<double>(n));
}

TEST(ObserverSmo, BoundaryLayerTradesExactnessForNoiseSensitivity) {
  const double sigma = 3.5e-4;  // E3's 40 dB shoulder noise
  auto plain = exactConfig();
  auto layered = plain;
  layered.boundary_layer_rad = Vec3::Constant(3.0 * sigma);
  EXPECT_LT(shoulderErrorWithPositionNoise(layered, sigma), 0.5 * shoulderErrorWithPositionNoise(plain, sigma));
  // The price: inside the layer the corrections are linear (finite bandwidth),
  // so noise-free the estimate is no longer exact, but it stays close.
  const auto m = t::exactNominalModel();
  SlidingModeObserver smo_layered(m, layered), smo_plain(m, plain);
  Vec3 rms_layered, rms_plain, peak;
  t::windowErrors(t::runExact(m, smo_layered, 15.0, t::thesisExternalTorque, t::kFrictionWidth), 6.0, 15.0, rms_layered,
                  peak);
  t::windowErrors(t::runExact(m, smo_plain, 15.0, t::thesisExternalTorque, t::kFrictionWidth), 6.0, 15.0, rms_plain,
                  peak);
  EXPECT_GT(rms_layered[0], rms_plain[0]);
  EXPECT_LT(rms_layered[0], 0.15 * 3.0);
  EXPECT_LT(rms_layered[1], 0.15 * 2.0);
}

TEST(ObserverSmo, UpdateDoesNotAllocate) {
  const auto m = t::exactNominalModel();
  for (auto d : {SmoDiscretization::ImplicitTaylor, SmoDiscretization::ExplicitEuler}) {
    auto c = exactConfig(d);
    c.boundary_layer_rad = Vec3::Constant(1e-3);
    SlidingModeObserver smo(m, c);
    ulel::observe::ObserverInput in;
    in.q_rad = Vec3(0.1, 0.5, -0.2);
    in.tau_cmd_Nm = Vec3(1.0, 2.0, 0.1);
    Eigen::internal::set_is_malloc_allowed(false);
    for (int k = 0; k < 10; ++k) smo.update(in);
    Eigen::internal::set_is_malloc_allowed(true);
    EXPECT_TRUE(smo.estimate().tau_h_Nm.allFinite());
  }
}

TEST(ObserverSmo, ResetRestartsFromTheGivenStateAndRepeatsTheRun) {
  const auto m = t::exactNominalModel();
  SlidingModeObserver smo(m, exactConfig());
  const auto first = t::runExact(m, smo, 7.0, t::thesisExternalTorque, t::kFrictionWidth);
  smo.reset(Vec3(0.2, 0.4, 0.0), Vec3(0.1, 0.0, 0.0));
  EXPECT_EQ(smo.estimate().q_rad, Vec3(0.2, 0.4, 0.0));
  EXPECT_EQ(smo.estimate().dq_radps, Vec3(0.1, 0.0, 0.0));
  EXPECT_EQ(smo.estimate().tau_h_Nm, Vec3::Zero());
  const auto second = t::runExact(m, smo, 7.0, t::thesisExternalTorque, t::kFrictionWidth);  // resets to 0 again
  EXPECT_EQ(first.tau_hat_Nm.back(), second.tau_hat_Nm.back());
}

TEST(ObserverSmo, NonPositiveStepIsIgnored) {
  SlidingModeObserver smo(t::exactNominalModel());
  ulel::observe::ObserverInput in;
  in.dt_s = 0.0;
  in.q_rad = Vec3(1.0, 1.0, 1.0);
  smo.update(in);
  EXPECT_EQ(smo.estimate().q_rad, Vec3::Zero());
}

}  // namespace
