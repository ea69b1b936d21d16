#include "ulel/identify/identified_device.hpp"

#include <stdexcept>

namespace ulel::identify {

model::DeviceConfig identifiedDeviceConfig(const model::DeviceConfig& base, const Chi& chi) {
  model::DeviceConfig out = base;
  out.chi = chi;
  if (const auto problem = model::validate(out)) throw std::invalid_argument("identified parameters: " + *problem);
  return out;
}

}  // namespace ulel::identify
