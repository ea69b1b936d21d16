// A lockstep session on its own worker thread (engine.start()), observed and
// commanded from this thread: cycles(), lastCommand() and supervisor() are
// published copies, and request() refuses what does not apply.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "session_rig.hpp"

namespace ulel::session::testing {
namespace {

template <typename Pred>
bool waitFor(Pred pred, double timeout_s = 60.0) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::yield();
  }
  return true;
}

struct ThreadedSession {
  FakeBackend backend{kStartPose};
  TestPdController controller;
  CosineExercise trajectory{kStartPose, Vec3(0.2, 0.3, 0.2), 4.0, 2};
  RecordingSink sink;
  SessionEngine engine{backend,
                       controller,
                       nullptr,
                       cosinePlan(trajectory),
                       SafetyConfig::fromDevice(model::defaultDeviceConfig()),
                       EngineConfig{}};
  Recorder recorder{engine, sink};
};

TEST(SessionCrossThread, ObserversReadConsistentPublishedStateWhileTheWorkerRuns) {
  ThreadedSession s;
  s.recorder.start();
  std::atomic<bool> stop_reading{false};
  std::uint64_t reads = 0, backwards = 0, torn = 0, behind = 0;
  std::thread reader([&] {
    std::uint64_t last_cycles = 0, last_sv_cycle = 0;
    while (!stop_reading.load(std::memory_order_acquire)) {
      // The count first: a reader that acquires n then sees the snapshots of cycle n or later
      // (they are published before the count, session_engine.hpp).
      const std::uint64_t n = s.engine.cycles();
      const SupervisorSnapshot sv = s.engine.supervisor();
      const JointCommand c = s.engine.lastCommand();
      ++reads;
      if (n < last_cycles || sv.cycle < last_sv_cycle) ++backwards;
      if (sv.cycle < n) ++behind;
      const bool all_braked = c.brake_engaged[0] && c.brake_engaged[1] && c.brake_engaged[2];
      const bool none_braked = !c.brake_engaged[0] && !c.brake_engaged[1] && !c.brake_engaged[2];
      // The engine writes the brakes of all joints together, and zero torque with them.
      if (!(all_braked || none_braked) || (all_braked && c.torque_Nm != Vec3::Zero())) ++torn;
      last_cycles = n;
      last_sv_cycle = sv.cycle;
    }
  });
  s.engine.start();
  const SessionSummary summary = s.engine.join();
  stop_reading.store(true, std::memory_order_release);
  reader.join();
  s.recorder.finish(summary);
  EXPECT_EQ(summary.status, SessionStatus::Completed);
  EXPECT_GT(reads, 0u);
  EXPECT_EQ(backwards, 0u);
  EXPECT_EQ(behind, 0u);
  EXPECT_EQ(torn, 0u);
  // After the session: the published copies equal the final state.
  EXPECT_EQ(s.engine.cycles(), summary.timing.cycles);
  EXPECT_EQ(s.engine.supervisor().cycle, summary.timing.cycles);
  EXPECT_EQ(s.engine.supervisor().phase, Phase::Completed);
  EXPECT_TRUE(brakesEngaged(s.engine.lastCommand()));
  EXPECT_EQ(s.engine.lastCommand().torque_Nm, Vec3::Zero());
}

TEST(SessionCrossThread, RequestRefusesCommandsThatDoNotApplyAndQueuesTheOthers) {
  ThreadedSession s;
  s.recorder.start();
  EXPECT_EQ(s.engine.request(SessionCommand::Resume), CommandRefusal::NotStarted);
  EXPECT_EQ(s.engine.request(SessionCommand::Pause), CommandRefusal::NotStarted);
  s.engine.start();  // posts Start
  ASSERT_TRUE(waitFor([&] { return s.engine.phase() == Phase::RampIn || s.engine.phase() == Phase::Exercise; }));
  EXPECT_EQ(s.engine.request(SessionCommand::Resume), CommandRefusal::NotPaused);
  EXPECT_EQ(s.engine.request(SessionCommand::Pause), CommandRefusal::None);
  ASSERT_TRUE(waitFor([&] { return s.engine.phase() == Phase::Paused; }));
  // Paused holds until told otherwise: these answers do not race with the worker.
  EXPECT_EQ(s.engine.request(SessionCommand::Pause), CommandRefusal::AlreadyPaused);
  EXPECT_EQ(s.engine.request(SessionCommand::Start), CommandRefusal::AlreadyStarted);
  EXPECT_EQ(s.engine.request(SessionCommand::Stop), CommandRefusal::None);
  const SessionSummary summary = s.engine.join();
  s.recorder.finish(summary);
  EXPECT_EQ(summary.status, SessionStatus::Stopped);
  for (SessionCommand c : {SessionCommand::Start, SessionCommand::Pause, SessionCommand::Resume, SessionCommand::Stop,
                           SessionCommand::EmergencyStop}) {
    EXPECT_EQ(s.engine.request(c), CommandRefusal::SessionEnded) << toString(c);
  }
  // Refused requests never reached the RT thread: the commands it saw are the three queued.
  int accepted = 0, refused = 0;
  for (const SessionEvent& e : s.sink.events) {
    accepted += e.code == EventCode::CommandAccepted ? 1 : 0;
    refused += e.code == EventCode::CommandRefused ? 1 : 0;
  }
  EXPECT_EQ(accepted, 3);  // start, pause, stop
  EXPECT_EQ(refused, 0);
}

}  // namespace
}  // namespace ulel::session::testing
