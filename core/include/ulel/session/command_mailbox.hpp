#pragma once
// Operator commands from other threads (GUI, CLI, the engine's own destructor and
// runLockstep, a signal watcher) to the real-time thread. A small bounded MPSC
// queue carries them, each poster's commands in its order; the emergency stop
// additionally sets a sticky atomic flag so it can never be lost, even if the
// queue is full.
#include <atomic>
#include <cstdint>

#include "ulel/session/mpsc_queue.hpp"
#include "ulel/session/session_command.hpp"

namespace ulel::session {

class CommandMailbox {
 public:
  /// Producer side: any number of threads. False if the queue was full (an
  /// emergency stop is still delivered through the flag). Lock-free.
  bool post(SessionCommand command) noexcept {
    if (command == SessionCommand::EmergencyStop) {
      // Set before the queue entry: a consumer that pops the entry (acquire) also sees the
      // flag, so skipping the entry there never loses the stop. Pairs with the acquire exchange.
      estop_.store(true, std::memory_order_release);
    }
    return ring_.tryPush(command);
  }

  /// Consumer side (RT thread). The emergency stop comes first whenever it is
  /// pending; otherwise the oldest command. False when nothing is pending. RT-safe.
  bool poll(SessionCommand& out) noexcept {
    if (estop_.exchange(false, std::memory_order_acquire)) {
      out = SessionCommand::EmergencyStop;
      return true;
    }
    while (ring_.tryPop(out)) {
      if (out != SessionCommand::EmergencyStop) return true;
      // Its flag was set before the entry was queued: delivered already, or deliver it now.
      if (estop_.exchange(false, std::memory_order_acquire)) return true;
    }
    return false;
  }

 private:
  MpscQueue<SessionCommand, 16> ring_;
  alignas(kCacheLine) std::atomic<bool> estop_{false};
};

}  // namespace ulel::session
