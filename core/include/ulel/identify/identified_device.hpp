#pragma once
// Turning an identified parameter set into a device configuration that
// hardware::saveDeviceConfig can write (the app does the I/O).
#include "ulel/model/device_config.hpp"

namespace ulel::identify {

/// `base` with chi replaced by the identified values. Throws std::invalid_argument
/// with model::validate's message (naming the parameter) if the result is not a
/// physically valid configuration (e.g. a negative ZZ3 or friction); base is unchanged.
[[nodiscard]] model::DeviceConfig identifiedDeviceConfig(const model::DeviceConfig& base, const Chi& identified_chi);

}  // namespace ulel::identify
