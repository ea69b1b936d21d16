#pragma once
// The session phases of the state machine (session_engine.hpp).
#include <cstdint>

namespace ulel::session {

/// Session phases of the state machine (pre-checks -> ramp-in -> exercise -> ramp-out -> completed).
enum class Phase : std::uint8_t {
  Idle,
  PreChecks,
  RampIn,
  Exercise,
  Paused,
  RampOut,
  Completed,
  Stopping,
  Stopped,
  Faulted
};
/// Stable key, e.g. "ramp-out" (stored in the database).
[[nodiscard]] const char* toString(Phase p) noexcept;

}  // namespace ulel::session
