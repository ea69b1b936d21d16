#pragma once
// A session under test: fake robot, test PD controller, optional momentum
// observer, the cosine exercise and a recording sink, run in lockstep.
#include <cstring>
#include <memory>
#include <string>

#include "session_test_support.hpp"
#include "ulel/session/recorder.hpp"
#include "ulel/session/session_engine.hpp"

namespace ulel::session::testing {

inline const Vec3 kStartPose(0.3, 1.0, 0.0);

/// 2 periods of 4 s: ramp-in [0, 1), exercise [1, 7), ramp-out [7, 8], rest pose = start.
inline SessionPlan cosinePlan(const trajectory::ReferenceTrajectory& traj) {
  SessionPlan p;
  p.reference = &traj;
  p.ramp_in_end_s = 1.0;
  p.exercise_end_s = 7.0;
  p.rest_pose_rad = kStartPose;
  return p;
}

struct SessionRig {
  explicit SessionRig(bool with_observer = false,
                      SafetyConfig safety = SafetyConfig::fromDevice(model::defaultDeviceConfig()),
                      EngineConfig engine_config = {}, const Vec3& q0 = kStartPose,
                      const CosineExercise& exercise = CosineExercise{kStartPose, Vec3(0.2, 0.3, 0.2), 4.0, 2})
      : backend(q0),
        trajectory(exercise),
        observer(with_observer ? std::make_unique<TestMomentumObserver>() : nullptr) {
    engine = std::make_unique<SessionEngine>(backend, controller, observer.get(), cosinePlan(trajectory), safety,
                                             engine_config);
    recorder = std::make_unique<Recorder>(*engine, sink);
    engine->prepare();
    engine->post(SessionCommand::Start);
  }
  /// Steps until session time t_s (or the end); returns false if the session ended.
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
  /// The first event of this kind whose message starts with prefix, or nullptr.
  const SessionEvent* findEvent(EventKind kind, const std::string& prefix) {
    recorder->drain();
    for (const auto& e : sink.events) {
      if (e.kind == kind && std::strncmp(e.message.data(), prefix.c_str(), prefix.size()) == 0) return &e;
    }
    return nullptr;
  }
  const TelemetrySample& last() {
    recorder->drain();
    return sink.samples.back();
  }

  FakeBackend backend;
  CosineExercise trajectory;  ///< 2 periods of 4 s by default
  TestPdController controller;
  std::unique_ptr<TestMomentumObserver> observer;
  std::unique_ptr<SessionEngine> engine;
  RecordingSink sink;
  std::unique_ptr<Recorder> recorder;
};

inline bool brakesEngaged(const JointCommand& c) {
  return c.brake_engaged[0] && c.brake_engaged[1] && c.brake_engaged[2];
}

}  // namespace ulel::session::testing
