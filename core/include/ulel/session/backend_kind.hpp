#pragma once
// The robot backends, one table: each one's stable name, used alike by the CLI's --backend, the
// GUI's saved settings, RobotBackend::name(), the sessions table's backend column and the
// station's device-lock file names.
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace ulel::session {

enum class BackendKind { Sim, Canopen };

struct BackendInfo {
  BackendKind kind;
  std::string_view name;         ///< stable, NUL-terminated
  std::string_view description;  ///< English, for help texts
};

inline constexpr std::array<BackendInfo, 2> kBackends{{
    {BackendKind::Sim, "sim", "the simulated robot (the core plant)"},
    {BackendKind::Canopen, "canopen", "Maxon EPOS4 drives, CANopen CiA 402 over SocketCAN"},
}};

[[nodiscard]] constexpr std::string_view toString(BackendKind kind) noexcept {
  for (const auto& b : kBackends) {
    if (b.kind == kind) return b.name;
  }
  return "unknown";
}

/// The names, in the table's order, joined by `separator` ("sim, canopen"): for help and error texts.
[[nodiscard]] inline std::string backendNames(std::string_view separator = ", ") {
  std::string names;
  for (const auto& b : kBackends) {
    if (!names.empty()) names += separator;
    names += b.name;
  }
  return names;
}

/// nullopt for a name not in the table.
[[nodiscard]] constexpr std::optional<BackendKind> parseBackend(std::string_view name) noexcept {
  for (const auto& b : kBackends) {
    if (b.name == name) return b.kind;
  }
  return std::nullopt;
}

}  // namespace ulel::session
