// A protocol trajectory planned from where the arm is, tracked in closed loop by
// the simulated plant (subject A, default fidelity) under PD + gravity: no start
// transient (erratum 7: the reference starts at the arm's pose), and the arm
// stays inside the limit switches for the whole session.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_prescriptions.hpp"
#include "ulel/control/pd_gravity.hpp"
#include "ulel/protocols/trajectory.hpp"
#include "ulel/sim/closed_loop.hpp"

namespace ulel::protocols {
namespace {
using test::kDeg;

TEST(ProtocolClosedLoop, PdTracksAProtocolFromAnArbitraryStartWithoutTransient) {
  sim::PlantConfig c;
  c.arm = sim::HumanArmConfig::subjectA();
  sim::Plant plant(c);
  const Vec3 start(3.0 * kDeg, 100.0 * kDeg, -20.0 * kDeg);
  plant.reset(start);
  const Prescription p = test::sequentialAll();
  const ProtocolTrajectory traj(p, start, c.device);
  control::PdGravityController pd(model::NominalModel::fromDevice(c.device));

  sim::ClosedLoopOptions opt;
  opt.duration_s = traj.duration() + 1.0;
  double max_error_first_second = 0.0;
  Vec3 q_lo = start, q_hi = start;
  opt.on_cycle = [&](double t, const sim::PlantState& s, const trajectory::ReferenceSample& ref, const Vec3&,
                     const observe::ObserverEstimate*) {
    if (t < 1.0) max_error_first_second = std::max(max_error_first_second, (ref.q_rad - s.q_rad).cwiseAbs().maxCoeff());
    q_lo = q_lo.cwiseMin(s.q_rad);
    q_hi = q_hi.cwiseMax(s.q_rad);
  };
  const sim::ClosedLoopResult r = sim::runClosedLoop(plant, pd, traj, nullptr, opt);
  std::printf("protocol, PD, subject A: max |e| = %.3f %.3f %.3f deg over %.1f s, first second %.3f deg\n",
              r.tracking.max_abs_error_rad[0] / kDeg, r.tracking.max_abs_error_rad[1] / kDeg,
              r.tracking.max_abs_error_rad[2] / kDeg, traj.duration(), max_error_first_second / kDeg);
  // Starting where the arm is: no initial error to correct (eq. 4.29 as printed starts 40° off at the elbow).
  EXPECT_LT(max_error_first_second, 1.0 * kDeg);
  for (int i = 0; i < kJoints; ++i) {
    const auto& spec = c.device.joints[static_cast<size_t>(i)];
    EXPECT_LT(r.tracking.max_abs_error_rad[i], 3.0 * kDeg) << jointName(i);
    EXPECT_GE(q_lo[i], spec.q_min_rad) << jointName(i);
    EXPECT_LE(q_hi[i], spec.q_max_rad) << jointName(i);
  }
  EXPECT_LT((plant.state().q_rad - p.rest_pose_rad).cwiseAbs().maxCoeff(), 3.0 * kDeg);
}

}  // namespace
}  // namespace ulel::protocols
