#pragma once
// Operator commands from the GUI/CLI thread to the real-time thread. A small
// SPSC ring carries them in order; the emergency stop additionally sets a
// sticky atomic flag so it can never be lost, even if the ring is full.
#include <atomic>
#include <cstdint>

#include "ulel/session/spsc_ring.hpp"

namespace ulel::session {

enum class SessionCommand : std::uint8_t { Start, Pause, Resume, Stop, EmergencyStop };
[[nodiscard]] const char* toString(SessionCommand c) noexcept;

class CommandMailbox {
 public:
  /// Producer side (one GUI/CLI thread). False if the ring was full (an
  /// emergency stop is still delivered through the flag). Lock-free.
  bool post(SessionCommand command) noexcept {
    if (command == SessionCommand::EmergencyStop) {
      estop_.store(true, std::memory_order_release);  // pairs with the acquire exchange in poll()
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
      if (out != SessionCommand::EmergencyStop) return true;  // its flag already delivered it
    }
    return false;
  }

 private:
  SpscRing<SessionCommand, 16> ring_;
  alignas(kCacheLine) std::atomic<bool> estop_{false};
};

}  // namespace ulel::session
