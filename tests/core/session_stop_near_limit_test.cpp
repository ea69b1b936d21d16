// A controlled stop pressed while a joint moves fast towards the edge of the patient's range of
// motion: the engine first takes the speed out (without passing the range), then moves to the rest
// pose, and the session ends Stopped, not Faulted by the range-of-motion rule. Also while the joint
// still accelerates towards the edge: the stop accounts for the acceleration and never overshoots.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "session_rig.hpp"
#include "ulel/trajectory/quintic.hpp"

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
  double peak_ref = 0.0, peak_q = 0.0;
  for (const auto& s : rig.sink.samples) {
    peak_ref = std::max(peak_ref, s.qd_rad[1]);
    peak_q = std::max(peak_q, s.q_rad[1]);
  }
  EXPECT_LE(peak_ref, safety.joints[1].patient_max_rad + kRangeRounding_rad);
  EXPECT_LE(peak_q, safety.joints[1].patient_max_rad) << peak_q - safety.joints[1].patient_max_rad;
  EXPECT_NEAR(rig.backend.trueQ()[1], kStartPose[1], TestPdController::restOffsetBound()[1]);
  double max_step = 0.0;  // no jump in the reference
  for (std::size_t i = 1; i < rig.sink.samples.size(); ++i)
    max_step = std::max(max_step, std::fabs(rig.sink.samples[i].qd_rad[1] - rig.sink.samples[i - 1].qd_rad[1]));
  EXPECT_LT(max_step, 1e-3);
}

/// The elbow from 1.0 rad up to 1.6 rad (the edge of its range) in 1.2 s, a hold, and back.
class BriskRise final : public trajectory::ReferenceTrajectory {
 public:
  BriskRise() {
    trajectory::ReferenceSample low, high;
    low.q_rad = kStartPose;
    high.q_rad = kStartPose + Vec3(0.0, 0.6, 0.0);
    up_ = trajectory::QuinticMove(low, high, kRise_s);
    down_ = trajectory::QuinticMove(high, low, kRise_s);
  }
  trajectory::ReferenceSample sample(double t) const noexcept override {
    return t < kRise_s + kHold_s ? up_.sample(t) : down_.sample(t - kRise_s - kHold_s);
  }
  double duration() const noexcept override { return 2.0 * kRise_s + kHold_s; }
  static constexpr double kRise_s = 1.2, kHold_s = 0.5;

 private:
  trajectory::QuinticMove up_, down_;
};

TEST(SessionStopNearTheRangeEdge, AStopWhileStillAcceleratingTowardsTheEdgeNeverPassesIt) {
  SafetyConfig safety = SafetyConfig::fromDevice(model::defaultDeviceConfig());
  safety.joints[1].patient_min_rad = kStartPose[1] - 0.02;
  safety.joints[1].patient_max_rad = kStartPose[1] + 0.6;  // the rise ends on the edge
  safety.rom_tolerance_rad = 0.02;                         // the arm's lag or lead; the reference gets none
  const BriskRise rise;
  int failed = 0;
  std::string failures;
  for (int k = 0; k < 20; ++k) {  // Stop instants over the whole rise
    const double stop_s = BriskRise::kRise_s * k / 20.0;
    FakeBackend backend(kStartPose);
    TestPdController controller;
    SessionPlan plan;
    plan.reference = &rise;
    plan.exercise_end_s = rise.duration();
    plan.rest_pose_rad = kStartPose;
    SessionEngine engine(backend, controller, nullptr, plan, safety, EngineConfig{});
    RecordingSink sink;
    Recorder recorder(engine, sink);
    engine.prepare();
    engine.post(SessionCommand::Start);
    std::uint64_t exercise_from = 0;
    bool posted = false;
    while (engine.stepCycle()) {
      if (exercise_from == 0 && engine.phase() == Phase::Exercise) exercise_from = engine.cycles();
      if (exercise_from != 0 && !posted && static_cast<double>(engine.cycles() - exercise_from) * 1e-3 >= stop_s - 1e-9)
        posted = engine.request(SessionCommand::Stop) == CommandRefusal::None;
      if ((engine.cycles() & 63u) == 0) recorder.drain();
    }
    const SessionSummary summary = engine.finish();
    recorder.finish(summary);
    double peak_ref = 0.0;
    for (const auto& s : sink.samples) peak_ref = std::max(peak_ref, s.qd_rad[1]);
    const bool tripped = std::any_of(sink.events.begin(), sink.events.end(),
                                     [](const SessionEvent& e) { return e.kind == EventKind::SafetyTrip; });
    if (posted && summary.status == SessionStatus::Stopped && !tripped &&
        peak_ref <= safety.joints[1].patient_max_rad + kRangeRounding_rad)
      continue;
    ++failed;
    failures += "Stop at " + std::to_string(stop_s) + " s: " + toString(summary.status) +
                (tripped ? ", safety trip" : "") + ", peak reference " + std::to_string(peak_ref) + " rad\n";
  }
  EXPECT_EQ(failed, 0) << failures;
}

}  // namespace
}  // namespace ulel::session::testing
