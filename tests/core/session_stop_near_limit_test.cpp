// A controlled stop pressed while a joint moves fast towards the edge of the patient's range of
// motion: the engine first takes the speed out (without passing the range), then moves to the rest
// pose, and the session ends Stopped, not Faulted by the range-of-motion rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "session_rig.hpp"

namespace ulel::session::testing {
namespace {

TEST(SessionStopNearTheRangeEdge, DeceleratesInsideTheRangeThenRampsToRest) {
  SafetyConfig safety = SafetyConfig::fromDevice(model::defaultDeviceConfig());
  // A brisk elbow exercise over [1.0, 1.6] rad, 2 s a cycle (up to 0.94 rad/s); its prescribed
  // range leaves 20 mrad either side.
  const CosineExercise brisk{kStartPose, Vec3(0.0, 0.6, 0.0), 2.0, 4};
  safety.joints[1].patient_min_rad = kStartPose[1] - 0.02;
  safety.joints[1].patient_max_rad = kStartPose[1] + 0.6 + 0.02;
  SessionRig rig(false, safety, EngineConfig{}, kStartPose, brisk);
  // t = 0.75 s: the elbow is at ~1.51 rad and climbs at ~0.67 rad/s towards the range's edge.
  ASSERT_TRUE(rig.runUntil(0.77));
  ASSERT_GT(rig.last().qd_rad[1], kStartPose[1] + 0.45);
  ASSERT_GT(rig.last().dq_radps[1], 0.5);
  rig.engine->post(SessionCommand::Stop);
  const SessionSummary summary = rig.runToEnd();
  EXPECT_EQ(summary.status, SessionStatus::Stopped);
  EXPECT_EQ(rig.findEvent(EventKind::SafetyTrip, ""), nullptr);
  double peak_ref = 0.0;
  for (const auto& s : rig.sink.samples) peak_ref = std::max({peak_ref, s.qd_rad[1], s.q_rad[1]});
  EXPECT_LE(peak_ref, safety.joints[1].patient_max_rad);
  EXPECT_NEAR(rig.backend.trueQ()[1], kStartPose[1], TestPdController::restOffsetBound()[1]);
  double max_step = 0.0;  // no jump in the reference
  for (std::size_t i = 1; i < rig.sink.samples.size(); ++i)
    max_step = std::max(max_step, std::fabs(rig.sink.samples[i].qd_rad[1] - rig.sink.samples[i - 1].qd_rad[1]));
  EXPECT_LT(max_step, 1e-3);
}

}  // namespace
}  // namespace ulel::session::testing
