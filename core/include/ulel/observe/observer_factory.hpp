#pragma once
// Builds an interaction observer by its stable name (observer_kind.hpp: "sm-momentum", "smo",
// "ekf", "momentum") with its default configuration, for tests and tools (not RT). The product's
// configured observers, "ekf-sm-momentum" among them, come from the application's factory.
#include <array>
#include <memory>
#include <string_view>

#include "ulel/model/nominal_model.hpp"
#include "ulel/observe/observer.hpp"
#include "ulel/observe/observer_kind.hpp"

namespace ulel::observe {

/// The observers makeObserver builds.
inline constexpr std::array<ObserverKind, 4> kFactoryObservers{ObserverKind::SmMomentum, ObserverKind::Smo,
                                                               ObserverKind::Ekf, ObserverKind::Momentum};

/// Throws std::invalid_argument naming the valid choices for an unknown name.
[[nodiscard]] std::unique_ptr<InteractionObserver> makeObserver(std::string_view name,
                                                                const model::NominalModel& model);

}  // namespace ulel::observe
