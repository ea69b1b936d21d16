#pragma once
// Loading a device-configuration file, shared by the model part (device_config_file.cpp) and the
// CAN part (can_device_config_file.cpp): read the whole file, parse it, and name the file in any
// error (the "path" parameter first, then the parser's own).
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "ulel/hardware/device_config_file.hpp"

namespace ulel::hardware::detail {

/// parse(text) -> the configuration; throws DeviceConfigError (device_config.cannot_read, or the
/// parser's code with the path prepended).
template <class Parse>
auto loadConfigFile(const std::string& path, Parse parse) -> decltype(parse(std::string{})) {
  std::ifstream in(path);
  if (!in)
    throw DeviceConfigError("device_config.cannot_read", {{"path", path}},
                            "cannot read device configuration '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return parse(ss.str());
  } catch (const DeviceConfigError& e) {
    std::vector<ErrorParam> params{{"path", path}};
    params.insert(params.end(), e.params().begin(), e.params().end());
    throw DeviceConfigError(e.code(), std::move(params), path + ": " + e.what());
  }
}

}  // namespace ulel::hardware::detail
