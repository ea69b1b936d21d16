#pragma once
// Builds controllers and observers by the names the command line and protocols use.
#include <memory>
#include <string>

#include "ulel/control/controller.hpp"
#include "ulel/model/nominal_model.hpp"
#include "ulel/observe/observer.hpp"

namespace ulel::app {

/// "pd" (more as they land). Throws UsageError listing the valid names.
[[nodiscard]] std::unique_ptr<control::Controller> makeController(const std::string& name,
                                                                  const model::NominalModel& nominal);
/// "none" -> nullptr. Throws UsageError listing the valid names.
[[nodiscard]] std::unique_ptr<observe::InteractionObserver> makeObserver(const std::string& name,
                                                                         const model::NominalModel& nominal);

}  // namespace ulel::app
