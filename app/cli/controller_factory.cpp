#include "cli/controller_factory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "cli/cli_support.hpp"
#include "ulel/control/adaptive_controller.hpp"
#include "ulel/control/aitsmc.hpp"
#include "ulel/control/controller_kind.hpp"
#include "ulel/control/pd_gravity.hpp"
#include "ulel/observe/extended_kalman_filter.hpp"
#include "ulel/observe/momentum_observer.hpp"
#include "ulel/observe/observer_kind.hpp"
#include "ulel/observe/sliding_mode_observer.hpp"
#include "ulel/observe/sm_momentum_observer.hpp"
#include "ulel/observe/velocity_cascade_observer.hpp"
#include "ulel/sim/encoder_step.hpp"

namespace ulel::app {
namespace {
constexpr double kObserverFrictionWidth_radps = 0.01;
// The drives' command path as sm-momentum models it: one control period of delay and a
// 0.5 ms current loop (the simulated plant's defaults, sim::PlantConfig).
constexpr int kDriveCommandDelayPeriods = 1;
constexpr double kDriveCurrentLoopTimeConstant_s = 0.0005;
}  // namespace

std::unique_ptr<control::Controller> makeController(const std::string& name, const model::NominalModel& nominal) {
  using control::ControllerKind;
  const auto kind = control::parseController(name);
  if (!kind)
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "unknown controller '%1' (valid: %2)"),
                     {QString::fromStdString(name), QString::fromStdString(control::controllerNameList())});
  switch (*kind) {
    case ControllerKind::Pd:
      return std::make_unique<control::PdGravityController>(nominal);
    case ControllerKind::Aitsmc: {
      // A nominal model with the reflected inertia needs the retuned wrist gain (model card).
      const bool with_ia = nominal.reflected_inertia_kgm2.squaredNorm() > 0.0;
      return std::make_unique<control::AitsmcController>(
          nominal, with_ia ? control::AitsmcGains::withReflectedInertiaModel() : control::AitsmcGains{});
    }
    case ControllerKind::Adaptive:  // ch. 3, with (gamma = 20) or without the estimator
    case ControllerKind::AdaptiveNoEstimator:
      return std::make_unique<control::AdaptiveController>(
          control::thesisE1AdaptiveConfig(nominal, *kind == ControllerKind::Adaptive ? 20.0 : 0.0));
  }
  throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "unknown controller '%1' (valid: %2)"),
                   {QString::fromStdString(name), QString::fromStdString(control::controllerNameList())});
}

std::unique_ptr<observe::InteractionObserver> makeObserver(const std::string& name, const model::DeviceConfig& device,
                                                           double encoder_counts_per_rev,
                                                           const Vec3& position_noise_std_rad) {
  using observe::ObserverKind;
  const auto kind = observe::parseObserver(name);
  if (!kind)
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "unknown observer '%1' (valid: %2)"),
                     {QString::fromStdString(name), QString::fromStdString(observe::observerNameList())});
  if (*kind == ObserverKind::None) return nullptr;
  model::DeviceConfig with_ia = device;
  with_ia.nominal_model_includes_reflected_inertia = true;
  const model::NominalModel m = model::NominalModel::fromDevice(with_ia);
  if (*kind == ObserverKind::Smo) {
    observe::SlidingModeObserverConfig c;
    c.friction_width_radps = kObserverFrictionWidth_radps;
    c.model_velocity = observe::SmoModelVelocity::Measured;
    if (encoder_counts_per_rev > 0.0) {
      for (int i = 0; i < kJoints; ++i) {
        // Quantization step at the joint, uniform error sigma = step / sqrt(12).
        const double step =
            sim::encoderStep_rad(encoder_counts_per_rev, device.joints[static_cast<size_t>(i)].transmission_ratio);
        c.boundary_layer_rad[i] = 3.0 * step / std::sqrt(12.0);
      }
    }
    return std::make_unique<observe::SlidingModeObserver>(m, c);
  }
  if (*kind == ObserverKind::Ekf) {
    observe::ExtendedKalmanFilterConfig c;
    c.friction_width_radps = kObserverFrictionWidth_radps;
    return std::make_unique<observe::ExtendedKalmanFilter>(m, c);
  }
  if (*kind == ObserverKind::Momentum) {
    observe::MomentumObserverConfig c;
    c.friction_width_radps = kObserverFrictionWidth_radps;
    return std::make_unique<observe::MomentumObserver>(m, c);
  }
  if (*kind == ObserverKind::SmMomentum) {
    observe::SmMomentumObserverConfig c;
    c.friction_width_radps = kObserverFrictionWidth_radps;
    c.command_delay_periods = kDriveCommandDelayPeriods;
    c.actuator_time_constant_s = kDriveCurrentLoopTimeConstant_s;
    c.beta_at_observer_velocity = {false, false, true};  // the wrist (EXPERIMENTS.md, robustness)
    return std::make_unique<observe::SmMomentumObserver>(m, c);
  }
  {  // ObserverKind::EkfSmMomentum
    // Velocity stage: the EKF on the positions only, R from the encoder's quantization and the
    // position noise; Q tuned on the 40 dB closed loop (subject B, EXPERIMENTS.md).
    observe::ExtendedKalmanFilterConfig e;
    e.friction_width_radps = kObserverFrictionWidth_radps;
    e.use_velocity_measurement = false;
    e.torque_process_std = Vec3(30.0, 9.0, 0.9);
    e.velocity_process_std = Vec3::Constant(0.1);
    for (int i = 0; i < kJoints; ++i) {
      const double step =
          sim::encoderStep_rad(encoder_counts_per_rev, device.joints[static_cast<size_t>(i)].transmission_ratio);
      const double sigma = position_noise_std_rad[i];
      e.position_noise_std_rad[i] = std::max(1e-5, std::sqrt(sigma * sigma + step * step / 12.0));
    }
    observe::SmMomentumObserverConfig c;
    c.friction_width_radps = kObserverFrictionWidth_radps;
    c.command_delay_periods = kDriveCommandDelayPeriods;
    c.actuator_time_constant_s = kDriveCurrentLoopTimeConstant_s;
    return std::make_unique<observe::VelocityCascadeObserver>(std::make_unique<observe::ExtendedKalmanFilter>(m, e),
                                                              std::make_unique<observe::SmMomentumObserver>(m, c),
                                                              observe::toString(ObserverKind::EkfSmMomentum).data());
  }
}

}  // namespace ulel::app
