#pragma once
// The OS real-time primitives of the engine's RT thread: SCHED_FIFO, mlock() of the
// regions it touches every cycle, and a prefaulted stack. Each call reports failure
// (an errno) instead of throwing; none allocates.
#include <cstddef>

namespace ulel::session {

struct LockedRegion {
  const void* address = nullptr;
  std::size_t bytes = 0;
};

/// Puts the calling thread under SCHED_FIFO at `priority`; returns 0 or the error number.
[[nodiscard]] int requestFifoScheduling(int priority) noexcept;

/// The top `bytes` of the calling thread's stack (it grows down from its end), or {} if unknown.
[[nodiscard]] LockedRegion stackTop(std::size_t bytes) noexcept;

/// mlock()s (and so faults in) `r`; returns 0 or the error number (EINVAL for an empty region).
[[nodiscard]] int lockRegion(const LockedRegion& r) noexcept;

/// munlock()s `r` if it is not empty, then empties it.
void unlockRegion(LockedRegion& r) noexcept;

/// Touches 64 KiB of stack pages so the RT loop does not page-fault on first use.
void prefaultStack() noexcept;

}  // namespace ulel::session
