// One drive: its CiA 402 state machine (controlword, reset) and the homing (header comment of
// simulated_drives.hpp).
#include "canopen_sim/drive.hpp"

namespace ulel::hardware::canopen_sim {

using namespace canopen;

void SimulatedDrives::resetApplication(Drive& d) {
  d.device = Cia402Device(config_.cia402);
  d.count_shift_inc = config_.power_on_count_inc[static_cast<std::size_t>(d.index)];
  d.referenced = false;
  d.homing_requested = d.homing_attained = d.homing_failed = false;
  d.rpdo_pending = false;
  d.braked = true;
  d.brake_q_rad = plant_->state().q_rad[d.index];
}

void SimulatedDrives::applyRpdo(Drive& d, std::int64_t now_ns) {
  if (!d.rpdo_pending) return;
  d.rpdo_pending = false;
  for (int k = 0; k < d.rpdo_mapping.count; ++k) {
    const PdoEntry& e = d.rpdo_mapping.entries[static_cast<std::size_t>(k)];
    const std::uint64_t v = d.rpdo_raw[static_cast<std::size_t>(k)];
    d.od.setNumber(e.index, e.sub, v);
    if (e.index == 0x6040) onControlword(d, static_cast<std::uint16_t>(v), now_ns);
  }
}

void SimulatedDrives::onControlword(Drive& d, std::uint16_t cw, std::int64_t now_ns) {
  const bool was_start = (d.last_cw_homing & kHomingStart) != 0;
  d.last_cw_homing = cw;
  d.device.onControlword(cw, now_ns);
  const bool homing_mode = d.od.number(0x6061, 0).value_or(0) == kHomingMode;
  if (!homing_mode) return;
  if ((cw & kHomingStart) != 0 && !was_start && d.device.state() == DriveState::OperationEnabled) {
    d.homing_requested = true;  // CiA 402: a rising edge of bit 4 starts the homing
    d.homing_attained = d.homing_failed = false;
  } else if ((cw & kHomingStart) == 0) {
    d.homing_requested = false;  // bit 4 back to 0 interrupts a homing that has not run
  }
}

// Method 37 (35): the current position becomes the home position, 0x6064 reads the profile's home position object
// there. These drives do not move to a home: a non-zero home move distance is a homing error (a real drive would
// move the arm by it).
void SimulatedDrives::runHoming(Drive& d) {
  d.homing_requested = false;
  const canopen::ProfileObjects objects = profileObjects(profile(d));
  if (d.inject_homing_error || d.device.state() != DriveState::OperationEnabled ||
      d.od.number(objects.home_move_index, 0).value_or(0) != 0) {
    d.homing_failed = true;
    return;
  }
  const std::int32_t home = static_cast<std::int32_t>(d.od.number(objects.home_position_index, 0).value_or(0));
  const std::int32_t raw = scaling_[d.index].positionToIncrements(plant_->measurement().q_rad[d.index]);
  d.count_shift_inc = home - raw;
  d.referenced = true;
  d.homing_attained = true;
}

}  // namespace ulel::hardware::canopen_sim
