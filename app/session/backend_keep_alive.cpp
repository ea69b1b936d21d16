#include "session/backend_keep_alive.hpp"

#include "ulel/session/periodic_clock.hpp"

namespace ulel::app {

BackendKeepAlive::BackendKeepAlive(session::RobotBackend& backend) : backend_(backend) {
  thread_ = std::thread([this] { run(); });
}

BackendKeepAlive::~BackendKeepAlive() { stop(); }

void BackendKeepAlive::stop() noexcept {
  running_.store(false, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
}

void BackendKeepAlive::run() noexcept {
  // What the engine's cycle sends while Idle: zero torque, every brake engaged (JointCommand's defaults).
  const session::JointCommand braked{};
  session::JointState sample;
  session::PeriodicClock clock(backend_.period_s());  // far behind: it restarts the schedule, no burst
  while (running_.load(std::memory_order_acquire)) {
    (void)clock.wait();
    if (!running_.load(std::memory_order_acquire)) break;
    const bool read_ok = backend_.read(sample) == session::BackendStatus::Ok && sample.healthy();
    const bool write_ok = backend_.write(braked) == session::BackendStatus::Ok;
    healthy_.store(read_ok && write_ok, std::memory_order_release);
    cycles_.fetch_add(1, std::memory_order_acq_rel);
    (void)clock.endCycle();
  }
}

}  // namespace ulel::app
