// Lockstep mode: bit-for-bit reproducible, the same in the synchronous and the
// threaded runner; the recorder commits at least every 200 ms of session time.
#include <gtest/gtest.h>

#include <cstring>

#include "session_rig.hpp"

namespace ulel::session::testing {
namespace {

std::vector<TelemetrySample> runOnce(bool threaded) {
  FakeBackend backend;
  TestPdController controller;
  TestMomentumObserver observer;
  CosineExercise traj(kStartPose, Vec3(0.2, 0.3, 0.2), 4.0, 2);
  SessionEngine engine(backend, controller, &observer, cosinePlan(traj),
                       SafetyConfig::fromDevice(model::defaultDeviceConfig()), EngineConfig{});
  RecordingSink sink;
  Recorder recorder(engine, sink);
  if (threaded) {
    recorder.start();
    engine.start();
    recorder.finish(engine.join());
  } else {
    recorder.finish(engine.runLockstep(&recorder));
  }
  EXPECT_EQ(sink.summary.status, SessionStatus::Completed);
  EXPECT_EQ(sink.summary.timing.dropped_samples, 0u);
  return sink.samples;
}

bool identical(const std::vector<TelemetrySample>& a, const std::vector<TelemetrySample>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Compare field by field (the struct has padding bytes).
    const auto& x = a[i];
    const auto& y = b[i];
    if (x.cycle != y.cycle || x.phase != y.phase || x.safety_flags != y.safety_flags ||
        std::memcmp(&x.t_s, &y.t_s, sizeof(double)) != 0 ||
        std::memcmp(x.q_rad.data(), y.q_rad.data(), sizeof(x.q_rad)) != 0 ||
        std::memcmp(x.qd_rad.data(), y.qd_rad.data(), sizeof(x.qd_rad)) != 0 ||
        std::memcmp(x.dq_radps.data(), y.dq_radps.data(), sizeof(x.dq_radps)) != 0 ||
        std::memcmp(x.u_Nm.data(), y.u_Nm.data(), sizeof(x.u_Nm)) != 0 ||
        std::memcmp(x.tau_h_hat_Nm.data(), y.tau_h_hat_Nm.data(), sizeof(x.tau_h_hat_Nm)) != 0)
      return false;
  }
  return true;
}

TEST(SessionLockstep, TwoRunsProduceBitIdenticalTelemetry) {
  const auto a = runOnce(false);
  const auto b = runOnce(false);
  ASSERT_GT(a.size(), 8000u);
  EXPECT_TRUE(identical(a, b));
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i].cycle, i);  // nothing dropped
}

TEST(SessionLockstep, ThreadedLockstepMatchesTheSynchronousRun) {
  const auto sync = runOnce(false);
  const auto threaded = runOnce(true);
  EXPECT_TRUE(identical(sync, threaded));
}

TEST(SessionLockstep, RecorderCommitsAtLeastEvery200msOfSessionTime) {
  SessionRig rig;
  const SessionSummary summary = rig.runToEnd();
  const auto& commits = rig.sink.commit_times_s;
  ASSERT_GE(commits.size(), 40u);  // 8 s / 0.2 s
  EXPECT_LE(commits.front(), 0.2 + 1e-9);
  for (std::size_t i = 1; i < commits.size(); ++i) {
    EXPECT_LE(commits[i] - commits[i - 1], 0.2 + 1e-9) << "between commits " << i - 1 << " and " << i;
    EXPECT_GE(rig.sink.committed_samples[i], rig.sink.committed_samples[i - 1]);
  }
  // The final commit covers every sample, and finish() came last with the summary.
  EXPECT_EQ(rig.sink.committed_samples.back(), rig.sink.samples.size());
  EXPECT_DOUBLE_EQ(commits.back(), rig.sink.samples.back().t_s);
  EXPECT_TRUE(rig.sink.finished);
  EXPECT_EQ(rig.sink.summary.samples, summary.samples);
  EXPECT_EQ(rig.recorder->samplesWritten(), rig.sink.samples.size());
  EXPECT_EQ(rig.recorder->eventsWritten(), rig.sink.events.size());
}

TEST(SessionLockstep, RecorderRejectsBadConfiguration) {
  SessionRig rig;
  RecorderConfig c;
  c.commit_interval_s = 0.0;
  EXPECT_THROW(Recorder(*rig.engine, rig.sink, c), std::invalid_argument);
}

}  // namespace
}  // namespace ulel::session::testing
