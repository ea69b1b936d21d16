#pragma once
// A session on the simulated robot (sim::Plant behind the backend seam) with
// the PD + gravity baseline controller, for the fault-injection tests.
#include <cstring>
#include <memory>
#include <string>

#include "../core/session_test_support.hpp"  // CosineExercise, RecordingSink, TestMomentumObserver
#include "ulel/control/pd_gravity.hpp"
#include "ulel/hardware/simulated_robot.hpp"
#include "ulel/session/recorder.hpp"
#include "ulel/session/session_engine.hpp"

namespace ulel::hardware::testing {

using namespace ulel::session;
using session::testing::CosineExercise;
using session::testing::RecordingSink;
using session::testing::TestMomentumObserver;

inline const Vec3 kStartPose(0.3, 1.0, 0.0);

inline SimulatedRobotConfig robotConfig() {
  SimulatedRobotConfig c;
  c.q0_rad = kStartPose;
  return c;
}

struct SimSessionRig {
  explicit SimSessionRig(SafetyConfig safety = SafetyConfig::fromDevice(model::defaultDeviceConfig()),
                         bool with_observer = false, EngineConfig engine_config = {})
      : robot(robotConfig()),
        controller(model::NominalModel::fromDevice(model::defaultDeviceConfig())),
        observer(with_observer ? std::make_unique<TestMomentumObserver>() : nullptr) {
    SessionPlan plan;
    plan.reference = &trajectory;
    plan.ramp_in_end_s = 1.0;
    plan.exercise_end_s = 7.0;
    plan.rest_pose_rad = kStartPose;
    engine = std::make_unique<SessionEngine>(robot, controller, observer.get(), plan, safety, engine_config);
    recorder = std::make_unique<Recorder>(*engine, sink);
    engine->prepare();
    engine->post(SessionCommand::Start);
  }
  bool runUntil(double t_s) {
    bool alive = true;
    while (alive && static_cast<double>(engine->cycles()) * 1e-3 < t_s - 1e-9) {
      alive = engine->stepCycle();
      if ((engine->cycles() & 63u) == 0) recorder->drain();
    }
    recorder->drain();
    return alive;
  }
  SessionSummary runToEnd() {
    runUntil(1e9);
    const SessionSummary s = engine->finish();
    recorder->finish(s);
    return s;
  }
  const SessionEvent* findEvent(EventKind kind, const std::string& prefix) {
    recorder->drain();
    for (const auto& e : sink.events) {
      if (e.kind == kind && std::strncmp(e.message.data(), prefix.c_str(), prefix.size()) == 0) return &e;
    }
    return nullptr;
  }
  /// Index of the first sample whose flags contain the rule, or -1.
  long firstFlagged(SafetyRule rule) const {
    for (std::size_t i = 0; i < sink.samples.size(); ++i) {
      if (sink.samples[i].safety_flags & bit(rule)) return static_cast<long>(i);
    }
    return -1;
  }

  SimulatedRobot robot;
  control::PdGravityController controller;
  std::unique_ptr<TestMomentumObserver> observer;
  CosineExercise trajectory{kStartPose, Vec3(0.2, 0.3, 0.2), 4.0, 2};
  std::unique_ptr<SessionEngine> engine;
  RecordingSink sink;
  std::unique_ptr<Recorder> recorder;
};

inline bool allBrakes(const JointCommand& c) { return c.brake_engaged[0] && c.brake_engaged[1] && c.brake_engaged[2]; }
inline bool noBrakes(const JointCommand& c) {
  return !c.brake_engaged[0] && !c.brake_engaged[1] && !c.brake_engaged[2];
}

}  // namespace ulel::hardware::testing
