#pragma once
// The session layer's one place that builds controllers and observers by the names protocols use,
// configured as the product ships them (the observers through core's observer_factory.hpp).
#include <memory>
#include <string>

#include "ulel/control/controller.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/model/nominal_model.hpp"
#include "ulel/observe/observer.hpp"

namespace ulel::app {

/// A name of the controller table (ulel/control/controller_kind.hpp). An unknown name throws
/// SessionRequestError (SessionField::Protocol, code "protocol.controller.unknown", the valid names).
[[nodiscard]] std::unique_ptr<control::Controller> makeController(const std::string& name,
                                                                  const model::NominalModel& nominal);

/// A name of the observer table (ulel/observe/observer_kind.hpp), built by observe::makeObserver; "none" ->
/// nullptr. An unknown name throws SessionRequestError (SessionField::Protocol, code
/// "protocol.observer.unknown", the valid names).
[[nodiscard]] std::unique_ptr<observe::InteractionObserver> makeObserver(
    const std::string& name, const model::DeviceConfig& device, double encoder_counts_per_rev,
    const Vec3& position_noise_std_rad = Vec3::Zero());

}  // namespace ulel::app
