// One 1 kHz cycle of the ch. 3 adaptive controller (eqs. 3.10-3.12): Slotine-Li
// regressor, control law, adaptation, and the on-line estimator loop (filtered
// regressor, 19x19 information update and LDL^T solve). Inputs precomputed along
// the E1 motion with a small tracking error, so only update() is timed.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "ulel/control/adaptive_controller.hpp"
#include "ulel/experiments/excitation_trajectories.hpp"
#include "ulel/identify/online_estimator.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/model/dynamics.hpp"

namespace {
using namespace ulel;

class AdaptiveFixture : public benchmark::Fixture {
 public:
  void SetUp(const benchmark::State&) override {
    auto device = model::defaultDeviceConfig();
    device.nominal_model_includes_reflected_inertia = true;
    controller = std::make_unique<control::AdaptiveController>(
        control::thesisE1AdaptiveConfig(model::NominalModel::fromDevice(device), gamma));
    inputs.resize(kInputs);
    for (std::size_t k = 0; k < kInputs; ++k) {
      const double t = static_cast<double>(k) * 1e-3;
      auto& in = inputs[k];
      in.t_s = t;
      in.ref = traj.sample(t);
      in.q_rad = in.ref.q_rad + Vec3::Constant(1e-3 * std::sin(t));
      in.dq_radps = in.ref.dq_radps + Vec3::Constant(1e-3 * std::cos(t));
    }
    controller->reset(inputs[0].q_rad);
  }
  void TearDown(const benchmark::State&) override { controller.reset(); }
  static constexpr std::size_t kInputs = 30000;
  double gamma = 20.0;
  std::vector<control::ControlInput> inputs;
  std::unique_ptr<control::AdaptiveController> controller;
  experiments::E1Trajectory traj;
};

class AdaptiveNoEstFixture : public AdaptiveFixture {
 public:
  void SetUp(const benchmark::State& s) override {
    gamma = 0.0;
    AdaptiveFixture::SetUp(s);
  }
};

}  // namespace

BENCHMARK_F(AdaptiveFixture, CycleWithEstimator)(benchmark::State& state) {
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(controller->update(inputs[k]));
    if (++k == kInputs) k = 0;
  }
}

BENCHMARK_F(AdaptiveNoEstFixture, CycleWithoutEstimator)(benchmark::State& state) {
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(controller->update(inputs[k]));
    if (++k == kInputs) k = 0;
  }
}

// The estimator step alone (eq. 3.3: information update, LDL^T of 19x19, solve).
static void EstimatorUpdate(benchmark::State& state) {
  identify::OnlineEstimator est;
  const model::Geometry geo{};
  const Regressor W = model::regressor(geo, Vec3(0.3, 0.5, 0.1), Vec3(0.1, 0.2, 0.3), Vec3(1, 2, 3));
  const Vec3 tau(1, 2, 3);
  for (auto _ : state) {
    est.update(W, tau, 1e-3);
    benchmark::DoNotOptimize(est.chi());
  }
}
BENCHMARK(EstimatorUpdate);
