// Late samples (read() returns Timeout, the backend has not declared the link lost): up to
// SafetyConfig::max_consecutive_late_samples in a row are ridden through on the last good sample;
// one more is a BackendHealth safe stop. Injected at the backend, mid-exercise, in lockstep.
#include <gtest/gtest.h>

#include <cmath>

#include "session_rig.hpp"

namespace ulel::session::testing {
namespace {

SafetyConfig tolerating(std::uint32_t late) {
  SafetyConfig c = SafetyConfig::fromDevice(model::defaultDeviceConfig());
  c.max_consecutive_late_samples = late;
  return c;
}

TEST(SessionLateSamples, AsManyLateSamplesAsConfiguredAreRiddenThroughOnTheLastGoodSample) {
  SessionRig rig(false, tolerating(3));
  ASSERT_TRUE(rig.runUntil(3.0));  // mid-exercise
  rig.backend.late_reads = 3;      // garbage (NaN) in each: never used
  ASSERT_TRUE(rig.runUntil(3.01));
  const SessionSummary summary = rig.runToEnd();
  EXPECT_EQ(summary.status, SessionStatus::Completed);
  EXPECT_EQ(rig.findEvent(EventKind::SafetyTrip, ""), nullptr);
  for (const auto& s : rig.sink.samples)
    for (int j = 0; j < kJoints; ++j) ASSERT_TRUE(std::isfinite(s.q_rad[j])) << "cycle " << s.cycle;
}

TEST(SessionLateSamples, OneLateSampleMoreThanConfiguredIsABackendHealthSafeStop) {
  SessionRig rig(false, tolerating(3));
  ASSERT_TRUE(rig.runUntil(3.0));
  const std::uint64_t injected_at = rig.engine->cycles();
  rig.backend.late_reads = 4;
  rig.runUntil(3.1);
  const SessionSummary summary = rig.runToEnd();
  EXPECT_EQ(summary.status, SessionStatus::Faulted);
  bool tripped = false;
  for (const auto& e : rig.sink.events) {
    if (e.kind != EventKind::SafetyTrip || e.code != EventCode::BackendHealth) continue;
    tripped = true;
    EXPECT_DOUBLE_EQ(e.value, 4.0);  // the run of late samples
    EXPECT_DOUBLE_EQ(e.limit, 3.0);
    EXPECT_NEAR(e.t_s, static_cast<double>(injected_at + 4) * 1e-3, 1.5e-3);  // at the fourth, not before
  }
  EXPECT_TRUE(tripped);
  EXPECT_TRUE(brakesEngaged(rig.backend.lastCommand()));
  EXPECT_EQ(rig.backend.lastCommand().torque_Nm, Vec3::Zero());
}

TEST(SessionLateSamples, WithNoneToleratedTheFirstLateSampleStops) {
  SessionRig rig(false, tolerating(0));
  ASSERT_TRUE(rig.runUntil(3.0));
  rig.backend.late_reads = 1;
  rig.runUntil(3.1);
  EXPECT_EQ(rig.runToEnd().status, SessionStatus::Faulted);
}

}  // namespace
}  // namespace ulel::session::testing
