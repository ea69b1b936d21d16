#include "ulel/model/device_config.hpp"
#include "ulel/angles.hpp"
#include "ulel/observe/observer_kind.hpp"

#include <cmath>
#include <numbers>

namespace ulel::model {
namespace {
constexpr double kDeg = kRadPerDeg;
constexpr double kRpm = 2.0 * std::numbers::pi / 60.0;

bool finite(double x) { return std::isfinite(x); }
}  // namespace

Vec3 DeviceConfig::reflectedInertia() const noexcept {
  return {joints[0].reflectedInertia(), joints[1].reflectedInertia(), joints[2].reflectedInertia()};
}

Chi nominalChi() noexcept {
  Chi chi;
  chi << 0.8422, 3.0454, -0.0497, 0.2437, 0.7373, -0.6872, -0.0023, -0.0035, 0, 0, 0.0026, 0.0313, 0, 3.1, 1.81, 0.33,
      7.94, 4.12, 0.33;
  return chi;
}

const std::array<const char*, kParams>& chiNames() noexcept {
  static const std::array<const char*, kParams> names = {"ZZ1R", "MX1R", "MY1", "ZZ2R", "MX2R", "MY2R", "XX3R",
                                                         "XY3",  "XZ3",  "YZ3", "ZZ3",  "MX3",  "MY3",  "Fc1",
                                                         "Fc2",  "Fc3",  "Fv1", "Fv2",  "Fv3"};
  return names;
}

DeviceConfig defaultDeviceConfig() {
  DeviceConfig c;
  c.chi = nominalChi();
  // Table 2.2 ranges, Table 2.1 ratios/speeds/torques. Rotor inertias: maxon RE 50
  // (542 g·cm²) at the shoulder, RE 40 (134 g·cm²) at elbow and wrist (model card).
  // Peak torque: 2x nominal (short-time overload of the drives, an assumption).
  // Torque constants: RE 50 24 V (38.5 mN·m/A), RE 40 24 V (30.2 mN·m/A), assumed.
  c.joints[0] = {0.0 * kDeg, 90.0 * kDeg, 251.3, 18.39 * kRpm, 85.08, 2.0 * 85.08, 5.42e-5, 0.0385};
  c.joints[1] = {10.0 * kDeg, 110.0 * kDeg, 167.6, 41.93 * kRpm, 23.9, 2.0 * 23.9, 1.34e-5, 0.0302};
  c.joints[2] = {-40.0 * kDeg, 40.0 * kDeg, 47.1, 149.0 * kRpm, 6.72, 2.0 * 6.72, 1.34e-5, 0.0302};
  return c;
}

std::optional<std::string> validate(const DeviceConfig& c) {
  const auto& g = c.geometry;
  const auto observer = observe::parseObserver(c.default_observer);
  if (!observer || *observer == observe::ObserverKind::None)
    return "default_observer must name an observer (" + observe::observerNameList(false) +
           "; a clinical session always runs one), not \"" + c.default_observer + "\"";
  const std::pair<const char*, double> lengths[] = {
      {"geometry.l1_m", g.l1_m}, {"geometry.l2_m", g.l2_m}, {"geometry.r3_m", g.r3_m},
      {"geometry.l3_m", g.l3_m}, {"geometry.l4_m", g.l4_m}, {"geometry.gravity_mps2", g.gravity_mps2}};
  for (const auto& [name, value] : lengths) {
    if (!finite(value)) return std::string(name) + " must be a finite number";
  }
  if (g.l1_m <= 0.0) return std::string("geometry.l1_m must be positive");
  if (g.l2_m <= 0.0) return std::string("geometry.l2_m must be positive");
  if (g.gravity_mps2 < 0.0) return std::string("geometry.gravity_mps2 must not be negative");
  for (int i = 0; i < kParams; ++i) {
    if (!finite(c.chi[i])) return std::string("chi.") + chiNames()[static_cast<size_t>(i)] + " must be a finite number";
  }
  for (int i : {0, 3, 10}) {  // ZZ1R, ZZ2R, ZZ3: principal inertias about the joint axes
    if (c.chi[i] <= 0.0) return std::string("chi.") + chiNames()[static_cast<size_t>(i)] + " must be positive";
  }
  for (int i = 13; i < kParams; ++i) {
    if (c.chi[i] < 0.0) return std::string("chi.") + chiNames()[static_cast<size_t>(i)] + " must not be negative";
  }
  if (!finite(c.max_session_s) || c.max_session_s <= 0.0 || c.max_session_s > kMaxMaxSession_s)
    return std::string("max_session_s must be a duration in (0, ") +
           std::to_string(static_cast<int>(kMaxMaxSession_s)) + "] s";
  for (size_t j = 0; j < c.joints.size(); ++j) {
    const auto& s = c.joints[j];
    const std::string p = "joints[" + std::to_string(j) + "].";
    const std::pair<const char*, double> fields[] = {{"q_min_rad", s.q_min_rad},
                                                     {"q_max_rad", s.q_max_rad},
                                                     {"transmission_ratio", s.transmission_ratio},
                                                     {"nominal_speed_radps", s.nominal_speed_radps},
                                                     {"nominal_torque_Nm", s.nominal_torque_Nm},
                                                     {"peak_torque_Nm", s.peak_torque_Nm},
                                                     {"motor_inertia_kgm2", s.motor_inertia_kgm2},
                                                     {"torque_constant_NmpA", s.torque_constant_NmpA}};
    for (const auto& [name, value] : fields) {
      if (!finite(value)) return p + name + " must be a finite number";
    }
    if (s.q_max_rad <= s.q_min_rad) return p + "q_max_rad must exceed q_min_rad";
    if (s.q_min_rad < -std::numbers::pi || s.q_max_rad > std::numbers::pi)
      return p + "range of motion must lie within [-pi, pi] rad";
    if (s.transmission_ratio <= 0.0) return p + "transmission_ratio must be positive";
    if (s.nominal_speed_radps <= 0.0) return p + "nominal_speed_radps must be positive";
    if (s.nominal_torque_Nm <= 0.0) return p + "nominal_torque_Nm must be positive";
    if (s.peak_torque_Nm < s.nominal_torque_Nm) return p + "peak_torque_Nm must be at least nominal_torque_Nm";
    if (s.motor_inertia_kgm2 < 0.0) return p + "motor_inertia_kgm2 must not be negative";
    if (s.torque_constant_NmpA < 0.0) return p + "torque_constant_NmpA must not be negative";
  }
  return std::nullopt;
}

}  // namespace ulel::model
