// Wake-up latency of the session engine's wall-clock loop beside a bare
// clock_nanosleep loop, in the same run, ~3 s each at 1 kHz on absolute
// CLOCK_MONOTONIC deadlines (both try SCHED_FIFO; the counters say whether it
// was granted). Plus the lockstep engine's compute time per cycle.
//   build/release/tests/benchmarks/bench_session_loop
#include <benchmark/benchmark.h>
#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <cmath>
#include <thread>

#include "ulel/control/pd_gravity.hpp"
#include "ulel/hardware/simulated_robot.hpp"
#include "ulel/session/latency_histogram.hpp"
#include "ulel/session/recorder.hpp"
#include "ulel/session/session_engine.hpp"

namespace {

using namespace ulel;
using namespace ulel::session;

constexpr double kSeconds = 3.0;
const Vec3 kStart(0.3, 1.0, 0.0);

class NullSink final : public SessionSink {
 public:
  void writeSamples(const TelemetrySample*, std::size_t n) override { samples += n; }
  void writeEvent(const SessionEvent&) override {}
  void commit() override {}
  void finish(const SessionSummary&) override {}
  std::size_t samples = 0;
};

/// A slow cosine about the start pose, whole periods, kSeconds long.
class Cosine final : public trajectory::ReferenceTrajectory {
 public:
  trajectory::ReferenceSample sample(double t) const noexcept override {
    t = std::fmin(std::fmax(t, 0.0), kSeconds);
    const double w = 2.0 * 3.141592653589793 / kSeconds;
    trajectory::ReferenceSample s;
    s.q_rad = kStart + Vec3(0.05, 0.1, 0.05) * (1.0 - std::cos(w * t));
    s.dq_radps = Vec3(0.05, 0.1, 0.05) * w * std::sin(w * t);
    s.ddq_radps2 = Vec3(0.05, 0.1, 0.05) * w * w * std::cos(w * t);
    return s;
  }
  double duration() const noexcept override { return kSeconds; }
};

void report(benchmark::State& state, const LatencyHistogram& h, const char* prefix) {
  const std::string p(prefix);
  state.counters[p + "lat_p50_us"] = h.percentile(0.5);
  state.counters[p + "lat_p99_us"] = h.percentile(0.99);
  state.counters[p + "lat_p999_us"] = h.percentile(0.999);
  state.counters[p + "lat_max_us"] = h.max();
}

void BM_BareClockNanosleepLoop(benchmark::State& state) {
  for (auto _ : state) {
    LatencyHistogram latency;
    bool realtime = false;
    std::thread t([&] {
      sched_param sp{};
      sp.sched_priority = 80;
      realtime = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0;
      timespec next{};
      clock_gettime(CLOCK_MONOTONIC, &next);
      const int cycles = static_cast<int>(kSeconds * 1000.0);
      for (int i = 0; i < cycles; ++i) {
        next.tv_nsec += 1000000;
        if (next.tv_nsec >= 1000000000) {
          next.tv_nsec -= 1000000000;
          ++next.tv_sec;
        }
        clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
        timespec now{};
        clock_gettime(CLOCK_MONOTONIC, &now);
        latency.record(1e6 * static_cast<double>(now.tv_sec - next.tv_sec) +
                       1e-3 * static_cast<double>(now.tv_nsec - next.tv_nsec));
      }
    });
    t.join();
    report(state, latency, "bare_");
    state.counters["cycles"] = static_cast<double>(latency.count());
    state.counters["sched_fifo"] = realtime ? 1.0 : 0.0;
  }
}
BENCHMARK(BM_BareClockNanosleepLoop)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_SessionEngineWallClock(benchmark::State& state) {
  for (auto _ : state) {
    hardware::SimulatedRobotConfig rc;
    rc.q0_rad = kStart;
    hardware::SimulatedRobot robot(rc);
    control::PdGravityController controller(model::NominalModel::fromDevice(model::defaultDeviceConfig()));
    Cosine traj;
    SessionPlan plan;
    plan.reference = &traj;
    plan.ramp_in_end_s = 0.5;
    plan.exercise_end_s = kSeconds - 0.5;
    plan.rest_pose_rad = kStart;
    SafetyConfig safety = SafetyConfig::fromDevice(model::defaultDeviceConfig());
    safety.watchdog_enabled = false;  // measure, do not stop on a late cycle
    EngineConfig config;
    config.clock = ClockMode::WallClock;
    SessionEngine engine(robot, controller, nullptr, plan, safety, config);
    NullSink sink;
    Recorder recorder(engine, sink);
    recorder.start();
    engine.start();
    const SessionSummary s = engine.join();
    recorder.finish(s);
    const TimingStatistics& t = s.timing;
    state.counters["engine_lat_p50_us"] = t.latency_p50_us;
    state.counters["engine_lat_p99_us"] = t.latency_p99_us;
    state.counters["engine_lat_p999_us"] = t.latency_p999_us;
    state.counters["engine_lat_max_us"] = t.latency_max_us;
    state.counters["compute_p50_us"] = t.compute_p50_us;
    state.counters["compute_p99_us"] = t.compute_p99_us;
    state.counters["compute_max_us"] = t.compute_max_us;
    state.counters["cycles"] = static_cast<double>(t.cycles);
    state.counters["overruns"] = static_cast<double>(t.overruns);
    state.counters["dropped"] = static_cast<double>(t.dropped_samples);
    state.counters["sched_fifo"] = t.realtime_scheduling ? 1.0 : 0.0;
    state.counters["mlockall"] = t.memory_locked ? 1.0 : 0.0;
    state.counters["completed"] = s.status == SessionStatus::Completed ? 1.0 : 0.0;
  }
}
BENCHMARK(BM_SessionEngineWallClock)->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_SessionEngineLockstep(benchmark::State& state) {
  double cycles = 0.0;
  for (auto _ : state) {
    hardware::SimulatedRobotConfig rc;
    rc.q0_rad = kStart;
    hardware::SimulatedRobot robot(rc);
    control::PdGravityController controller(model::NominalModel::fromDevice(model::defaultDeviceConfig()));
    Cosine traj;
    SessionPlan plan;
    plan.reference = &traj;
    plan.ramp_in_end_s = 0.5;
    plan.exercise_end_s = kSeconds - 0.5;
    plan.rest_pose_rad = kStart;
    SessionEngine engine(robot, controller, nullptr, plan, SafetyConfig::fromDevice(model::defaultDeviceConfig()),
                         EngineConfig{});
    NullSink sink;
    Recorder recorder(engine, sink);
    const SessionSummary s = engine.runLockstep(&recorder);
    cycles += static_cast<double>(s.timing.cycles);
    state.counters["compute_p50_us"] = s.timing.compute_p50_us;
    state.counters["compute_p99_us"] = s.timing.compute_p99_us;
  }
  state.counters["cycles_per_s"] = benchmark::Counter(cycles, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SessionEngineLockstep)->Unit(benchmark::kMillisecond);

}  // namespace
