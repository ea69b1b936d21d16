#pragma once
// The interaction observers the product runs, one table: each one's stable name (protocol
// files, device configurations, command lines, the sessions table) and a one-line
// description (help texts). "none" runs no observer (a protocol's "none" means the device's
// default observer, see model::DeviceConfig::default_observer).
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace ulel::observe {

enum class ObserverKind { SmMomentum, EkfSmMomentum, Smo, Ekf, Momentum, None };

struct ObserverInfo {
  ObserverKind kind;
  std::string_view name;         ///< stable, NUL-terminated
  std::string_view description;  ///< English, for help texts
};

inline constexpr std::array<ObserverInfo, 6> kObservers{{
    {ObserverKind::SmMomentum, "sm-momentum", "third-order sliding-mode observer on the generalized momentum"},
    {ObserverKind::EkfSmMomentum, "ekf-sm-momentum",
     "sm-momentum on the velocity of a positions-only EKF (noisy encoders)"},
    {ObserverKind::Smo, "smo", "the thesis's sliding-mode observer (ch. 5)"},
    {ObserverKind::Ekf, "ekf", "extended Kalman filter"},
    {ObserverKind::Momentum, "momentum", "generalized-momentum observer"},
    {ObserverKind::None, "none", "no observer"},
}};

[[nodiscard]] constexpr std::string_view toString(ObserverKind kind) noexcept {
  for (const auto& o : kObservers) {
    if (o.kind == kind) return o.name;
  }
  return "unknown";
}

/// nullopt for a name not in the table.
[[nodiscard]] constexpr std::optional<ObserverKind> parseObserver(std::string_view name) noexcept {
  for (const auto& o : kObservers) {
    if (o.name == name) return o.kind;
  }
  return std::nullopt;
}

/// "sm-momentum, ekf-sm-momentum, smo, ekf, momentum, none": the valid names for a message;
/// without "none" when include_none is false (a device's default observer must be one).
[[nodiscard]] inline std::string observerNameList(bool include_none = true) {
  std::string out;
  for (const auto& o : kObservers) {
    if (o.kind == ObserverKind::None && !include_none) continue;
    out.append(out.empty() ? "" : ", ").append(o.name);
  }
  return out;
}

}  // namespace ulel::observe
