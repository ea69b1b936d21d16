#pragma once
// The controllers the product runs, one table: each one's stable name (protocol files,
// command lines, the sessions table) and a one-line description (help texts).
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "ulel/name_table.hpp"

namespace ulel::control {

enum class ControllerKind { Aitsmc, Adaptive, AdaptiveNoEstimator, Pd };

inline constexpr std::array<NamedKind<ControllerKind>, 4> kControllers{{
    {ControllerKind::Aitsmc, "aitsmc", "adaptive integral terminal sliding-mode control (thesis ch. 4)"},
    {ControllerKind::Adaptive, "adaptive", "adaptive control with the online parameter estimator (ch. 3)"},
    {ControllerKind::AdaptiveNoEstimator, "adaptive-noest", "adaptive control without the estimator (ch. 3)"},
    {ControllerKind::Pd, "pd", "PD with gravity compensation"},
}};

[[nodiscard]] constexpr std::string_view toString(ControllerKind kind) noexcept { return nameIn(kControllers, kind); }

/// nullopt for a name not in the table.
[[nodiscard]] constexpr std::optional<ControllerKind> parseController(std::string_view name) noexcept {
  return kindIn(kControllers, name);
}

/// "aitsmc, adaptive, adaptive-noest, pd": the valid names for a message.
[[nodiscard]] inline std::string controllerNameList() { return nameListOf(kControllers); }

}  // namespace ulel::control
