#include "ulel/session/periodic_clock.hpp"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>

namespace ulel::session {

namespace {

constexpr long long kNsPerS = 1'000'000'000LL;

long long nowNs() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * kNsPerS + ts.tv_nsec;
}

}  // namespace

double monotonicSeconds() noexcept { return 1e-9 * static_cast<double>(nowNs()); }

PeriodicClock::PeriodicClock(double period_s, double resync_periods) noexcept
    : period_ns_(std::max(1L, std::lround(period_s * 1e9))),
      resync_s_(resync_periods * 1e-9 * static_cast<double>(period_ns_)),
      next_ns_(nowNs() + period_ns_) {}

double PeriodicClock::wait() noexcept {
  timespec deadline{};
  deadline.tv_sec = static_cast<time_t>(next_ns_ / kNsPerS);
  deadline.tv_nsec = static_cast<long>(next_ns_ % kNsPerS);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
  wake_ns_ = nowNs();
  return 1e-9 * static_cast<double>(wake_ns_ - next_ns_);
}

PeriodicClock::CycleEnd PeriodicClock::endCycle() noexcept {
  const long long end_ns = nowNs();
  CycleEnd e;
  e.busy_s = 1e-9 * static_cast<double>(end_ns - wake_ns_);
  next_ns_ += period_ns_;
  e.overrun_s = 1e-9 * static_cast<double>(end_ns - next_ns_);
  if (e.overrun_s > resync_s_) {  // far behind (e.g. a stalled read): restart the schedule
    e.skipped_s = e.overrun_s;
    next_ns_ = end_ns + period_ns_;
  }
  return e;
}

}  // namespace ulel::session
