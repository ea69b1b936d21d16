#include "session/robot_check.hpp"

#include "ulel/hardware/canopen/homing.hpp"

#include <exception>

#include "ulel/hardware/canopen/cob_id.hpp"
#include "ulel/hardware/canopen/sdo_transfer.hpp"

namespace ulel::app {

using namespace hardware::canopen;

DriveState DriveReport::cia402State() const noexcept {
  return statusword ? decodeStatusword(*statusword) : DriveState::Unknown;
}

std::vector<DriveIssue> driveIssues(const DriveReport& d) {
  if (!d.found) return {DriveIssue::NotFound};
  std::vector<DriveIssue> issues;
  if (!d.isCia402Drive()) issues.push_back(DriveIssue::NotCia402Drive);
  const DriveState s = d.cia402State();
  if (s == DriveState::Unknown) issues.push_back(DriveIssue::StateUnknown);
  if (s == DriveState::Fault || s == DriveState::FaultReactionActive) issues.push_back(DriveIssue::Fault);
  if (d.fault_code != 0) issues.push_back(DriveIssue::FaultCode);
  if (d.negative_limit.value_or(false) || d.positive_limit.value_or(false)) issues.push_back(DriveIssue::LimitSwitch);
  return issues;
}

std::vector<std::uint32_t> probeCobIds(const std::array<std::uint8_t, kJoints>& nodes) {
  std::vector<std::uint32_t> ids;
  for (auto n : nodes) {
    ids.push_back(sdoResponseCobId(n));
    ids.push_back(heartbeatCobId(n));
    ids.push_back(emcyCobId(n));
  }
  return ids;
}

std::array<DriveReport, kJoints> probeDrives(hardware::can::SocketCanTransport& bus,
                                             const std::array<std::uint8_t, kJoints>& nodes,
                                             std::int64_t sdo_timeout_ns) {
  std::array<DriveReport, kJoints> out{};
  const auto other = [&](const hardware::can::RxFrame& rx) {
    if (const auto hb = decodeHeartbeat(rx.frame)) {
      for (int i = 0; i < kJoints; ++i) {
        // A boot-up message means the node has just entered Pre-operational.
        if (hb->node == nodes[i]) out[i].nmt = hb->bootUp() ? NmtState::PreOperational : hb->state;
      }
    }
  };
  for (int i = 0; i < kJoints; ++i) {
    DriveReport& d = out[i];
    d.node = nodes[i];
    const auto num = [&](std::uint16_t index, std::uint8_t sub) -> std::optional<std::uint32_t> {
      const auto r = sdoUpload(bus, d.node, index, sub, sdo_timeout_ns, other);
      if (!r.ok()) return std::nullopt;
      return static_cast<std::uint32_t>(fromLeBytes(r.data));
    };
    const auto type = sdoUpload(bus, d.node, 0x1000, 0, sdo_timeout_ns, other);
    if (!type.ok()) {
      d.not_found = type.error;
      continue;
    }
    d.found = true;
    d.device_type = static_cast<std::uint32_t>(fromLeBytes(type.data));
    const auto name = sdoUpload(bus, d.node, 0x1008, 0, sdo_timeout_ns, other);
    if (name.ok()) d.device_name = std::string(name.data.begin(), name.data.end());
    d.vendor_id = num(0x1018, 1).value_or(0);
    d.product_code = num(0x1018, 2).value_or(0);
    d.revision = num(0x1018, 3).value_or(0);
    d.serial = num(0x1018, 4).value_or(0);
    if (const auto sw = num(0x6041, 0)) d.statusword = static_cast<std::uint16_t>(*sw);
    d.fault_code = static_cast<std::uint16_t>(num(0x603F, 0).value_or(0));
    if (const auto inputs = num(0x60FD, 0)) {
      d.negative_limit = (*inputs & 1U) != 0;
      d.positive_limit = (*inputs & 2U) != 0;
    }
    // canopen/homing.hpp: 0x2FF0 = 1 once homed since power-on; a drive without the object is not referenced.
    const auto referenced = num(hardware::canopen::homing::kReferencedObject, 0);
    d.referenced = referenced && (*referenced & 0xFFU) == 1U;
    const auto hb_ms = num(0x1017, 0);
    d.heartbeat_off = hb_ms && *hb_ms == 0;
    // Wait for a heartbeat (the NMT state) for up to two heartbeat periods.
    if (!d.nmt && hb_ms && *hb_ms > 0) {
      const std::int64_t deadline = hardware::can::monotonicNowNs() + 2LL * *hb_ms * 1'000'000 + 10'000'000;
      hardware::can::RxFrame rx;
      while (!d.nmt) {
        const std::int64_t left = deadline - hardware::can::monotonicNowNs();
        if (left <= 0) break;
        if (bus.receive(rx, left) == hardware::can::RxStatus::Frame) other(rx);
      }
    }
  }
  return out;
}

bool RobotCheckReport::passed() const {
  if (!bus_error.empty() || !budget_problem.empty()) return false;
  for (const auto& d : drives)
    if (!driveIssues(d).empty()) return false;
  return true;
}

RobotCheckReport checkCanRobot(const CanRobotBackend& can) {
  RobotCheckReport r;
  const auto& rc = can.can.robot;
  r.interface = can.can.interface;
  r.period_s = rc.period_s;
  r.bitrate_bps = rc.bitrate_bps;
  BusLoadConfig bl;
  bl.bitrate_bps = rc.bitrate_bps;
  bl.period_s = rc.period_s;
  bl.heartbeat_period_s = std::min(rc.master_heartbeat_ms, rc.drive_heartbeat_ms) * 1e-3;
  try {
    r.load = computeBusLoad(bl);
    r.budget_problem = checkBusBudget(bl);
  } catch (const std::invalid_argument& e) {
    r.budget_problem = e.what();
  }
  for (int i = 0; i < kJoints; ++i) r.drives[i].node = rc.nodes[i];
  try {
    hardware::can::OpenOptions o;
    o.cob_ids = probeCobIds(rc.nodes);
    auto bus = can.open_bus ? can.open_bus() : hardware::can::SocketCanTransport::open(can.can.interface, o);
    r.drives = probeDrives(bus, rc.nodes, rc.sdo_timeout_ns);
  } catch (const std::exception& e) {
    r.bus_error = e.what();
  }
  return r;
}

}  // namespace ulel::app
