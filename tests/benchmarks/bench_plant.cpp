// Simulated plant speed. Full fidelity: subject A (with a stretch reflex),
// smoothed Coulomb + viscous friction, current-loop lag, one-sample delay,
// saturation, encoder quantization, 40 dB position noise, external torque,
// 10 % parameter perturbation, RK4 with 4 substeps per 1 ms.
//   bench_plant --benchmark_counters_tabular=true
// Counters: ns_per_eval = wall time per dynamics evaluation (ODE right-hand
// side); realtime_x = simulated seconds per wall-clock second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>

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
  state.counters["ns_per_eval"] =
      benchmark::Counter(evals * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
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
  state.counters["ns_per_eval"] = benchmark::Counter(
      static_cast<double>(evals) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(PassiveMovement60s)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
