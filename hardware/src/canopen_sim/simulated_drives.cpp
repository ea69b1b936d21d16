#include "ulel/hardware/canopen_sim/simulated_drives.hpp"

#include <stdexcept>
#include <string>

#include "canopen_sim/drive.hpp"
#include "ulel/hardware/canopen/cob_id.hpp"
#include "ulel/hardware/canopen/sdo_client.hpp"

namespace ulel::hardware::canopen_sim {

using namespace canopen;

int SimulatedDrives::checked(int drive) const {
  if (drive < 0 || drive >= kDrives) {
    throw std::invalid_argument("drive index " + std::to_string(drive) + " is outside 0.." +
                                std::to_string(kDrives - 1));
  }
  return drive;
}

DriveProfile SimulatedDrives::profile(const Drive& d) const {
  return config_.profiles[static_cast<std::size_t>(d.index)];
}
double SimulatedDrives::nominal_torque_Nm(const Drive& d) const {
  return config_.plant.device.joints[static_cast<std::size_t>(d.index)].nominal_torque_Nm;
}
double SimulatedDrives::peak_torque_Nm(const Drive& d) const {
  return config_.plant.device.joints[static_cast<std::size_t>(d.index)].peak_torque_Nm;
}

SimulatedDrives::SimulatedDrives(can::SocketCanTransport bus, const SimulatedDrivesConfig& config, std::int64_t now_ns)
    : config_(config), bus_(std::move(bus)), now_ns_(now_ns) {
  for (int i = 0; i < kDrives; ++i) {
    (void)checkedNodeId(config_.nodes[i], ("drive " + std::to_string(i) + " node id").c_str());
    for (int j = 0; j < i; ++j) {
      if (config_.nodes[i] == config_.nodes[j]) {
        throw std::invalid_argument("node id " + std::to_string(config_.nodes[i]) + " is used by two drives");
      }
    }
  }
  sim::PlantConfig pc = config_.plant;
  pc.command_delay = false;  // the bus is the one-period delay (see the header)
  plant_ = std::make_unique<sim::Plant>(pc);
  plant_->reset(config_.q0_rad);
  for (int i = 0; i < kDrives; ++i) {
    const auto& joint = pc.device.joints[static_cast<std::size_t>(i)];
    scaling_[i] =
        config_.scaling_from_device
            ? JointScaling::fromJoint(joint, pc.encoder_counts_per_rev > 0 ? pc.encoder_counts_per_rev : 16384.0)
            : config_.scaling[i];
    if (scaling_[i].rated_torque_uNm == 0 || scaling_[i].counts_per_rev <= 0 || scaling_[i].transmission_ratio <= 0) {
      throw std::invalid_argument("drive " + std::to_string(i) +
                                  " scaling: rated torque, counts and ratio must be positive");
    }
    auto d = std::make_unique<Drive>();
    d->index = i;
    d->node = config_.nodes[i];
    d->device = Cia402Device(config_.cia402);
    d->brake_q_rad = config_.q0_rad[i];
    drives_[i] = std::move(d);
    resetApplication(*drives_[i]);
    resetCommunication(*drives_[i], now_ns);
  }
}

SimulatedDrives::~SimulatedDrives() { stop(); }

bool SimulatedDrives::referenced(int drive) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return drives_[checked(drive)]->referenced;
}

NmtState SimulatedDrives::nmtState(int drive) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return drives_[checked(drive)]->nmt;
}
DriveState SimulatedDrives::cia402State(int drive) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return drives_[checked(drive)]->device.state();
}
const ObjectDictionary& SimulatedDrives::dictionary(int drive) const { return drives_[checked(drive)]->od; }
DriveCounters SimulatedDrives::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counters_;
}
bool SimulatedDrives::brakeEngaged(int drive) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return drives_[checked(drive)]->braked;
}
std::int16_t SimulatedDrives::targetTorquePermille(int drive) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const Drive& d = *drives_[checked(drive)];
  return static_cast<std::int16_t>(d.od.number(profileObjects(profile(d)).setpoint_index, 0).value_or(0));
}
double SimulatedDrives::appliedTorqueNm(int drive) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return drives_[checked(drive)]->applied_torque_Nm;
}

}  // namespace ulel::hardware::canopen_sim
