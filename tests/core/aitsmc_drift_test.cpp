// A_hat over a 30-minute session (1.8 M cycles at 1 kHz, lockstep) on the thesis
// trajectory with 40 dB SNR white noise on the measured positions and velocities.
// The adaptation (4.25)/(4.28) is a pure integrator outside the boundary layer, so
// the question is whether noise ever pushes |s| out of it once it has settled.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "aitsmc_test_plant.hpp"
#include "ulel/control/aitsmc.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/observe/sliding_mode_observer.hpp"
#include "ulel/sim/closed_loop.hpp"
#include "ulel/sim/plant.hpp"
#include "ulel/trajectory/thesis_trajectories.hpp"

namespace {
using namespace ulel;
using control::AitsmcVec;

TEST(SlowAitsmcDrift, AdaptiveBoundsStayConstantOverThirtyMinutesWithNoise) {
  constexpr double kDt = 1e-3;
  constexpr long kCycles = 1'800'000;  // 30 min
  constexpr double pi = std::numbers::pi;
  const auto cfg = model::defaultDeviceConfig();
  test_support::ExactPlant plant;  // chi_nom + Ia (the E2 plant without arm)
  plant.geo = cfg.geometry;
  plant.chi = cfg.chi;
  plant.Ia = cfg.reflectedInertia();
  plant.q = Vec3(0.0, pi / 2.0, 0.0);
  plant.dq = Vec3(0.6, -0.6, 0.6);   // s(0) outside the layer so that A_hat adapts first
  const control::AitsmcGains gains;  // thesis gains, chi_nom model without Ia
  control::AitsmcController c(model::NominalModel::fromDevice(cfg), gains);
  // Signal RMS of eq. 4.29: offset^2 + (pi/10)^2/2, and (pi/10 w)^2/2.
  const Vec3 q_rms(std::hypot(pi / 6.0, pi / 10.0 / std::sqrt(2.0)), std::hypot(pi / 6.0, pi / 10.0 / std::sqrt(2.0)),
                   pi / 10.0 / std::sqrt(2.0));
  const Vec3 dq_rms = Vec3(0.5, 0.7, 0.9) * (pi / 10.0 / std::sqrt(2.0));
  auto sensor = test_support::WhiteNoiseSensor::atSnr(40.0, q_rms, dq_rms);
  const trajectory::Thesis429Trajectory traj;

  AitsmcVec a_settled = AitsmcVec::Constant(-1.0);
  long cycles_outside_after_settling = 0;
  double max_s_after_settling = 0.0, max_error_last_minute = 0.0;
  for (long k = 0; k < kCycles; ++k) {
    const double t = static_cast<double>(k) * kDt;
    control::ControlInput in;
    in.t_s = t;
    in.dt_s = kDt;
    in.ref = traj.sample(t);
    sensor.measure(plant.q, plant.dq, in.q_rad, in.dq_radps);
    const Vec3 u = c.update(in);
    ASSERT_TRUE(u.allFinite()) << "t = " << t;
    if (k == 60'000) a_settled = c.adaptiveBounds();  // after 60 s
    if (k >= 60'000) {
      const double sn = c.surface().norm();
      max_s_after_settling = std::max(max_s_after_settling, sn);
      if (sn > gains.delta) ++cycles_outside_after_settling;
    }
    if (k >= kCycles - 60'000)
      max_error_last_minute = std::max(max_error_last_minute, (in.ref.q_rad - plant.q).cwiseAbs().maxCoeff());
    plant.step(u, kDt);
  }
  EXPECT_GT(a_settled.minCoeff(), 0.0);  // it did adapt during the initial reaching phase
  EXPECT_EQ(cycles_outside_after_settling, 0) << "max |s| " << max_s_after_settling;
  EXPECT_EQ(c.adaptiveBounds(), a_settled);  // bit-for-bit: no drift at all
  EXPECT_LT(max_s_after_settling, gains.delta);
  EXPECT_LT(max_error_last_minute, 0.02);  // still tracking after 30 min
  std::printf(
      "A_hat after 60 s = A_hat after 30 min: %s; max|s| %.4f; max|e| last minute %.4f rad\n",
      [&] {
        static char b[160];
        const auto& a = a_settled;
        std::snprintf(b, sizeof b, "%.3f %.3f %.3f %.3f %.3f %.3f %.3f", a[0], a[1], a[2], a[3], a[4], a[5], a[6]);
        return b;
      }(),
      max_s_after_settling, max_error_last_minute);
}

}  // namespace

namespace {
using namespace ulel;

// The same question on sim::Plant with its 40 dB position noise (velocity only from
// the noisy encoder). The encoder-difference velocity is useless to the AITSMC there
// (lambda de amplifies the differentiated noise, |s| leaves the layer and A_hat grows
// until the loop breaks), so the controller takes the sliding mode observer's
// velocity (ch. 5). The observer's model closes the loop too: with chi_nom alone it
// predicts ddq = v exactly, lambda_3 h = 3 > 2 and the wrist diverges; hence the
// nominal model with Ia and the retuned wrist gain (lambda_3 = 300).
TEST(SlowAitsmcDrift, AdaptiveBoundsStayConstantOnThePlantWithNoiseAndObserverVelocity) {
  sim::PlantConfig pc;  // Ia, friction, saturation, lag, delay, encoders
  pc.position_snr_db = 40.0;
  sim::Plant plant(pc);
  auto device = pc.device;
  device.nominal_model_includes_reflected_inertia = true;
  const auto nominal = model::NominalModel::fromDevice(device);
  const auto gains = control::AitsmcGains::withReflectedInertiaModel();
  control::AitsmcController c(nominal, gains);
  observe::SlidingModeObserver observer(nominal);
  const Vec3 q0(0.0, std::numbers::pi / 2.0, 0.0), dq0(0.6, -0.6, 0.6);  // s(0) outside the layer
  plant.reset(q0, dq0);
  observer.reset(q0, dq0);
  const trajectory::Thesis429Trajectory reference;

  AitsmcVec a_settled = AitsmcVec::Constant(-1.0);
  long k = 0, outside_after_settling = 0;
  double max_s_after_settling = 0.0;
  sim::ClosedLoopOptions lo;
  lo.duration_s = 1800.0;
  lo.controller_uses_observer_velocity = true;
  lo.metrics_from_s = 1740.0;  // last minute
  lo.on_cycle = [&](double, const sim::PlantState&, const trajectory::ReferenceSample&, const Vec3&,
                    const observe::ObserverEstimate*) {
    if (k == 60'000) a_settled = c.adaptiveBounds();
    if (k >= 60'000) {
      const double sn = c.surface().norm();
      max_s_after_settling = std::max(max_s_after_settling, sn);
      if (sn > gains.delta) ++outside_after_settling;
    }
    ++k;
  };
  const auto result = sim::runClosedLoop(plant, c, reference, &observer, lo);
  EXPECT_EQ(result.cycles, 1'800'000);
  EXPECT_GT(a_settled.minCoeff(), 0.0);  // adapted during the reaching phase
  EXPECT_EQ(outside_after_settling, 0) << "max |s| " << max_s_after_settling;
  EXPECT_EQ(c.adaptiveBounds(), a_settled);
  const auto& t = result.tracking;
  for (int i = 0; i < kJoints; ++i) {
    EXPECT_LT(t.rte_percent[i], 5.0) << "joint " << i + 1;  // noisy, but tracking after 30 min
    EXPECT_LT(t.mcv_Nm[i], pc.device.joints[static_cast<std::size_t>(i)].nominal_torque_Nm) << "joint " << i + 1;
  }
  std::printf(
      "plant, 40 dB, SMO velocity: max|s| %.4f after 60 s; last-minute RTE %.2f %.2f %.2f %%, MCV %.1f %.1f %.2f\n",
      max_s_after_settling, t.rte_percent[0], t.rte_percent[1], t.rte_percent[2], t.mcv_Nm[0], t.mcv_Nm[1],
      t.mcv_Nm[2]);
}

}  // namespace
