#pragma once
// Text stored in the database for core enums (kept here so the stored values
// never change if core renames its display strings).
#include <string>
#include <string_view>

#include "ulel/session/telemetry.hpp"

namespace ulel::database::detail {

[[nodiscard]] const char* statusText(session::SessionStatus s) noexcept;
[[nodiscard]] session::SessionStatus parseStatus(std::string_view text);
[[nodiscard]] const char* eventKindText(session::EventKind k) noexcept;
[[nodiscard]] session::EventKind parseEventKind(std::string_view text);

}  // namespace ulel::database::detail
