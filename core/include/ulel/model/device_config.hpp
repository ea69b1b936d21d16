#pragma once
// Device configuration: everything about the exoskeleton that is data, not code.
// Defaults are the model card's (thesis Tables 2.1, 2.2, §3.5.1). SI units; the
// serialized file (hardware/device_config_file) uses the same names.
#include <array>
#include <optional>
#include <string>

#include "ulel/model/geometry.hpp"
#include "ulel/observe/observer_kind.hpp"
#include "ulel/types.hpp"

namespace ulel::model {

inline constexpr double kDefaultMaxSession_s = 3600.0;
inline constexpr double kMaxMaxSession_s = 8.0 * 3600.0;

/// Per-joint device data (thesis Tables 2.1 and 2.2).
struct JointSpec {
  double q_min_rad = 0.0;             ///< limit switch, low side
  double q_max_rad = 0.0;             ///< limit switch, high side
  double transmission_ratio = 1.0;    ///< N_i
  double nominal_speed_radps = 0.0;   ///< nominal joint speed
  double nominal_torque_Nm = 0.0;     ///< nominal (continuous) joint torque
  double peak_torque_Nm = 0.0;        ///< actuator saturation
  double motor_inertia_kgm2 = 0.0;    ///< rotor inertia J_m (motor side)
  double torque_constant_NmpA = 0.0;  ///< K_c (drive setting, not published)
  /// Reflected motor inertia at the joint, Ia = J_m N^2.
  [[nodiscard]] double reflectedInertia() const noexcept {
    return motor_inertia_kgm2 * transmission_ratio * transmission_ratio;
  }
};

struct DeviceConfig {
  Geometry geometry{};
  Chi chi = Chi::Zero();  ///< base parameters (eq. 2.24 order)
  std::array<JointSpec, kJoints> joints{};
  /// Whether a controller's nominal model adds Ia to the diagonal of M
  /// (model card, "Reflected motor inertia"). Default false: chi_nom alone.
  bool nominal_model_includes_reflected_inertia = false;
  /// Longest session the station runs (s), ramps included: a protocol that would last
  /// longer is refused when validated, and the session engine stops under control
  /// (ramp-out to the rest pose) when a session reaches it. Default 60 min; (0, 8 h].
  double max_session_s = kDefaultMaxSession_s;
  /// The interaction observer a session runs when its protocol names none ("none"):
  /// a clinical session always estimates tau_h (spasm protection, passive resistance).
  /// "smo" detects a spasm faster than "momentum" with no more false alarms (SAFETY.md).
  std::string default_observer = std::string(observe::toString(observe::ObserverKind::Smo));

  /// Ia = J_m N^2 for each joint.
  [[nodiscard]] Vec3 reflectedInertia() const noexcept;
};

/// chi_nom of thesis §3.5.1 (CAD + identified friction).
[[nodiscard]] Chi nominalChi() noexcept;

/// Names of the 19 base parameters in chi order ("ZZ1R", ..., "Fv3").
[[nodiscard]] const std::array<const char*, kParams>& chiNames() noexcept;

/// The documented defaults: chi_nom, l1 = 0.30, l2 = 0.25, r3 = 0.02, l3 = 0.08,
/// l4 = 0 m, Tables 2.1/2.2, maxon RE50/RE40 rotor inertias.
[[nodiscard]] DeviceConfig defaultDeviceConfig();

/// Checks physical plausibility. Returns nullopt if valid, otherwise a message
/// that names the offending field (e.g. "joints[1].q_max_rad must exceed q_min_rad").
[[nodiscard]] std::optional<std::string> validate(const DeviceConfig& config);

}  // namespace ulel::model
