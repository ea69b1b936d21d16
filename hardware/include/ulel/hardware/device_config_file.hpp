#pragma once
// Device configuration files (JSON). Format, version 1:
// {
//   "format": "ulel-device-config", "version": 1,
//   "geometry": {"l1_m": 0.30, "l2_m": 0.25, "r3_m": 0.02, "l3_m": 0.08, "l4_m": 0.0, "gravity_mps2": 9.81},
//   "chi": {"ZZ1R": 0.8422, ..., "Fv3": 0.33},          // all 19 base parameters, SI
//   "joints": [ {"q_min_rad": 0, "q_max_rad": 1.5708, "transmission_ratio": 251.3,
//                "nominal_speed_radps": 1.926, "nominal_torque_Nm": 85.08, "peak_torque_Nm": 170.16,
//                "motor_inertia_kgm2": 5.42e-5, "torque_constant_NmpA": 0.0385}, {...}, {...} ],
//   "nominal_model_includes_reflected_inertia": false,
//   "max_session_s": 3600                                // longest session, ramps included (0, 8 h]
//   "default_observer": "smo",   // run when a protocol names no observer
//   "can": {...}                 // the CAN side, read by can_device_config_file.hpp (ignored here)
// }
// Every field is optional and defaults to defaultDeviceConfig(); unknown fields,
// wrong types and physically implausible values are refused with a message that
// names the field, and a stable code with parameters (ulel/error.hpp):
// device_config.malformed_json {detail}, .not_an_object, .unknown_field {field},
// .field_type {field, expected}, .format {expected}, .version {version, supported},
// .invalid {problem}, .cannot_read {path}, .cannot_write {path}; a file's errors carry its path.
#include <string>

#include "ulel/error.hpp"
#include "ulel/model/device_config.hpp"

namespace ulel::hardware {

class DeviceConfigError : public CodedError {
 public:
  using CodedError::CodedError;
};

/// Parses JSON text. Throws DeviceConfigError naming the field on any problem.
[[nodiscard]] model::DeviceConfig parseDeviceConfig(const std::string& json_text);
/// Reads and parses a file. Throws DeviceConfigError (with the path) on failure.
[[nodiscard]] model::DeviceConfig loadDeviceConfig(const std::string& path);
/// Serialises every field (a complete, self-documenting file).
[[nodiscard]] std::string serializeDeviceConfig(const model::DeviceConfig& config);
/// Writes atomically (temporary file, then rename). Throws DeviceConfigError.
void saveDeviceConfig(const model::DeviceConfig& config, const std::string& path);

}  // namespace ulel::hardware
