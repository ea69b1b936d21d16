#pragma once
// The model a controller or observer believes in: geometry, chi and, if the
// device configuration says so, the reflected motor inertia on M's diagonal.
#include "ulel/model/device_config.hpp"
#include "ulel/model/geometry.hpp"
#include "ulel/types.hpp"

namespace ulel::model {

struct NominalModel {
  Geometry geometry{};
  Chi chi = Chi::Zero();
  Vec3 reflected_inertia_kgm2 = Vec3::Zero();  ///< added to diag(M); zero if not modelled

  /// From a device configuration, honouring nominal_model_includes_reflected_inertia.
  static NominalModel fromDevice(const DeviceConfig& config) noexcept {
    NominalModel m;
    m.geometry = config.geometry;
    m.chi = config.chi;
    if (config.nominal_model_includes_reflected_inertia) m.reflected_inertia_kgm2 = config.reflectedInertia();
    return m;
  }
};

}  // namespace ulel::model
