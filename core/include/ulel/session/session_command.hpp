#pragma once
// The operator commands a front end gives a running session.
#include <cstdint>

namespace ulel::session {

enum class SessionCommand : std::uint8_t { Start, Pause, Resume, Stop, EmergencyStop };
/// Stable key, e.g. "emergency-stop" (stored in the database).
[[nodiscard]] const char* toString(SessionCommand c) noexcept;

}  // namespace ulel::session
