// Lockstep closed loop: PD + gravity on the thesis eq. 4.29 motion with subject A.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "ulel/control/pd_gravity.hpp"
#include "ulel/model/dynamics.hpp"
#include "ulel/sim/closed_loop.hpp"
#include "ulel/trajectory/thesis_trajectories.hpp"

namespace {
using ulel::Vec3;
using namespace ulel::sim;
constexpr double kDeg = std::numbers::pi / 180.0;

TEST(SimClosedLoop, PdTracksThesis429WithSubjectA) {
  PlantConfig c;  // default fidelity: friction, lag, delay, saturation, quantization
  c.arm = HumanArmConfig::subjectA();
  Plant plant(c);
  plant.reset(Vec3(0.0, std::numbers::pi / 2.0, 0.0));  // thesis q(0)
  ulel::control::PdGravityController pd(ulel::model::NominalModel::fromDevice(c.device));
  ulel::trajectory::Thesis429Trajectory ref;
  ClosedLoopOptions opt;
  opt.duration_s = 50.0;
  opt.metrics_from_s = 10.0;
  opt.metrics_to_s = 50.0;
  double max_u_early = 0.0;
  opt.on_cycle = [&](double t, const PlantState&, const ulel::trajectory::ReferenceSample&, const Vec3& u,
                     const ulel::observe::ObserverEstimate* est) {
    EXPECT_EQ(est, nullptr);
    if (t < 0.01) max_u_early = std::max(max_u_early, u.cwiseAbs().maxCoeff());
  };
  const ClosedLoopResult r = runClosedLoop(plant, pd, ref, nullptr, opt);
  EXPECT_EQ(r.cycles, 50000);
  EXPECT_NEAR(static_cast<double>(r.tracking.samples), 40000.0, 1.0);
  std::printf("PD subject A: max |e| = %.3f %.3f %.3f deg, RTE = %.2f %.2f %.2f %%, MCV = %.2f %.2f %.2f N.m\n",
              r.tracking.max_abs_error_rad[0] / kDeg, r.tracking.max_abs_error_rad[1] / kDeg,
              r.tracking.max_abs_error_rad[2] / kDeg, r.tracking.rte_percent[0], r.tracking.rte_percent[1],
              r.tracking.rte_percent[2], r.tracking.mcv_Nm[0], r.tracking.mcv_Nm[1], r.tracking.mcv_Nm[2]);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(r.tracking.max_abs_error_rad[i], 3.0 * kDeg) << "joint " << i;
    EXPECT_GT(r.tracking.max_abs_error_rad[i], 0.0);
    EXPECT_LT(r.tracking.mcv_Nm[i], c.device.joints[static_cast<std::size_t>(i)].peak_torque_Nm);
  }
  EXPECT_GT(max_u_early, 50.0);  // the initial error q_d(0) - q(0) is large: the loop did act
  EXPECT_EQ(r.tau_h_rms_error_Nm, Vec3::Zero());
}

TEST(SimClosedLoop, PdStaysBoundedAtFullFidelity) {
  // Everything on: 40 dB position noise (whose encoder-difference velocity the PD
  // differentiates), 10 % parameter perturbation, reflex, external torque.
  PlantConfig c;
  c.arm = HumanArmConfig::subjectB();
  c.arm->reflex_gain_Nmsprad = Vec3(2.0, 1.0, 0.1);
  c.position_snr_db = 40.0;
  c.parameter_perturbation = 0.1;
  c.external = ExternalTorque::thesis518();
  c.seed = 99;
  Plant plant(c);
  plant.reset(Vec3(0.0, std::numbers::pi / 2.0, 0.0));
  ulel::control::PdGravityController pd(ulel::model::NominalModel::fromDevice(c.device));
  ulel::trajectory::Thesis429Trajectory ref;
  ClosedLoopOptions opt;
  opt.duration_s = 30.0;
  opt.metrics_from_s = 10.0;
  const ClosedLoopResult r = runClosedLoop(plant, pd, ref, nullptr, opt);
  std::printf("PD full fidelity, subject B: max |e| = %.3f %.3f %.3f deg, MCV = %.2f %.2f %.2f N.m\n",
              r.tracking.max_abs_error_rad[0] / kDeg, r.tracking.max_abs_error_rad[1] / kDeg,
              r.tracking.max_abs_error_rad[2] / kDeg, r.tracking.mcv_Nm[0], r.tracking.mcv_Nm[1], r.tracking.mcv_Nm[2]);
  for (int i = 0; i < 3; ++i) EXPECT_LT(r.tracking.max_abs_error_rad[i], 6.0 * kDeg) << "joint " << i;
  EXPECT_TRUE(plant.state().q_rad.allFinite());
}

// An "observer" that reports the truth one cycle late lets the runner's tau_h
// bookkeeping be checked: its error is the change of tau_h over one period.
class TruthObserver final : public ulel::observe::InteractionObserver {
 public:
  explicit TruthObserver(const Plant& p) : plant_(p) {}
  void reset(const Vec3& q0, const Vec3& dq0) noexcept override {
    est_.q_rad = q0;
    est_.dq_radps = dq0;
    est_.tau_h_Nm = plant_.state().tau_h_Nm;
    ++resets;
  }
  const ulel::observe::ObserverEstimate& update(const ulel::observe::ObserverInput& in) noexcept override {
    est_.q_rad = in.q_rad;
    est_.dq_radps = in.dq_radps;
    est_.tau_h_Nm = plant_.state().tau_h_Nm + Vec3(0.1, -0.2, 0.0);  // a known bias
    return est_;
  }
  const ulel::observe::ObserverEstimate& estimate() const noexcept override { return est_; }
  const char* name() const noexcept override { return "truth"; }
  int resets = 0;

 private:
  const Plant& plant_;
  ulel::observe::ObserverEstimate est_;
};

TEST(SimClosedLoop, ObserverErrorIsMeasuredAgainstPlantTauH) {
  PlantConfig c;
  c.arm = HumanArmConfig::subjectB();
  Plant plant(c);
  plant.reset(Vec3(0.5, 0.6, 0.0));
  ulel::control::PdGravityController pd(ulel::model::NominalModel::fromDevice(c.device));
  ulel::trajectory::Thesis429Trajectory ref;
  TruthObserver obs(plant);
  ClosedLoopOptions opt;
  opt.duration_s = 2.0;
  const ClosedLoopResult r = runClosedLoop(plant, pd, ref, &obs, opt);
  EXPECT_EQ(obs.resets, 1);
  EXPECT_NEAR(r.tau_h_rms_error_Nm[0], 0.1, 1e-12);
  EXPECT_NEAR(r.tau_h_rms_error_Nm[1], 0.2, 1e-12);
  EXPECT_NEAR(r.tau_h_peak_error_Nm[1], 0.2, 1e-12);
}

TEST(SimClosedLoop, PdControllerIsGravityCompensationAtTheReference) {
  const auto dev = ulel::model::defaultDeviceConfig();
  ulel::control::PdGravityController pd(ulel::model::NominalModel::fromDevice(dev));
  EXPECT_STREQ(pd.name(), "pd");
  ulel::control::ControlInput in;
  in.q_rad = Vec3(0.4, 0.7, 0.1);
  in.ref.q_rad = in.q_rad;
  EXPECT_LT((pd.update(in) - ulel::model::gravityVector(dev.geometry, dev.chi, in.q_rad)).norm(), 1e-12);
  in.ref.q_rad += Vec3(0.01, 0.02, 0.03);
  in.ref.dq_radps = Vec3(0.1, 0.0, -0.1);
  const Vec3 expected = ulel::model::gravityVector(dev.geometry, dev.chi, in.q_rad) +
                        Vec3(400 * 0.01 + 40 * 0.1, 200 * 0.02, 30 * 0.03 - 2 * 0.1);
  Eigen::internal::set_is_malloc_allowed(false);
  const Vec3 u = pd.update(in);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_LT((u - expected).norm(), 1e-12);
}

}  // namespace
