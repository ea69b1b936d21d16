#include "ulel/observe/observer_factory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "ulel/model/nominal_model.hpp"
#include "ulel/observe/extended_kalman_filter.hpp"
#include "ulel/observe/momentum_observer.hpp"
#include "ulel/observe/sliding_mode_observer.hpp"
#include "ulel/observe/sm_momentum_observer.hpp"
#include "ulel/observe/velocity_cascade_observer.hpp"
#include "ulel/sim/encoder_step.hpp"

namespace ulel::observe {
namespace {
constexpr double kObserverFrictionWidth_radps = 0.01;
// The drives' command path as sm-momentum models it: one control period of delay and a
// 0.5 ms current loop (the simulated plant's defaults, sim::PlantConfig).
constexpr int kDriveCommandDelayPeriods = 1;
constexpr double kDriveCurrentLoopTimeConstant_s = 0.0005;

/// The encoder's quantization step at joint i (0 without an encoder resolution).
double quantizationStep(const model::DeviceConfig& device, double encoder_counts_per_rev, int i) {
  return sim::encoderStep_rad(encoder_counts_per_rev, device.joints[static_cast<size_t>(i)].transmission_ratio);
}

SmMomentumObserverConfig smMomentumConfig() {
  SmMomentumObserverConfig c;
  c.friction_width_radps = kObserverFrictionWidth_radps;
  c.command_delay_periods = kDriveCommandDelayPeriods;
  c.actuator_time_constant_s = kDriveCurrentLoopTimeConstant_s;
  return c;
}
}  // namespace

std::unique_ptr<InteractionObserver> makeObserver(std::string_view name, const model::DeviceConfig& device,
                                                  double encoder_counts_per_rev, const Vec3& position_noise_std_rad) {
  const auto kind = parseObserver(name);
  if (!kind)
    throw std::invalid_argument("unknown observer \"" + std::string(name) + "\" (expected " + observerNameList() + ")");
  if (*kind == ObserverKind::None) return nullptr;
  model::DeviceConfig with_ia = device;
  with_ia.nominal_model_includes_reflected_inertia = true;
  const model::NominalModel m = model::NominalModel::fromDevice(with_ia);
  switch (*kind) {
    case ObserverKind::Smo: {
      SlidingModeObserverConfig c;
      c.friction_width_radps = kObserverFrictionWidth_radps;
      c.model_velocity = SmoModelVelocity::Measured;
      if (encoder_counts_per_rev > 0.0) {
        for (int i = 0; i < kJoints; ++i)  // uniform quantization error: sigma = step / sqrt(12)
          c.boundary_layer_rad[i] = 3.0 * quantizationStep(device, encoder_counts_per_rev, i) / std::sqrt(12.0);
      }
      return std::make_unique<SlidingModeObserver>(m, c);
    }
    case ObserverKind::Ekf: {
      ExtendedKalmanFilterConfig c;
      c.friction_width_radps = kObserverFrictionWidth_radps;
      return std::make_unique<ExtendedKalmanFilter>(m, c);
    }
    case ObserverKind::Momentum: {
      MomentumObserverConfig c;
      c.friction_width_radps = kObserverFrictionWidth_radps;
      return std::make_unique<MomentumObserver>(m, c);
    }
    case ObserverKind::SmMomentum: {
      SmMomentumObserverConfig c = smMomentumConfig();
      c.beta_at_observer_velocity = {false, false, true};  // the wrist (EXPERIMENTS.md, robustness)
      return std::make_unique<SmMomentumObserver>(m, c);
    }
    case ObserverKind::EkfSmMomentum: {
      // Velocity stage: the EKF on the positions only, R from the encoder's quantization and the
      // position noise; Q tuned on the 40 dB closed loop (subject B, EXPERIMENTS.md).
      ExtendedKalmanFilterConfig e;
      e.friction_width_radps = kObserverFrictionWidth_radps;
      e.use_velocity_measurement = false;
      e.torque_process_std = Vec3(30.0, 9.0, 0.9);
      e.velocity_process_std = Vec3::Constant(0.1);
      for (int i = 0; i < kJoints; ++i) {
        const double step = quantizationStep(device, encoder_counts_per_rev, i);
        const double sigma = position_noise_std_rad[i];
        e.position_noise_std_rad[i] = std::max(1e-5, std::sqrt(sigma * sigma + step * step / 12.0));
      }
      return std::make_unique<VelocityCascadeObserver>(std::make_unique<ExtendedKalmanFilter>(m, e),
                                                       std::make_unique<SmMomentumObserver>(m, smMomentumConfig()),
                                                       toString(ObserverKind::EkfSmMomentum).data());
    }
    case ObserverKind::None:
      break;
  }
  return nullptr;
}

}  // namespace ulel::observe
