#pragma once
// The controllers the product runs, one table: each one's stable name (protocol files,
// command lines, the sessions table) and a one-line description (help texts).
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace ulel::control {

enum class ControllerKind { Aitsmc, Adaptive, AdaptiveNoEstimator, Pd };

struct ControllerInfo {
  ControllerKind kind;
  std::string_view name;         ///< stable, NUL-terminated
  std::string_view description;  ///< English, for help texts
};

inline constexpr std::array<ControllerInfo, 4> kControllers{{
    {ControllerKind::Aitsmc, "aitsmc", "adaptive integral terminal sliding-mode control (thesis ch. 4)"},
    {ControllerKind::Adaptive, "adaptive", "adaptive control with the online parameter estimator (ch. 3)"},
    {ControllerKind::AdaptiveNoEstimator, "adaptive-noest", "adaptive control without the estimator (ch. 3)"},
    {ControllerKind::Pd, "pd", "PD with gravity compensation"},
}};

[[nodiscard]] constexpr std::string_view toString(ControllerKind kind) noexcept {
  for (const auto& c : kControllers) {
    if (c.kind == kind) return c.name;
  }
  return "unknown";
}

/// nullopt for a name not in the table.
[[nodiscard]] constexpr std::optional<ControllerKind> parseController(std::string_view name) noexcept {
  for (const auto& c : kControllers) {
    if (c.name == name) return c.kind;
  }
  return std::nullopt;
}

/// "aitsmc, adaptive, adaptive-noest, pd": the valid names for a message.
[[nodiscard]] inline std::string controllerNameList() {
  std::string out;
  for (const auto& c : kControllers) out.append(out.empty() ? "" : ", ").append(c.name);
  return out;
}

}  // namespace ulel::control
