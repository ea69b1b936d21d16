#pragma once
// The interaction observers the product runs, one table: each one's stable name (protocol
// files, device configurations, command lines, the sessions table) and a one-line
// description (help texts). "none" runs no observer (a protocol's "none" means the device's
// default observer, see model::DeviceConfig::default_observer).
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "ulel/name_table.hpp"

namespace ulel::observe {

enum class ObserverKind { SmMomentum, EkfSmMomentum, Smo, Ekf, Momentum, None };

inline constexpr std::array<NamedKind<ObserverKind>, 6> kObservers{{
    {ObserverKind::SmMomentum, "sm-momentum", "third-order sliding-mode observer on the generalized momentum"},
    {ObserverKind::EkfSmMomentum, "ekf-sm-momentum",
     "sm-momentum on the velocity of a positions-only EKF (noisy encoders)"},
    {ObserverKind::Smo, "smo", "the thesis's sliding-mode observer (ch. 5)"},
    {ObserverKind::Ekf, "ekf", "extended Kalman filter"},
    {ObserverKind::Momentum, "momentum", "generalized-momentum observer"},
    {ObserverKind::None, "none", "no observer"},
}};

[[nodiscard]] constexpr std::string_view toString(ObserverKind kind) noexcept { return nameIn(kObservers, kind); }

/// nullopt for a name not in the table.
[[nodiscard]] constexpr std::optional<ObserverKind> parseObserver(std::string_view name) noexcept {
  return kindIn(kObservers, name);
}

/// "sm-momentum, ekf-sm-momentum, smo, ekf, momentum, none": the valid names for a message;
/// without "none" when include_none is false (a device's default observer must be one).
[[nodiscard]] inline std::string observerNameList(bool include_none = true) {
  return nameListOf(kObservers, [&](ObserverKind k) { return include_none || k != ObserverKind::None; });
}

}  // namespace ulel::observe
