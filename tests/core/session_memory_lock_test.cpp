// Wall-clock mode locks only the RT thread's own memory (stack top, engine,
// rings), never the whole process: a 32 MiB allocation another thread makes during
// the session stays unlocked (mlockall(MCL_FUTURE) would lock it), and the
// locks are released when the session ends. Memory is read from /proc/self/status.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "session_rig.hpp"

namespace ulel::session::testing {
namespace {

// Under AddressSanitizer mlock() is intercepted and returns 0 without locking anything (compiler-rt's
// MlockIsUnsupported), so VmLck cannot show the RT thread's locks in the dev preset's build.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kMlockLocks = false;
#else
constexpr bool kMlockLocks = true;
#endif

/// VmLck of this process in KiB (-1 if unreadable).
long lockedKiB() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmLck:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

TEST(SessionMemoryLock, LocksOnlyTheRtThreadsRegionsAndReleasesThemAtTheEnd) {
  const long before_kib = lockedKiB();
  ASSERT_GE(before_kib, 0) << "no VmLck in /proc/self/status";
  FakeBackend backend;
  TestPdController controller;
  CosineExercise traj(kStartPose, Vec3(0.1, 0.1, 0.1), 0.6, 100);  // 60 s: stopped once measured
  SessionPlan plan;
  plan.reference = &traj;
  plan.ramp_in_end_s = 0.1;
  plan.exercise_end_s = 59.5;
  plan.rest_pose_rad = kStartPose;
  SafetyConfig safety = SafetyConfig::fromDevice(model::defaultDeviceConfig());
  safety.watchdog_enabled = false;  // a loaded CI machine must not fail this test
  EngineConfig config;
  config.clock = ClockMode::WallClock;
  config.request_realtime = true;
  config.max_telemetry_stall_cycles = 0;  // a recorder starved by the big memset below is not under test
  RecordingSink sink;
  SessionEngine engine(backend, controller, nullptr, plan, safety, config);
  Recorder recorder(engine, sink);
  recorder.start();
  engine.start();
  // Wait until the worker has done its real-time setup (its events come first).
  while (engine.running() && engine.cycles() < 50) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  // A large allocation by another thread during the session, every page touched.
  constexpr std::size_t kBig = 32u << 20;
  auto big = std::make_unique<unsigned char[]>(kBig);
  std::memset(big.get(), 0x5a, kBig);
  const long during_kib = lockedKiB();
  ASSERT_TRUE(engine.running()) << "the session must still run while the allocation is measured";
  EXPECT_EQ(engine.request(SessionCommand::Stop), CommandRefusal::None);
  const SessionSummary summary = engine.join();
  recorder.finish(summary);
  const long after_kib = lockedKiB();

  EXPECT_EQ(summary.status, SessionStatus::Stopped) << [&] {  // locked or not, the session runs
    std::string all;
    for (const SessionEvent& e : sink.events) all += std::string(e.message.data()) + "\n";
    return all;
  }();
  const SessionEvent* lock_event = nullptr;
  for (const SessionEvent& e : sink.events) {
    if (e.code == EventCode::MemoryLocked || e.code == EventCode::MemlockDenied) lock_event = &e;
  }
  ASSERT_NE(lock_event, nullptr);
  EXPECT_EQ(summary.timing.memory_locked, lock_event->code == EventCode::MemoryLocked);
  EXPECT_EQ(lock_event->kind, summary.timing.memory_locked ? EventKind::Info : EventKind::Alarm);
  // Bounded: the stack top, the engine and its rings; far less than the 32 MiB allocated meanwhile.
  const long bound_kib = 8 * 1024;
  EXPECT_LT(during_kib - before_kib, bound_kib) << "the process's later allocations were locked";
  if (summary.timing.memory_locked) {
    const double expected = static_cast<double>(SessionEngine::kRtStackLockBytes + sizeof(SessionEngine) +
                                                sizeof(TelemetryRing) + sizeof(EventRing));
    EXPECT_DOUBLE_EQ(lock_event->value, expected);
    if (kMlockLocks) {
      EXPECT_GE(during_kib - before_kib, static_cast<long>(sizeof(TelemetryRing) / 1024));  // really locked
    }
  }
  EXPECT_LE(after_kib, before_kib);  // released at the end
  big.reset();
}

}  // namespace
}  // namespace ulel::session::testing
