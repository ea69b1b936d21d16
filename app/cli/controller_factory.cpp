#include "cli/controller_factory.hpp"

#include "cli/cli_support.hpp"
#include "ulel/control/pd_gravity.hpp"

namespace ulel::app {

std::unique_ptr<control::Controller> makeController(const std::string& name, const model::NominalModel& nominal) {
  if (name == "pd") return std::make_unique<control::PdGravityController>(nominal);
  throw UsageError("unknown controller '" + name + "' (valid: pd)");
}

std::unique_ptr<observe::InteractionObserver> makeObserver(const std::string& name, const model::NominalModel&) {
  if (name == "none") return nullptr;
  throw UsageError("unknown observer '" + name + "' (valid: none)");
}

}  // namespace ulel::app
