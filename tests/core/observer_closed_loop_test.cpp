// The observer in the loop: PD + gravity on the thesis eq. 4.29 motion with
// subject A on the default-fidelity plant (friction, actuator lag and delay,
// encoder quantization), the controller fed the SMO's velocity estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "ulel/control/pd_gravity.hpp"
#include "ulel/observe/sliding_mode_observer.hpp"
#include "ulel/sim/closed_loop.hpp"
#include "ulel/trajectory/thesis_trajectories.hpp"

namespace {
using ulel::Vec3;
using namespace ulel::sim;
constexpr double kDeg = std::numbers::pi / 180.0;

struct LoopRun {
  ClosedLoopResult result;
  Vec3 est_dq_rms_error = Vec3::Zero();   ///< observer dq^ vs true dq
  Vec3 meas_dq_rms_error = Vec3::Zero();  ///< encoder velocity vs true dq
};

LoopRun runPdWithSmo(bool controller_uses_observer_velocity) {
  PlantConfig c;
  c.arm = HumanArmConfig::subjectA();
  c.friction_width_radps = 0.01;
  Plant plant(c);
  plant.reset(Vec3(0.0, std::numbers::pi / 2.0, 0.0));
  ulel::control::PdGravityController pd(ulel::model::NominalModel::fromDevice(c.device));
  auto nominal = ulel::model::NominalModel::fromDevice(c.device);
  nominal.reflected_inertia_kgm2 = c.device.reflectedInertia();  // the plant has Ia
  ulel::observe::SlidingModeObserverConfig sc;
  sc.friction_width_radps = c.friction_width_radps;
  ulel::observe::SlidingModeObserver smo(nominal, sc);
  ulel::trajectory::Thesis429Trajectory ref;
  ClosedLoopOptions opt;
  opt.duration_s = 20.0;
  opt.metrics_from_s = 5.0;
  opt.controller_uses_observer_velocity = controller_uses_observer_velocity;
  LoopRun run;
  long n = 0;
  opt.on_cycle = [&](double t, const PlantState& s, const ulel::trajectory::ReferenceSample&, const Vec3&,
                     const ulel::observe::ObserverEstimate* est) {
    if (t < 5.0 || est == nullptr) return;
    run.est_dq_rms_error += (est->dq_radps - s.dq_radps).cwiseAbs2();
    run.meas_dq_rms_error += (plant.measurement().dq_radps - s.dq_radps).cwiseAbs2();
    ++n;
  };
  run.result = runClosedLoop(plant, pd, ref, &smo, opt);
  run.est_dq_rms_error = (run.est_dq_rms_error / static_cast<double>(n)).cwiseSqrt();
  run.meas_dq_rms_error = (run.meas_dq_rms_error / static_cast<double>(n)).cwiseSqrt();
  return run;
}

TEST(ObserverClosedLoop, PdRunsOnTheSmoVelocityEstimate) {
  const LoopRun enc = runPdWithSmo(false);
  const LoopRun obs = runPdWithSmo(true);
  std::printf(
      "dq error rms (rad/s): SMO %.2e %.2e %.2e, encoder %.2e %.2e %.2e; max |e| enc %.2f %.2f %.2f deg, "
      "SMO-fed %.2f %.2f %.2f deg; tau_h rms err %.3f %.3f %.3f N.m\n",
      obs.est_dq_rms_error[0], obs.est_dq_rms_error[1], obs.est_dq_rms_error[2], obs.meas_dq_rms_error[0],
      obs.meas_dq_rms_error[1], obs.meas_dq_rms_error[2], enc.result.tracking.max_abs_error_rad[0] / kDeg,
      enc.result.tracking.max_abs_error_rad[1] / kDeg, enc.result.tracking.max_abs_error_rad[2] / kDeg,
      obs.result.tracking.max_abs_error_rad[0] / kDeg, obs.result.tracking.max_abs_error_rad[1] / kDeg,
      obs.result.tracking.max_abs_error_rad[2] / kDeg, obs.result.tau_h_rms_error_Nm[0],
      obs.result.tau_h_rms_error_Nm[1], obs.result.tau_h_rms_error_Nm[2]);
  for (int i = 0; i < 3; ++i) {
    // The estimate is a velocity of the same quality as the 50 Hz-filtered
    // encoder difference, two orders of magnitude below the motion's speed.
    EXPECT_LT(obs.est_dq_rms_error[i], 2.0 * obs.meas_dq_rms_error[i]) << "joint " << i;
    EXPECT_LT(obs.est_dq_rms_error[i], 2e-3) << "joint " << i;
    // Tracking with the estimate matches tracking with the encoder velocity.
    EXPECT_LT(obs.result.tracking.max_abs_error_rad[i], 1.1 * enc.result.tracking.max_abs_error_rad[i] + 0.05 * kDeg)
        << "joint " << i;
  }
}

}  // namespace
