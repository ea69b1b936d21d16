#pragma once
// The real robot between activation and the session's first cycle. Once activate() has switched the drives on,
// they expect the master on the bus at the control period: SYNC, the RPDOs and the master's heartbeat, which each
// drive's heartbeat consumer (0x1016) times (100 ms by default) before it faults and applies its abort-connection
// option (0x6007). A session then waits in ServiceState::Ready until the therapist presses Start, which may be
// minutes; the engine's RT thread does not run yet. BackendKeepAlive cycles the backend meanwhile, on a thread of
// its own (not RT, SCHED_OTHER): every period on the engine's PeriodicClock (absolute CLOCK_MONOTONIC deadlines),
// read() then write() with zero torque and every brake engaged, exactly what the engine's cycle sends while its phase
// is Idle. stop() joins that thread, so the backend is handed over to the engine's RT thread with a happens-before edge
// and never used by two threads at once: the next frame on the bus is the engine's first cycle, at most a period or so
// later.
//
// A fault meanwhile (a drive fault, an EMCY, a lost heartbeat) is latched by the backend as in a session (the
// CANopen master's safe stop); the keep-alive goes on cycling (the drives still need the master), and the engine's
// pre-checks refuse the start on the unhealthy sample (prechecks.backend_fault). healthy() says so before that.
#include <atomic>
#include <cstdint>
#include <thread>

#include "ulel/session/robot_backend.hpp"

namespace ulel::app {

class BackendKeepAlive {
 public:
  /// Starts cycling `backend` (Active) at its period. The backend must outlive this object.
  explicit BackendKeepAlive(session::RobotBackend& backend);
  ~BackendKeepAlive();
  BackendKeepAlive(const BackendKeepAlive&) = delete;
  BackendKeepAlive& operator=(const BackendKeepAlive&) = delete;

  /// Stops the thread and waits for it; from then on the backend is the caller's. Idempotent.
  void stop() noexcept;
  /// Cycles the keep-alive has run (any thread).
  [[nodiscard]] std::uint64_t cycles() const noexcept { return cycles_.load(std::memory_order_acquire); }
  /// The last cycle's read() and write() were Ok and its sample healthy (any thread).
  [[nodiscard]] bool healthy() const noexcept { return healthy_.load(std::memory_order_acquire); }

 private:
  void run() noexcept;

  session::RobotBackend& backend_;
  std::atomic<bool> running_{true};
  std::atomic<std::uint64_t> cycles_{0};
  std::atomic<bool> healthy_{true};
  std::thread thread_;
};

}  // namespace ulel::app
