// Cost of the closed-form ULEL dynamics against KDL's recursive Newton-Euler on
// the same robot. Each fixture holds 1024 preallocated random states (fixed
// seed, inside and outside the range of motion); the timed loop only calls.
//   cmake -S . -B build/rel -DCMAKE_BUILD_TYPE=Release -DULEL_BUILD_TESTS=OFF
//   cmake --build build/rel -j2 --target bench_dynamics && build/rel/tests/benchmarks/bench_dynamics
#include <benchmark/benchmark.h>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include <memory>
#include <vector>

#include "../core/kdl_reference_model.hpp"
#include "../core/model_test_states.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/model/dynamics.hpp"

namespace {
using ulel::Mat3;
using ulel::Vec3;
namespace model = ulel::model;

constexpr size_t kStates = 1024;  // power of two: index with a mask

class Dynamics : public benchmark::Fixture {
 public:
  void SetUp(const benchmark::State&) override {
    config = model::defaultDeviceConfig();
    Ia = config.reflectedInertia();
    ulel::test::StateSampler sampler(2026);
    states = sampler.mixed(config, static_cast<int>(kStates));
    tau.clear();
    for (const auto& s : states) tau.push_back(model::inverseDynamics(config.geometry, config.chi, s.q, s.dq, s.ddq));
  }
  const ulel::test::JointState& state(size_t i) const { return states[i & (kStates - 1)]; }

  model::DeviceConfig config;
  Vec3 Ia = Vec3::Zero();
  std::vector<ulel::test::JointState> states;
  std::vector<Vec3> tau;
};

BENCHMARK_F(Dynamics, InverseByRegressorTimesChi)(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    const auto& s = state(i++);
    const Vec3 t = model::regressor(config.geometry, s.q, s.dq, s.ddq) * config.chi;
    benchmark::DoNotOptimize(t);
  }
}

BENCHMARK_F(Dynamics, InverseByMCG)(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    const auto& s = state(i++);
    const auto& g = config.geometry;
    const Vec3 t = model::inertiaMatrix(g, config.chi, s.q) * s.ddq +
                   model::coriolisMatrix(g, config.chi, s.q, s.dq) * s.dq + model::gravityVector(g, config.chi, s.q) +
                   model::frictionVector(config.chi, s.dq);
    benchmark::DoNotOptimize(t);
  }
}

BENCHMARK_F(Dynamics, InverseByMassAndBias)(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    const auto& s = state(i++);
    const Vec3 t = model::inverseDynamics(config.geometry, config.chi, s.q, s.dq, s.ddq);
    benchmark::DoNotOptimize(t);
  }
}

BENCHMARK_F(Dynamics, MassAndBias)(benchmark::State& st) {
  size_t i = 0;
  Mat3 M;
  Vec3 h;
  for (auto _ : st) {
    const auto& s = state(i++);
    model::massAndBias(config.geometry, config.chi, s.q, s.dq, M, h);
    benchmark::DoNotOptimize(M);
    benchmark::DoNotOptimize(h);
  }
}

BENCHMARK_F(Dynamics, ForwardDynamicsWithIa)(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    const size_t k = i++ & (kStates - 1);
    const auto& s = states[k];
    const Vec3 a = model::forwardDynamics(config.geometry, config.chi, Ia, s.q, s.dq, tau[k]);
    benchmark::DoNotOptimize(a);
  }
}

BENCHMARK_F(Dynamics, Regressor)(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    const auto& s = state(i++);
    const ulel::Regressor W = model::regressor(config.geometry, s.q, s.dq, s.ddq);
    benchmark::DoNotOptimize(W);
  }
}

BENCHMARK_F(Dynamics, SlotineLiRegressor)(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    const auto& s = state(i++);
    const ulel::Regressor W = model::slotineLiRegressor(config.geometry, s.q, s.dq, s.dq, s.ddq);
    benchmark::DoNotOptimize(W);
  }
}

/// KDL's recursive Newton-Euler on the same robot (standard parameters that
/// group to chi_nom), with the states pre-converted to KDL::JntArray.
class KdlDynamics : public Dynamics {
 public:
  void SetUp(const benchmark::State& st) override {
    Dynamics::SetUp(st);
    chain = ulel::test::makeKdlChain(config.geometry, ulel::test::standardSetFor(config.geometry, config.chi));
    solver = std::make_unique<KDL::ChainIdSolver_RNE>(chain, ulel::test::kdlGravity(config.geometry));
    wrenches.assign(chain.getNrOfSegments(), KDL::Wrench::Zero());
    q.clear();
    dq.clear();
    ddq.clear();
    for (const auto& s : states) {
      q.push_back(ulel::test::toJnt(s.q));
      dq.push_back(ulel::test::toJnt(s.dq));
      ddq.push_back(ulel::test::toJnt(s.ddq));
    }
    out = KDL::JntArray(ulel::kJoints);
  }
  void TearDown(const benchmark::State&) override { solver.reset(); }

  KDL::Chain chain;
  std::unique_ptr<KDL::ChainIdSolver_RNE> solver;
  KDL::Wrenches wrenches;
  std::vector<KDL::JntArray> q, dq, ddq;
  KDL::JntArray out;
};

BENCHMARK_F(KdlDynamics, InverseByKdlRne)(benchmark::State& st) {
  size_t i = 0;
  for (auto _ : st) {
    const size_t k = i++ & (kStates - 1);
    solver->CartToJnt(q[k], dq[k], ddq[k], wrenches, out);
    benchmark::DoNotOptimize(out.data.data());
    benchmark::ClobberMemory();
  }
}

}  // namespace
