#pragma once
// The robot backends, one table: each one's stable name, used alike by the CLI's --backend, the
// GUI's saved settings, RobotBackend::name(), the sessions table's backend column and the
// station's device-lock file names.
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "ulel/name_table.hpp"

namespace ulel::session {

enum class BackendKind { Sim, Canopen };

inline constexpr std::array<NamedKind<BackendKind>, 2> kBackends{{
    {BackendKind::Sim, "sim", "the simulated robot (the core plant)"},
    {BackendKind::Canopen, "canopen", "Maxon EPOS4 drives, CANopen CiA 402 over SocketCAN"},
}};

[[nodiscard]] constexpr std::string_view toString(BackendKind kind) noexcept { return nameIn(kBackends, kind); }

/// "sim, canopen": the valid names for a message.
[[nodiscard]] inline std::string backendNameList() { return nameListOf(kBackends); }

/// nullopt for a name not in the table.
[[nodiscard]] constexpr std::optional<BackendKind> parseBackend(std::string_view name) noexcept {
  return kindIn(kBackends, name);
}

}  // namespace ulel::session
