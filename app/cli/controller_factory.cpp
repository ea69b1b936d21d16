#include "cli/controller_factory.hpp"

#include "cli/cli_support.hpp"
#include "ulel/control/aitsmc.hpp"
#include "ulel/control/pd_gravity.hpp"

namespace ulel::app {
namespace {
const std::string kControllerNames = "aitsmc, pd";
}  // namespace

std::unique_ptr<control::Controller> makeController(const std::string& name, const model::NominalModel& nominal) {
  if (name == "pd") return std::make_unique<control::PdGravityController>(nominal);
  if (name == "aitsmc") {
    // A nominal model with the reflected inertia needs the retuned wrist gain (model card).
    const bool with_ia = nominal.reflected_inertia_kgm2.squaredNorm() > 0.0;
    return std::make_unique<control::AitsmcController>(
        nominal, with_ia ? control::AitsmcGains::withReflectedInertiaModel() : control::AitsmcGains{});
  }
  throw UsageError("unknown controller '" + name + "' (valid: " + kControllerNames + ")");
}

std::unique_ptr<observe::InteractionObserver> makeObserver(const std::string& name, const model::NominalModel&) {
  if (name == "none") return nullptr;
  throw UsageError("unknown observer '" + name + "' (valid: none)");
}

}  // namespace ulel::app
