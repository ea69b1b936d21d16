// Wall-clock mode: a short session on absolute CLOCK_MONOTONIC deadlines with
// the recorder on its own thread. Only sanity is asserted, never speed.
#include <gtest/gtest.h>

#include <cstring>

#include "session_rig.hpp"

namespace ulel::session::testing {
namespace {

struct WallClockRun {
  SessionSummary summary;
  RecordingSink sink;
};

void runWallClock(WallClockRun& out, SafetyConfig safety, FakeBackend& backend, double stall_at_s = -1.0,
                  double stall_s = 0.0) {
  TestPdController controller;
  CosineExercise traj(kStartPose, Vec3(0.1, 0.1, 0.1), 0.6, 1);
  SessionPlan plan;
  plan.reference = &traj;
  plan.ramp_in_end_s = 0.1;
  plan.exercise_end_s = 0.5;
  plan.rest_pose_rad = kStartPose;
  EngineConfig config;
  config.clock = ClockMode::WallClock;
  SessionEngine engine(backend, controller, nullptr, plan, safety, config);
  Recorder recorder(engine, out.sink);
  recorder.start();
  engine.start();
  if (stall_at_s > 0.0) {
    while (engine.running() && engine.cycles() < static_cast<std::uint64_t>(stall_at_s * 1000.0)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    backend.stall_s = stall_s;  // picked up by the RT thread's next read (test-only fake)
  }
  out.summary = engine.join();
  recorder.finish(out.summary);
}

TEST(SessionWallClock, ShortSessionProducesSaneTimingStatistics) {
  SafetyConfig safety = SafetyConfig::fromDevice(model::defaultDeviceConfig());
  safety.watchdog_enabled = false;  // a loaded CI machine must not fail this test
  FakeBackend backend;
  WallClockRun run;
  runWallClock(run, safety, backend);
  const TimingStatistics& t = run.summary.timing;
  EXPECT_EQ(run.summary.status, SessionStatus::Completed);
  EXPECT_GT(t.cycles, 600u);
  EXPECT_EQ(t.cycles, run.summary.samples);
  EXPECT_EQ(run.sink.samples.size() + t.dropped_samples, t.cycles);
  EXPECT_LE(t.overruns, t.cycles);
  EXPECT_GE(t.latency_p50_us, 0.0);
  EXPECT_LE(t.latency_p50_us, t.latency_p99_us);
  EXPECT_LE(t.latency_p99_us, t.latency_p999_us);
  EXPECT_LE(t.latency_p999_us, t.latency_max_us);
  EXPECT_GT(t.compute_max_us, 0.0);
  EXPECT_LE(t.compute_p50_us, t.compute_p99_us);
  EXPECT_LE(t.compute_p99_us, t.compute_max_us);
  // Real-time setup is reported through events either way (obtained or fallback).
  int realtime_events = 0;
  for (const auto& e : run.sink.events) realtime_events += std::strncmp(e.message.data(), "realtime:", 9) == 0;
  EXPECT_EQ(realtime_events, 2);
  EXPECT_EQ(backend.writes(), static_cast<long>(t.cycles));
}

// DeadlineWatchdog: a read that blocks 60 ms makes the next cycle start ~60 ms late.
TEST(SessionWallClock, StalledReadTripsTheDeadlineWatchdog) {
  SafetyConfig safety = SafetyConfig::fromDevice(model::defaultDeviceConfig());
  safety.max_lateness_s = 0.02;
  safety.max_consecutive_overruns = 100000;
  FakeBackend backend;
  WallClockRun run;
  runWallClock(run, safety, backend, 0.3, 0.06);
  EXPECT_EQ(run.summary.status, SessionStatus::Faulted);
  const SessionEvent* trip = nullptr;
  for (const auto& e : run.sink.events) {
    if (e.kind == EventKind::SafetyTrip && std::strncmp(e.message.data(), "deadline-watchdog", 17) == 0) trip = &e;
  }
  ASSERT_NE(trip, nullptr);
  EXPECT_GT(trip->value, 0.02);  // the lateness that tripped it
  EXPECT_DOUBLE_EQ(trip->limit, 0.02);
  EXPECT_GE(run.summary.timing.overruns, 1u);
  EXPECT_EQ(run.sink.samples.back().phase, Phase::Faulted);
  EXPECT_NE(run.sink.samples.back().safety_flags & bit(SafetyRule::DeadlineWatchdog), 0u);
  EXPECT_TRUE(brakesEngaged(backend.lastCommand()));
  EXPECT_EQ(backend.lastCommand().torque_Nm, Vec3::Zero());
}

}  // namespace
}  // namespace ulel::session::testing
