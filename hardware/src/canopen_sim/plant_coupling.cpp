// The drives' coupling to the plant: what the plant shows in the objects (position, velocity, torque actual,
// limit switches, statusword) and the torques the drives apply to it (set-point, quick-stop ramp, brake).
#include <cmath>
#include <numbers>

#include "canopen_sim/drive.hpp"
#include "holding_brake.hpp"
#include "ulel/hardware/canopen/emcy.hpp"

namespace ulel::hardware::canopen_sim {

using namespace canopen;

void SimulatedDrives::refresh(Drive& d) {
  const auto& m = plant_->measurement();
  const auto& truth = plant_->state();
  const auto& spec = config_.plant.device.joints[static_cast<std::size_t>(d.index)];
  const JointScaling& s = scaling_[d.index];
  const bool homing_mode = d.od.number(0x6061, 0).value_or(0) == kHomingMode;
  std::uint16_t sw = d.device.statusword();
  if (homing_mode && d.homing_attained) sw |= kHomingAttained | statusword::kTargetReached;
  if (homing_mode && d.homing_failed) sw |= kHomingError;
  d.od.setNumber(0x6041, 0, sw);
  d.od.setNumber(kReferencedObject, 0, d.referenced ? 1U : 0U);
  d.od.setNumber(0x603F, 0, d.device.errorCode());
  d.od.setNumber(0x1001, 0,
                 d.device.state() == DriveState::Fault ? (d.error_register | kErrGeneric) : d.error_register);
  d.od.setNumber(0x6061, 0, d.od.number(0x6060, 0).value_or(0));
  d.od.setNumber(0x6064, 0, static_cast<std::uint32_t>(s.positionToIncrements(m.q_rad[d.index]) + d.count_shift_inc));
  const double rpm = s.direction * m.dq_radps[d.index] * s.transmission_ratio * 60.0 / (2.0 * std::numbers::pi);
  d.od.setNumber(0x606C, 0, static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(rpm))));
  const double tau_actual = d.motor_active ? truth.tau_motor_Nm[d.index] : 0.0;
  if (profile(d) == DriveProfile::Epos2Current) {
    d.od.setNumber(0x6078, 0, static_cast<std::uint16_t>(s.torqueToMilliamps(tau_actual)));
  } else {
    d.od.setNumber(0x6077, 0, static_cast<std::uint16_t>(s.torqueToPermille(tau_actual)));
  }
  const bool low = d.force_low || truth.q_rad[d.index] <= spec.q_min_rad;
  const bool high = d.force_high || truth.q_rad[d.index] >= spec.q_max_rad;
  d.od.setNumber(0x60FD, 0, (low ? 1U : 0U) | (high ? 2U : 0U));
}

// Torques for the coming period, then the plant advances one period.
void SimulatedDrives::stepPlant() {
  const sim::PlantState& truth = plant_->state();
  const HoldingBrake brake(*plant_, config_.plant, config_.brake_bandwidth_radps);
  Vec3 tau = Vec3::Zero();
  for (auto& dp : drives_) {
    Drive& d = *dp;
    const int j = d.index;
    const DriveState st = d.device.state();
    const ProfileObjects po = profileObjects(profile(d));
    const bool cst = d.od.number(0x6061, 0).value_or(0) == static_cast<std::uint8_t>(po.mode);
    d.motor_active = false;
    if (d.nmt == NmtState::Operational && st == DriveState::OperationEnabled && cst) {
      d.braked = false;
      d.motor_active = true;
      const auto setpoint = static_cast<std::int16_t>(d.od.number(po.setpoint_index, 0).value_or(0));
      tau[j] = profile(d) == DriveProfile::Epos2Current ? scaling_[j].milliampsToTorqueNm(setpoint)
                                                        : scaling_[j].permilleToTorqueNm(setpoint);
    } else if (st == DriveState::QuickStopActive || st == DriveState::FaultReactionActive) {
      d.braked = false;
      d.motor_active = true;
      tau[j] = brake.rampTorqueNm(j);  // the quick-stop ramp
    } else {
      if (!d.braked) d.brake_q_rad = truth.q_rad[j];
      d.braked = true;
      tau[j] = brake.holdTorqueNm(j, d.brake_q_rad);
    }
    d.applied_torque_Nm = tau[j];
  }
  plant_->step(tau);
}

}  // namespace ulel::hardware::canopen_sim
