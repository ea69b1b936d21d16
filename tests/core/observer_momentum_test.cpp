// De Luca's generalized-momentum observer: on an exact model the residual is
// tau_h through K_O / (s + K_O); checked against that closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "observer_test_support.hpp"
#include "ulel/observe/momentum_observer.hpp"

namespace {
using ulel::Vec3;
using ulel::observe::MomentumObserver;
using ulel::observe::MomentumObserverConfig;
namespace t = ulel::test;

MomentumObserverConfig exactConfig() {
  MomentumObserverConfig c;
  c.friction_width_radps = t::kFrictionWidth;
  return c;
}

TEST(ObserverMomentum, StepResponseIsFirstOrderWithBandwidthKo) {
  const auto m = t::exactNominalModel();
  MomentumObserver mo(m, exactConfig());  // K_O = 20 1/s
  const auto tr = t::runExact(m, mo, 3.0, t::constantExternalTorque, t::kFrictionWidth);
  const Vec3 step(1.0, -0.5, 0.05);
  // The torque switches at t = 1 s (held from the step starting at t = 1).
  for (double dt : {0.05, 0.1, 0.2}) {
    const auto k = static_cast<std::size_t>(std::lround((1.0 + dt) / 1e-3)) - 1;
    const double expected = 1.0 - std::exp(-20.0 * (tr.t_s[k] - 1.0));
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(tr.tau_hat_Nm[k][i] / step[i], expected, 0.02) << "t = " << tr.t_s[k] << " joint " << i;
    }
  }
  Vec3 rms, peak;
  t::windowErrors(tr, 2.0, 3.0, rms, peak);
  for (int i = 0; i < 3; ++i) EXPECT_LT(peak[i], 0.01 * std::abs(step[i])) << "joint " << i;
}

TEST(ObserverMomentum, SinusoidErrorMatchesFirstOrderLowPass) {
  const auto m = t::exactNominalModel();
  MomentumObserver mo(m, exactConfig());
  const auto tr = t::runExact(m, mo, 20.0, t::thesisExternalTorque, t::kFrictionWidth);
  Vec3 rms, peak;
  t::windowErrors(tr, 6.0, 20.0, rms, peak);
  // |1 - K/(jw + K)| = w / sqrt(w² + K²) at w = 1 rad/s, K = 20 1/s.
  const double ratio = 1.0 / std::sqrt(1.0 + 400.0);
  const Vec3 amp(3.0, 2.0, 0.1);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(rms[i], amp[i] * ratio / std::sqrt(2.0), 0.1 * amp[i] * ratio) << "joint " << i;
  }
}

TEST(ObserverMomentum, UpdateDoesNotAllocateAndPassesMeasurementsThrough) {
  MomentumObserver mo(t::exactNominalModel(), exactConfig());
  ulel::observe::ObserverInput in;
  in.q_rad = Vec3(0.1, 0.5, -0.2);
  in.dq_radps = Vec3(0.2, -0.1, 0.3);
  in.tau_cmd_Nm = Vec3(1.0, 2.0, 0.1);
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 10; ++k) mo.update(in);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(mo.estimate().q_rad, in.q_rad);
  EXPECT_EQ(mo.estimate().dq_radps, in.dq_radps);
}

TEST(ObserverMomentum, ResetClearsTheResidual) {
  const auto m = t::exactNominalModel();
  MomentumObserver mo(m, exactConfig());
  const auto first = t::runExact(m, mo, 3.0, t::constantExternalTorque, t::kFrictionWidth);
  ASSERT_GT(mo.estimate().tau_h_Nm.norm(), 0.5);
  mo.reset(Vec3(0.3, 0.6, 0.0), Vec3(0.5, 0.0, 0.0));
  EXPECT_EQ(mo.estimate().tau_h_Nm, Vec3::Zero());
  const auto second = t::runExact(m, mo, 3.0, t::constantExternalTorque, t::kFrictionWidth);
  EXPECT_EQ(first.tau_hat_Nm.back(), second.tau_hat_Nm.back());
}

TEST(ObserverMomentum, InvalidGainIsRejected) {
  MomentumObserverConfig c;
  c.gain_per_s[1] = 0.0;
  EXPECT_THROW(MomentumObserver(t::exactNominalModel(), c), std::invalid_argument);
}

}  // namespace
