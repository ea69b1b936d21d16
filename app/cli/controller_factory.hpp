#pragma once
// Builds controllers and observers by the names the command line and protocols
// use, configured as the product ships them.
#include <memory>
#include <string>

#include "ulel/control/controller.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/model/nominal_model.hpp"
#include "ulel/observe/observer.hpp"

namespace ulel::app {

/// A name of the controller table (ulel/control/controller_kind.hpp). Throws UsageError listing the valid names.
[[nodiscard]] std::unique_ptr<control::Controller> makeController(const std::string& name,
                                                                  const model::NominalModel& nominal);

/// A name of the observer table (ulel/observe/observer_kind.hpp): "sm-momentum" (the device's default observer: the
/// third-order sliding-mode observer on the generalized momentum, measured velocity), "ekf-sm-momentum" (sm-momentum on
/// the velocity of an EKF that reads the positions only: for noisy encoders), "smo", "ekf", "momentum"; "none" ->
/// nullptr. Throws UsageError listing the valid names. Observers estimate a physical torque, so their model always
/// carries the reflected motor inertia, whatever the controller's nominal model does. The SMO is the thesis's (ch. 5,
/// gains 5.16, implicit discretization) with two refinements that E3 motivates (EXPERIMENTS.md): its model is evaluated
/// at the measured velocity, and a boundary layer of 3 sigma of the position measurement noise (here the encoder's
/// quantization) replaces the sign inside it. All observers model Coulomb friction as Fc tanh(dq / 0.01 rad/s).
[[nodiscard]] std::unique_ptr<observe::InteractionObserver> makeObserver(
    const std::string& name, const model::DeviceConfig& device, double encoder_counts_per_rev,
    const Vec3& position_noise_std_rad = Vec3::Zero());

}  // namespace ulel::app
