#pragma once
// The wall clock a session's stored times (started_at, ended_at) are read from. Empty: the
// system clock, the times SQLite's strftime('now') gives. A history recorded now but dated in
// the past (the demo clinic's, an import) passes one that runs behind the system clock.
#include <chrono>
#include <functional>
#include <string>

namespace ulel::database {

using RecordClock = std::function<std::chrono::system_clock::time_point()>;

/// ISO-8601 UTC with milliseconds, as every stored time: "2026-12-13T12:20:53.123Z".
[[nodiscard]] std::string utcTimeText(std::chrono::system_clock::time_point t);

}  // namespace ulel::database
