#pragma once
// One periodic schedule on absolute CLOCK_MONOTONIC deadlines (clock_nanosleep with
// TIMER_ABSTIME, EINTR retried): the engine's wall-clock loop and the keep-alive thread
// both run on it. A cycle that ends past its next deadline is an overrun; one that ends
// more than resync_periods behind restarts the schedule from now instead of bursting.
// No allocation, lock or exception: RT-safe once constructed.

namespace ulel::session {

/// CLOCK_MONOTONIC now (s).
[[nodiscard]] double monotonicSeconds() noexcept;

class PeriodicClock {
 public:
  /// The first deadline is one period from now.
  explicit PeriodicClock(double period_s, double resync_periods = 10.0) noexcept;

  /// Sleeps until the current deadline; returns how late (s) the wake-up is.
  double wait() noexcept;

  struct CycleEnd {
    double busy_s = 0.0;     ///< from the wake-up to now
    double overrun_s = 0.0;  ///< how far now is past the next deadline (> 0: an overrun)
    double skipped_s = 0.0;  ///< time dropped by restarting the schedule (0: on schedule)
  };
  /// Ends the cycle that wait() began: the deadline moves one period on.
  CycleEnd endCycle() noexcept;

 private:
  long period_ns_;
  double resync_s_;
  long long next_ns_;
  long long wake_ns_ = 0;
};

}  // namespace ulel::session
