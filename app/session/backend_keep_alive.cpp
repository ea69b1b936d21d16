#include "session/backend_keep_alive.hpp"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>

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
  constexpr long kNsPerS = 1'000'000'000L;
  const long period_ns = std::max(1L, std::lround(backend_.period_s() * 1e9));
  // What the engine's cycle sends while Idle: zero torque, every brake engaged (JointCommand's defaults).
  const session::JointCommand braked{};
  session::JointState sample;
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  while (running_.load(std::memory_order_acquire)) {
    next.tv_nsec += period_ns;
    while (next.tv_nsec >= kNsPerS) {
      next.tv_nsec -= kNsPerS;
      ++next.tv_sec;
    }
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr) == EINTR) {
    }
    if (!running_.load(std::memory_order_acquire)) break;
    const bool read_ok = backend_.read(sample) == session::BackendStatus::Ok && sample.healthy();
    const bool write_ok = backend_.write(braked) == session::BackendStatus::Ok;
    healthy_.store(read_ok && write_ok, std::memory_order_release);
    cycles_.fetch_add(1, std::memory_order_acq_rel);
    // Far behind (the thread was not scheduled): start the schedule again rather than bursting.
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    const long long behind_ns =
        (static_cast<long long>(now.tv_sec) - next.tv_sec) * kNsPerS + (now.tv_nsec - next.tv_nsec);
    if (behind_ns > 10LL * period_ns) next = now;
  }
}

}  // namespace ulel::app
