// What 40 dB position noise does to the AITSMC on sim::Plant (60 s of the E2 protocol):
// the findings behind the observer-velocity set-up of the 30-minute drift test.
#include <gtest/gtest.h>

#include <numbers>

#include "ulel/control/aitsmc.hpp"
#include "ulel/experiments/thesis_e2.hpp"
#include "ulel/observe/sliding_mode_observer.hpp"
#include "ulel/sim/closed_loop.hpp"
#include "ulel/trajectory/thesis_trajectories.hpp"

namespace {
using namespace ulel;

TEST(AitsmcNoise, EncoderDifferenceVelocityWithFortyDbNoiseBreaksTheThesisGains) {
  // sigma_q = 0.0057 rad differentiated at 1 kHz through the 50 Hz filter is ~ 2 rad/s of
  // velocity noise: |s| stays outside the 0.2 boundary layer, A_hat integrates without
  // bound and the command runs far past the nominal torques.
  experiments::ThesisE2Options o;
  o.plant.position_snr_db = 40.0;
  const auto row = experiments::runThesisE2Trial(experiments::E2Subject::None, o);
  EXPECT_GT(row.a_hat_final.minCoeff(), 100.0);  // noise-free E2: A_hat stays 0
  EXPECT_GT(row.mcv_Nm[0], 85.08);               // beyond the shoulder's nominal torque
}

struct ObserverRun {
  metrics::TrackingSummary tracking;
  control::AitsmcVec a_hat;
};

ObserverRun runWithObserverVelocity(bool model_with_ia) {
  sim::PlantConfig pc;
  pc.position_snr_db = 40.0;
  sim::Plant plant(pc);
  auto device = pc.device;
  device.nominal_model_includes_reflected_inertia = model_with_ia;
  const auto nominal = model::NominalModel::fromDevice(device);
  control::AitsmcController c(
      nominal, model_with_ia ? control::AitsmcGains::withReflectedInertiaModel() : control::AitsmcGains{});
  observe::SlidingModeObserver observer(nominal);
  const Vec3 q0(0.0, std::numbers::pi / 2.0, 0.0);
  plant.reset(q0);
  observer.reset(q0, Vec3::Zero());
  sim::ClosedLoopOptions lo;
  lo.duration_s = 60.0;
  lo.metrics_from_s = 10.0;
  lo.metrics_to_s = 50.0;
  lo.controller_uses_observer_velocity = true;
  const trajectory::Thesis429Trajectory reference;
  const auto r = sim::runClosedLoop(plant, c, reference, &observer, lo);
  return {r.tracking, c.adaptiveBounds()};
}

TEST(AitsmcNoise, ObserverVelocityNeedsTheObserverModelToIncludeIa) {
  // The SMO predicts ddq from its nominal model; with chi_nom alone it predicts exactly
  // the controller's v, so the observer-closed wrist loop sees M_N/M = 1 and
  // lambda_3 h = 3 > 2: it diverges (non-finite RTE).
  const auto bad = runWithObserverVelocity(false);
  EXPECT_FALSE(bad.tracking.rte_percent[2] < 100.0) << bad.tracking.rte_percent[2];
  // With Ia in both models and lambda_3 = 300 the loop tracks through the noise, inside
  // the nominal torques, without adapting (A_hat stays at 0: |s| never leaves the layer).
  const auto good = runWithObserverVelocity(true);
  const Vec3 nominal_torque(85.08, 23.9, 6.72);
  for (int i = 0; i < kJoints; ++i) {
    EXPECT_LT(good.tracking.rte_percent[i], 2.5) << "joint " << i + 1;
    EXPECT_LT(good.tracking.mcv_Nm[i], nominal_torque[i]) << "joint " << i + 1;
  }
  EXPECT_EQ(good.a_hat, control::AitsmcVec::Zero());
}

}  // namespace
