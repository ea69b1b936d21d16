// One 1 kHz AITSMC cycle (update: surface, psi, nominal M_N and H_N, law, adaptation)
// on the thesis trajectory, fed with precomputed measurements near the reference
// (inside the boundary layer, the steady-state branch).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "ulel/control/aitsmc.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/observe/sliding_mode_observer.hpp"
#include "ulel/trajectory/thesis_trajectories.hpp"

namespace {
using namespace ulel;

class AitsmcFixture : public benchmark::Fixture {
 public:
  void SetUp(const benchmark::State&) override {
    controller = std::make_unique<control::AitsmcController>(
        model::NominalModel::fromDevice(model::defaultDeviceConfig()), control::AitsmcGains{});
    // Inputs precomputed so that only update() is timed: one period of eq. 4.29 at 1 kHz
    // with a small tracking error.
    inputs.resize(kInputs);
    for (std::size_t k = 0; k < kInputs; ++k) {
      const double t = static_cast<double>(k) * 1e-3;
      auto& in = inputs[k];
      in.t_s = t;
      in.ref = traj.sample(t);
      in.q_rad = in.ref.q_rad + Vec3::Constant(1e-3 * std::sin(t));
      in.dq_radps = in.ref.dq_radps + Vec3::Constant(1e-3 * std::cos(t));
    }
  }
  static constexpr std::size_t kInputs = 14000;
  std::vector<control::ControlInput> inputs;
  void TearDown(const benchmark::State&) override { controller.reset(); }
  std::unique_ptr<control::AitsmcController> controller;
  trajectory::Thesis429Trajectory traj;
};

BENCHMARK_F(AitsmcFixture, Update)(benchmark::State& state) {
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& in = inputs[k];
    k = (k + 1) % kInputs;
    Vec3 u = controller->update(in);
    benchmark::DoNotOptimize(u);
  }
}

// One 1 kHz cycle of AITSMC fed by the sliding mode observer's velocity (ch. 5): the
// observer update on the measured position and last torque, then the controller.
class AitsmcObserverFixture : public AitsmcFixture {
 public:
  void SetUp(const benchmark::State& st) override {
    AitsmcFixture::SetUp(st);
    observer =
        std::make_unique<observe::SlidingModeObserver>(model::NominalModel::fromDevice(model::defaultDeviceConfig()));
    observer->reset(inputs[0].q_rad, inputs[0].dq_radps);
  }
  void TearDown(const benchmark::State& st) override {
    observer.reset();
    AitsmcFixture::TearDown(st);
  }
  std::unique_ptr<observe::SlidingModeObserver> observer;
};

BENCHMARK_F(AitsmcObserverFixture, ObserverThenUpdate)(benchmark::State& state) {
  std::size_t k = 0;
  Vec3 u = Vec3::Zero();
  for (auto _ : state) {
    control::ControlInput in = inputs[k];
    k = (k + 1) % kInputs;
    observe::ObserverInput oi;
    oi.q_rad = in.q_rad;
    oi.tau_cmd_Nm = u;
    const auto& est = observer->update(oi);
    in.dq_radps = est.dq_radps;
    u = controller->update(in);
    benchmark::DoNotOptimize(u);
  }
}

}  // namespace
