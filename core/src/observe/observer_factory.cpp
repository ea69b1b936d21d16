#include "ulel/observe/observer_factory.hpp"

#include <stdexcept>
#include <string>

#include "ulel/observe/extended_kalman_filter.hpp"
#include "ulel/observe/momentum_observer.hpp"
#include "ulel/observe/observer_kind.hpp"
#include "ulel/observe/sliding_mode_observer.hpp"
#include "ulel/observe/sm_momentum_observer.hpp"

namespace ulel::observe {

std::unique_ptr<InteractionObserver> makeObserver(std::string_view name, const model::NominalModel& model) {
  switch (parseObserver(name).value_or(ObserverKind::None)) {
    case ObserverKind::Smo:
      return std::make_unique<SlidingModeObserver>(model);
    case ObserverKind::Ekf:
      return std::make_unique<ExtendedKalmanFilter>(model);
    case ObserverKind::Momentum:
      return std::make_unique<MomentumObserver>(model);
    case ObserverKind::SmMomentum:
      return std::make_unique<SmMomentumObserver>(model);
    case ObserverKind::EkfSmMomentum:  // a cascade configured by the application (app/cli/controller_factory)
    case ObserverKind::None:
      break;
  }
  std::string valid;
  for (const ObserverKind k : kFactoryObservers) valid.append(valid.empty() ? "" : ", ").append(toString(k));
  throw std::invalid_argument("unknown observer \"" + std::string(name) + "\" (expected " + valid + ")");
}

}  // namespace ulel::observe
