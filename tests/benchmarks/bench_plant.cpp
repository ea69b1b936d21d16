// Simulated plant speed. Full fidelity: subject A (with a stretch reflex),
// smoothed Coulomb + viscous friction, current-loop lag, one-sample delay,
// saturation, encoder quantization, 40 dB position noise, external torque,
// 10 % parameter perturbation, RK4 with 4 substeps per 1 ms.
//   cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release -DULEL_BUILD_TESTS=OFF
//   cmake --build build/release --target bench_plant
//   build/release/tests/benchmarks/bench_plant --benchmark_counters_tabular=true
// Counters: t_per_eval = CPU time per dynamics evaluation (ODE right-hand side,
// 17 per step); realtime_x = simulated seconds per second of CPU time (Google
// Benchmark rates use CPU time; on the shared, loaded build machine wall time
// was 2-4x longer).
//
// Measured 2026-12-13 on the shared 2-core build machine (load 7-11; run-to-run
// spread 10-25 %, so compare rows of the same run):
//   PlantFixture/Step1ms        1.55-2.3 us / step, 91-135 ns / eval, 435-640x real time
//   StraightforwardStep1ms      2.2-3.06 us / step, 130-180 ns / eval, 327-450x (it got
//                               faster when main's regenerated model::massAndBias landed)
//   PassiveMovement60s          97-134 ms / 60 s (plant + PD + runClosedLoop), 450-615x
// callgrind: ~15.9k instructions per closed-loop cycle, 92 % in Plant::step. Within
// the step (perf, by source line): sin/cos kernels, friction tanh and the 3x3 solve
// ~36 % (the divisions are hot), the closed form M, h ~17-27 %, libm exp ~15 %
// (before the inline exp), RK4 vector arithmetic ~15 %, noise generator ~4 %.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "ulel/control/pd_gravity.hpp"
#include "ulel/model/dynamics.hpp"
#include "ulel/sim/closed_loop.hpp"
#include "ulel/trajectory/thesis_trajectories.hpp"

namespace {
using ulel::Vec3;
using namespace ulel::sim;

PlantConfig fullFidelity() {
  PlantConfig c;
  c.arm = HumanArmConfig::subjectA();
  c.arm->reflex_gain_Nmsprad = Vec3(2.0, 1.0, 0.1);
  c.position_snr_db = 40.0;
  c.parameter_perturbation = 0.1;
  c.external = ExternalTorque::thesis518();
  c.seed = 3;
  return c;
}

class PlantFixture : public benchmark::Fixture {
 public:
  void SetUp(const benchmark::State&) override {
    plant = std::make_unique<Plant>(fullFidelity());
    plant->reset(Vec3(0.3, 0.9, 0.1));
  }
  void TearDown(const benchmark::State&) override { plant.reset(); }
  std::unique_ptr<Plant> plant;
};

BENCHMARK_DEFINE_F(PlantFixture, Step1ms)(benchmark::State& state) {
  const Vec3 G =
      ulel::model::gravityVector(plant->config().device.geometry, plant->trueExoskeletonChi(), Vec3(0.3, 0.9, 0.1));
  long k = 0;
  for (auto _ : state) {
    const double s = std::sin(1e-3 * static_cast<double>(k++));
    plant->step(G + Vec3(5.0 * s, 2.0 * s, 0.1 * s));
    benchmark::DoNotOptimize(plant->state().q_rad.data());
  }
  const double evals = static_cast<double>(plant->dynamicsEvaluationsPerStep());
  state.counters["t_per_eval"] =
      benchmark::Counter(evals, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["realtime_x"] = benchmark::Counter(1e-3, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK_REGISTER_F(PlantFixture, Step1ms);

BENCHMARK_DEFINE_F(PlantFixture, Acceleration)(benchmark::State& state) {
  Vec3 q(0.3, 0.9, 0.1), dq(0.2, -0.1, 0.3);
  const Vec3 tau(10.0, 3.0, 0.2);
  for (auto _ : state) {
    const Vec3 a = plant->acceleration(q, dq, tau, 6.0);
    benchmark::DoNotOptimize(a.data());
    q[0] += 1e-9;
  }
}
BENCHMARK_REGISTER_F(PlantFixture, Acceleration);

void MassAndBias(benchmark::State& state) {
  const auto dev = ulel::model::defaultDeviceConfig();
  Vec3 q(0.3, 0.9, 0.1), dq(0.2, -0.1, 0.3);
  ulel::Mat3 M;
  Vec3 h;
  for (auto _ : state) {
    ulel::model::massAndBias(dev.geometry, dev.chi, q, dq, M, h);
    benchmark::DoNotOptimize(M.data());
    benchmark::DoNotOptimize(h.data());
    q[0] += 1e-9;
  }
}
BENCHMARK(MassAndBias);

// Reference point: a straightforward plant step of the same fidelity written
// directly with the model API (generated massAndBias with its own libm
// trigonometry for every evaluation, libm tanh, model::solveSpd3, no reuse),
// so that the speed-up is measured under the same machine load.
void StraightforwardStep1ms(benchmark::State& state) {
  const PlantConfig c = fullFidelity();
  const auto& geo = c.device.geometry;
  Plant truth(c);  // for the same true parameters
  ulel::Chi chi = truth.trueExoskeletonChi() + truth.armChi();
  chi.segment<6>(13).setZero();
  const ulel::Chi chi_arm = truth.armChi();
  const Vec3 Ia = truth.reflectedInertia(), fc = truth.trueExoskeletonChi().segment<3>(13),
             fv = truth.trueExoskeletonChi().segment<3>(16);
  const HumanArmConfig& arm = *c.arm;
  const double T = c.current_loop_time_constant_s, dt = c.control_period_s, h = dt / c.substeps;
  auto f = [&](const Vec3& q, const Vec3& dq, const Vec3& tau, double t) {
    ulel::Mat3 M;
    Vec3 b;
    ulel::model::massAndBias(geo, chi, q, dq, M, b);
    M.diagonal() += Ia;
    Vec3 rhs = tau + c.external.at(t) - b - arm.stiffness_Nmprad.cwiseProduct(q - arm.neutral_rad) -
               arm.damping_Nmsprad.cwiseProduct(dq);
    for (int i = 0; i < 3; ++i) {
      const double ex = std::abs(dq[i]) - arm.reflex_threshold_radps[i];
      if (ex > 0.0) rhs[i] -= arm.reflex_gain_Nmsprad[i] * ex * (dq[i] > 0 ? 1.0 : -1.0);
      rhs[i] -= fc[i] * std::tanh(dq[i] / c.friction_width_radps) + fv[i] * dq[i];
    }
    return ulel::model::solveSpd3(M, rhs);
  };
  Vec3 q(0.3, 0.9, 0.1), dq = Vec3::Zero(), tau_act = Vec3::Zero(), delayed = Vec3::Zero(), vel = Vec3::Zero();
  Vec3 qm_prev = q;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n01;
  const Vec3 G = ulel::model::gravityVector(geo, truth.trueExoskeletonChi(), q);
  double t = 0.0;
  long k = 0;
  for (auto _ : state) {
    const double s = std::sin(1e-3 * static_cast<double>(k++));
    Vec3 target = delayed;
    delayed = G + Vec3(5.0 * s, 2.0 * s, 0.1 * s);
    for (int i = 0; i < 3; ++i)
      target[i] = std::clamp(target[i], -c.device.joints[i].peak_torque_Nm, c.device.joints[i].peak_torque_Nm);
    for (int j = 0; j < c.substeps; ++j) {  // lag integrated as a state with the RK4
      auto dtau = [&](const Vec3& ta) { return Vec3((target - ta) / T); };
      const Vec3 a1 = f(q, dq, tau_act, t), g1 = dtau(tau_act);
      const Vec3 a2 = f(q + 0.5 * h * dq, dq + 0.5 * h * a1, tau_act + 0.5 * h * g1, t + 0.5 * h),
                 g2 = dtau(tau_act + 0.5 * h * g1);
      const Vec3 a3 = f(q + 0.5 * h * (dq + 0.5 * h * a1), dq + 0.5 * h * a2, tau_act + 0.5 * h * g2, t + 0.5 * h),
                 g3 = dtau(tau_act + 0.5 * h * g2);
      const Vec3 a4 = f(q + h * (dq + 0.5 * h * a2), dq + h * a3, tau_act + h * g3, t + h), g4 = dtau(tau_act + h * g3);
      q += h / 6.0 * (dq + 2.0 * (dq + 0.5 * h * a1) + 2.0 * (dq + 0.5 * h * a2) + (dq + h * a3));
      dq += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
      tau_act += h / 6.0 * (g1 + 2.0 * g2 + 2.0 * g3 + g4);
      t += h;
    }
    // tau_h: arm inverse dynamics at the end state.
    const Vec3 ddq = f(q, dq, tau_act, t);
    const Vec3 tau_h = -ulel::model::inverseDynamics(geo, chi_arm, q, dq, ddq);
    benchmark::DoNotOptimize(tau_h.data());
    Vec3 qm;
    for (int i = 0; i < 3; ++i) {
      const double d = 2.0 * std::numbers::pi / (c.encoder_counts_per_rev * c.device.joints[i].transmission_ratio);
      qm[i] = std::round(q[i] / d) * d + truth.noiseSigma()[i] * n01(rng);
    }
    vel += 0.27 * ((qm - qm_prev) / dt - vel);
    qm_prev = qm;
    benchmark::DoNotOptimize(vel.data());
  }
  state.counters["t_per_eval"] =
      benchmark::Counter(17.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["realtime_x"] = benchmark::Counter(1e-3, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(StraightforwardStep1ms);

// 60 s passive movement (thesis eq. 4.29 from q(0) = [0, pi/2, 0]), plant + PD
// through runClosedLoop, end to end.
void PassiveMovement60s(benchmark::State& state) {
  const PlantConfig c = fullFidelity();
  const ulel::trajectory::Thesis429Trajectory ref;
  ClosedLoopOptions opt;
  opt.duration_s = 60.0;
  opt.metrics_from_s = 10.0;
  long evals = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Plant plant(c);
    plant.reset(Vec3(0.0, std::numbers::pi / 2.0, 0.0));
    ulel::control::PdGravityController pd(ulel::model::NominalModel::fromDevice(c.device));
    state.ResumeTiming();
    const ClosedLoopResult r = runClosedLoop(plant, pd, ref, nullptr, opt);
    benchmark::DoNotOptimize(r.tracking.rte_percent.data());
    evals = r.cycles * plant.dynamicsEvaluationsPerStep();
  }
  state.counters["realtime_x"] = benchmark::Counter(60.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["t_per_eval"] = benchmark::Counter(
      static_cast<double>(evals), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(PassiveMovement60s)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
