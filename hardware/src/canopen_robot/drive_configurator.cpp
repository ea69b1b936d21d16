// The CAN robot's SDO set-up of each drive (configure()): identity, rated torque, PDOs, heartbeats, options and
// mode, the "position referenced" flag; and the SDO writes of the referencing.
#include <string>
#include <vector>

#include "canopen_robot/hex_text.hpp"
#include "ulel/hardware/canopen/homing.hpp"
#include "ulel/hardware/canopen/pdo_mapping.hpp"
#include "ulel/hardware/canopen/sdo_client.hpp"
#include "ulel/hardware/canopen/sdo_transfer.hpp"
#include "ulel/hardware/canopen_robot.hpp"

namespace ulel::hardware {

using namespace canopen;

namespace {
// The master's heartbeat when it is due, between the SDO transfers of a lifecycle step (referencing): the drives'
// consumers (0x1016) are armed once configure() has run, and an SDO phase may outlast their timeout (a slow bus).
void keepAlive(can::SocketCanTransport& bus, const CanopenRobotConfig& config, std::int64_t& last_ns) noexcept {
  const std::int64_t now = can::monotonicNowNs();
  if (now - last_ns < config.master_heartbeat_ms * 1'000'000LL) return;
  (void)bus.send(heartbeatFrame(config.master_node, NmtState::Operational));
  last_ns = now;
}
}  // namespace

bool CanopenRobot::configureDrive(int i) {
  const int node = config_.nodes[i];
  const std::int64_t to = config_.sdo_timeout_ns;
  const auto other = [this](const can::RxFrame& rx) { dispatch(rx, can::monotonicNowNs()); };
  const auto up = [&](std::uint16_t index, std::uint8_t sub, std::uint32_t& value) {
    const auto r = sdoUpload(bus_, node, index, sub, to, other);
    if (!r.ok()) {
      last_error_ = r.error;
      return false;
    }
    value = static_cast<std::uint32_t>(fromLeBytes(r.data));
    return true;
  };
  const auto down = [&](std::uint16_t index, std::uint8_t sub, std::uint32_t value, int size) {
    const auto r = sdoDownload(bus_, node, index, sub, leBytes(value, size), to, other);
    if (!r.ok()) last_error_ = r.error;
    return r.ok();
  };
  DriveInfo& info = info_[i];
  info.node = static_cast<std::uint8_t>(node);
  if (!up(0x1000, 0, info.device_type)) return false;
  if ((info.device_type & 0xFFFF) != 402) {
    last_error_ =
        "drive node " + std::to_string(node) + ": device type " + hex(info.device_type) + " is not a CiA 402 drive";
    return false;
  }
  if (!up(0x1018, 1, info.vendor_id) || !up(0x1018, 2, info.product_code) || !up(0x1018, 3, info.revision) ||
      !up(0x1018, 4, info.serial)) {
    return false;
  }
  const DriveProfile profile = config_.profiles[i];
  const ProfileObjects objects = profileObjects(profile);
  const auto expected = scaling_[i].rated_torque_uNm;
  if (profile == DriveProfile::Epos4Cst && !up(0x6076, 0, info.rated_torque_uNm)) return false;
  if (profile == DriveProfile::Epos4Cst && info.rated_torque_uNm != expected) {
    last_error_ = "drive node " + std::to_string(node) +
                  ": rated torque 0x6076 = " + std::to_string(info.rated_torque_uNm) +
                  " uN·m, the device configuration gives " + std::to_string(expected) + " uN·m (joints[" +
                  std::to_string(i) + "])";
    return false;
  }
  std::vector<SdoWrite> writes = pdoConfigurationWrites(profileRpdo1(profile), node, 1);
  const auto t = pdoConfigurationWrites(profileTpdo1(profile), node, 1);
  writes.insert(writes.end(), t.begin(), t.end());
  writes.push_back({0x1017, 0, config_.drive_heartbeat_ms, 2});
  writes.push_back({0x1016, 1, (static_cast<std::uint32_t>(config_.master_node) << 16) | config_.drive_consumer_ms, 4});
  writes.push_back({0x605A, 0, static_cast<std::uint16_t>(config_.quick_stop_option), 2});
  writes.push_back({0x6007, 0, static_cast<std::uint16_t>(config_.abort_connection_option), 2});
  writes.push_back({objects.setpoint_index, 0, 0, 2});
  writes.push_back({0x6060, 0, static_cast<std::uint8_t>(objects.mode), 1});
  for (const auto& w : writes) {
    if (!down(w.index, w.sub, w.value, w.size)) {
      last_error_ += std::string(" (joints[") + std::to_string(i) + "] profile " + toString(profile) + ")";
      return false;
    }
  }
  std::uint32_t mode = 0;
  if (!up(0x6061, 0, mode)) return false;
  if (static_cast<std::int8_t>(mode & 0xFF) != objects.mode) {
    last_error_ =
        "drive node " + std::to_string(node) +
        ": mode display 0x6061 = " + std::to_string(static_cast<std::int8_t>(mode & 0xFF)) + " after selecting " +
        (profile == DriveProfile::Epos2Current ? "maxon current mode (-3)" : "cyclic synchronous torque (10)") +
        " (joints[" + std::to_string(i) + "] profile " + toString(profile) + ")";
    return false;
  }
  // Still referenced since the last homing? (canopen/homing.hpp: no such object -> not referenced)
  const auto ref = sdoUpload(bus_, node, homing::kReferencedObject, 0, to, other);
  if (!ref.ok() && ref.abort_code == 0) {  // no answer at all: the transfer failed
    last_error_ = ref.error;
    return false;
  }
  referenced_[i] = ref.ok() && (fromLeBytes(ref.data) & 0xFF) == 1;
  return true;
}

bool CanopenRobot::sdoWrite(int i, std::uint16_t index, std::uint32_t value, int size) {
  const auto other = [this](const can::RxFrame& rx) {
    dispatch(rx, can::monotonicNowNs());
    keepAlive(bus_, config_, last_master_heartbeat_ns_);
  };
  keepAlive(bus_, config_, last_master_heartbeat_ns_);
  const auto r = sdoDownload(bus_, config_.nodes[i], index, 0, leBytes(value, size), config_.sdo_timeout_ns, other);
  if (!r.ok()) last_error_ = r.error + " (joints[" + std::to_string(i) + "])";
  return r.ok();
}

bool CanopenRobot::selectMode(int i, std::int8_t mode) {
  if (!sdoWrite(i, 0x6060, static_cast<std::uint8_t>(mode), 1)) return false;
  const auto other = [this](const can::RxFrame& rx) {
    dispatch(rx, can::monotonicNowNs());
    keepAlive(bus_, config_, last_master_heartbeat_ns_);
  };
  keepAlive(bus_, config_, last_master_heartbeat_ns_);
  const auto r = sdoUpload(bus_, config_.nodes[i], 0x6061, 0, config_.sdo_timeout_ns, other);
  if (!r.ok()) {
    last_error_ = r.error;
    return false;
  }
  const auto shown = static_cast<std::int8_t>(fromLeBytes(r.data) & 0xFF);
  if (shown != mode) {
    last_error_ = "drive node " + std::to_string(config_.nodes[i]) +
                  ": mode display 0x6061 = " + std::to_string(shown) + " after selecting mode " + std::to_string(mode);
    return false;
  }
  return true;
}

}  // namespace ulel::hardware
