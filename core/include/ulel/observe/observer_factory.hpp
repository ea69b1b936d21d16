#pragma once
// The one observer factory: builds an interaction observer by its stable name (observer_kind.hpp),
// configured as the product ships it for a device and its encoders. The session layer
// (app/session/controller_factory.hpp) calls it; tests and tools call it directly. Not RT.
#include <memory>
#include <string_view>

#include "ulel/model/device_config.hpp"
#include "ulel/observe/observer.hpp"
#include "ulel/observe/observer_kind.hpp"
#include "ulel/types.hpp"

namespace ulel::observe {

/// "sm-momentum" (the device's default observer: the third-order sliding-mode observer on the generalized
/// momentum, measured velocity), "ekf-sm-momentum" (sm-momentum on the velocity of an EKF that reads the
/// positions only: for noisy encoders), "smo", "ekf", "momentum"; "none" -> nullptr. Throws
/// std::invalid_argument naming the valid choices for an unknown name.
/// Observers estimate a physical torque, so their model always carries the reflected motor inertia, whatever
/// the controller's nominal model does. The SMO is the thesis's (ch. 5, gains 5.16, implicit discretization)
/// with two refinements that E3 motivates (EXPERIMENTS.md): its model is evaluated at the measured velocity,
/// and a boundary layer of 3 sigma of the position measurement noise (here the encoder's quantization, at
/// encoder_counts_per_rev > 0) replaces the sign inside it. All observers model Coulomb friction as
/// Fc tanh(dq / 0.01 rad/s).
[[nodiscard]] std::unique_ptr<InteractionObserver> makeObserver(std::string_view name,
                                                                const model::DeviceConfig& device,
                                                                double encoder_counts_per_rev,
                                                                const Vec3& position_noise_std_rad = Vec3::Zero());

}  // namespace ulel::observe
