#pragma once
// Unit conversions between the joint (SI) and an EPOS4 drive in Cyclic
// Synchronous Torque mode (0x6060 = 10), for one joint:
//
//   rated motor torque  0x6076 [uN·m] = K_c I_nom,  I_nom = tau_nom / (N K_c)  (thesis eq. 4.30,
//                                       i = tau / (N K_c)), i.e. tau_nom / N: the joint's nominal
//                                       torque seen at the motor shaft
//   target torque       0x6071 [per mille of 0x6076] = round(1000 d tau_joint / (N 0x6076)),
//                                       saturated to the int16 range
//   torque actual       0x6077 [per mille of 0x6076], same scaling
//   EPOS2 current mode  0x2030 / 0x6078 [mA] = round(1000 d tau_joint / (N K_c)) (eq. 4.30), saturated
//   position actual     0x6064 [increments] = round(d (q - q_offset) / dQ),  dQ = 2 pi / (counts N)
//   (sim/encoder_step.hpp)
//
// with N the transmission ratio, d = +1 or -1 the direction (motor turning positive for a positive
// joint motion or not) and q_offset the joint position at increment 0 (the encoders are incremental).
// The master and the simulated drives both use these; their tests check them against hand computations.
// All functions are RT-safe.
#include <cmath>
#include <cstdint>

#include "ulel/model/device_config.hpp"
#include "ulel/sim/encoder_step.hpp"

namespace ulel::hardware::canopen {

struct JointScaling {
  double transmission_ratio = 1.0;     ///< N
  std::uint32_t rated_torque_uNm = 1;  ///< 0x6076, motor side
  double counts_per_rev = 16384.0;     ///< motor-side encoder increments per revolution (quadrature counts)
  int direction = 1;                   ///< +1 or -1
  double offset_rad = 0.0;             ///< joint position at increment 0
  double torque_constant_NmpA = 1.0;   ///< K_c, motor side (EPOS2 current mode)

  /// From the device data of one joint. counts_per_rev > 0.
  [[nodiscard]] static JointScaling fromJoint(const model::JointSpec& j, double counts_per_rev, int direction = 1,
                                              double offset_rad = 0.0) noexcept {
    JointScaling s;
    s.transmission_ratio = j.transmission_ratio;
    const double i_nom_A = j.nominal_torque_Nm / (j.transmission_ratio * j.torque_constant_NmpA);
    s.rated_torque_uNm = static_cast<std::uint32_t>(std::lround(j.torque_constant_NmpA * i_nom_A * 1e6));
    s.counts_per_rev = counts_per_rev;
    s.direction = direction >= 0 ? 1 : -1;
    s.offset_rad = offset_rad;
    s.torque_constant_NmpA = j.torque_constant_NmpA;
    return s;
  }

  /// Joint torque per unit of 0x6071/0x6077 (one per mille of the rated torque), N·m.
  [[nodiscard]] double torquePerPermilleNm() const noexcept {
    return 1e-3 * static_cast<double>(rated_torque_uNm) * 1e-6 * transmission_ratio;
  }
  [[nodiscard]] std::int16_t torqueToPermille(double tau_joint_Nm) const noexcept {
    const double v = direction * tau_joint_Nm / torquePerPermilleNm();
    if (!std::isfinite(v)) return 0;
    if (v >= 32767.0) return 32767;
    if (v <= -32768.0) return -32768;
    return static_cast<std::int16_t>(std::lround(v));
  }
  [[nodiscard]] double permilleToTorqueNm(std::int16_t permille) const noexcept {
    return direction * static_cast<double>(permille) * torquePerPermilleNm();
  }
  /// EPOS2 current mode: motor current for a joint torque, mA (eq. 4.30), saturated to int16.
  [[nodiscard]] std::int16_t torqueToMilliamps(double tau_joint_Nm) const noexcept {
    const double v = 1e3 * direction * tau_joint_Nm / (transmission_ratio * torque_constant_NmpA);
    if (!std::isfinite(v)) return 0;
    if (v >= 32767.0) return 32767;
    if (v <= -32768.0) return -32768;
    return static_cast<std::int16_t>(std::lround(v));
  }
  [[nodiscard]] double milliampsToTorqueNm(std::int16_t mA) const noexcept {
    return direction * 1e-3 * static_cast<double>(mA) * transmission_ratio * torque_constant_NmpA;
  }
  /// Joint angle per increment dQ, rad.
  [[nodiscard]] double radPerIncrement() const noexcept {
    return sim::encoderStep_rad(counts_per_rev, transmission_ratio);
  }
  [[nodiscard]] std::int32_t positionToIncrements(double q_rad) const noexcept {
    const double v = direction * (q_rad - offset_rad) / radPerIncrement();
    if (!std::isfinite(v) || std::fabs(v) > 2.0e9) return 0;
    return static_cast<std::int32_t>(std::lround(v));
  }
  [[nodiscard]] double incrementsToPosition(std::int32_t inc) const noexcept {
    return offset_rad + direction * static_cast<double>(inc) * radPerIncrement();
  }
};

}  // namespace ulel::hardware::canopen
