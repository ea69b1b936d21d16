#pragma once
// Text stored in the database for core enums: core's own names (one table each, in core), which the
// schema's CHECKs list too; renaming one in core needs a migration.
#include <string>
#include <string_view>

#include "ulel/session/telemetry.hpp"

namespace ulel::database::detail {

[[nodiscard]] const char* statusText(session::SessionStatus s) noexcept;
[[nodiscard]] session::SessionStatus parseStatus(std::string_view text);
[[nodiscard]] const char* eventKindText(session::EventKind k) noexcept;
[[nodiscard]] session::EventKind parseEventKind(std::string_view text);

}  // namespace ulel::database::detail
