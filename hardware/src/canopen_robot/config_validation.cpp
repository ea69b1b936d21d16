#include <algorithm>
#include <stdexcept>
#include <string>

#include "ulel/hardware/canopen/bus_load.hpp"
#include "ulel/hardware/canopen/cob_id.hpp"
#include "ulel/hardware/canopen/sdo_client.hpp"
#include "ulel/hardware/canopen_robot_config.hpp"

namespace ulel::hardware {

using namespace canopen;

void validateCanopenRobotConfig(const CanopenRobotConfig& config) {
  if (!(config.period_s >= 1e-3 && config.period_s <= 0.1)) {
    throw std::invalid_argument("period_s must be within 0.001..0.1 s");
  }
  if (auto e = model::validate(config.device)) throw std::invalid_argument("device: " + *e);
  if (!(config.counts_per_rev > 0)) throw std::invalid_argument("counts_per_rev must be positive");
  if (config.master_heartbeat_ms == 0 || config.drive_heartbeat_ms == 0) {
    throw std::invalid_argument("heartbeat periods must be positive");
  }
  if (config.drive_consumer_ms <= config.master_heartbeat_ms) {
    throw std::invalid_argument("drive_consumer_ms must exceed master_heartbeat_ms");
  }
  if (config.master_consumer_ms <= config.drive_heartbeat_ms) {
    throw std::invalid_argument("master_consumer_ms must exceed drive_heartbeat_ms");
  }
  if (config.abort_connection_option < 0 || config.abort_connection_option > 3) {
    throw std::invalid_argument("abort_connection_option must be 0..3");
  }
  (void)checkedNodeId(config.master_node, "master node id");
  for (int j = 0; j < kJoints; ++j) {
    if (config.directions[j] != 1 && config.directions[j] != -1) {
      throw std::invalid_argument("directions[" + std::to_string(j) + "] must be +1 or -1");
    }
    if (config.profiles[j] == DriveProfile::Epos2Current &&
        !(config.device.joints[static_cast<std::size_t>(j)].torque_constant_NmpA > 0.0)) {
      throw std::invalid_argument("joints[" + std::to_string(j) +
                                  "].torque_constant_NmpA must be positive for the epos2 profile (current = torque / "
                                  "(N K_c))");
    }
    const auto& spec = config.device.joints[static_cast<std::size_t>(j)];
    if (!(config.reference_pose_rad[j] >= spec.q_min_rad && config.reference_pose_rad[j] <= spec.q_max_rad)) {
      throw std::invalid_argument("reference_pose_rad[" + std::to_string(j) + "] must lie within the joint's range " +
                                  std::to_string(spec.q_min_rad) + ".." + std::to_string(spec.q_max_rad) + " rad");
    }
  }
  BusLoadConfig load;
  load.bitrate_bps = config.bitrate_bps;
  load.period_s = config.period_s;
  load.drives = kJoints;
  load.heartbeat_period_s = 1e-3 * std::min(config.master_heartbeat_ms, config.drive_heartbeat_ms);
  if (const std::string e = checkBusBudget(load); !e.empty()) throw std::invalid_argument(e);
}

}  // namespace ulel::hardware
