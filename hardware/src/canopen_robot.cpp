#include "ulel/hardware/canopen_robot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "ulel/hardware/canopen/bus_load.hpp"
#include "ulel/hardware/canopen/cob_id.hpp"
#include "ulel/hardware/canopen/emcy.hpp"
#include "ulel/hardware/canopen/homing.hpp"
#include "ulel/hardware/canopen/pdo_mapping.hpp"
#include "ulel/hardware/canopen/sdo_client.hpp"
#include "ulel/hardware/canopen/sdo_transfer.hpp"

namespace ulel::hardware {

using namespace canopen;
using session::BackendState;
using session::BackendStatus;

namespace {
std::string hex(std::uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%04X", v);
  return b;
}
session::DriveState driveState(Cia402State s) noexcept {
  switch (s) {
    case Cia402State::Unknown:
      return session::DriveState::Unknown;
    case Cia402State::NotReadyToSwitchOn:
      return session::DriveState::NotReadyToSwitchOn;
    case Cia402State::SwitchOnDisabled:
      return session::DriveState::SwitchOnDisabled;
    case Cia402State::ReadyToSwitchOn:
      return session::DriveState::ReadyToSwitchOn;
    case Cia402State::SwitchedOn:
      return session::DriveState::SwitchedOn;
    case Cia402State::OperationEnabled:
      return session::DriveState::OperationEnabled;
    case Cia402State::QuickStopActive:
      return session::DriveState::QuickStopActive;
    case Cia402State::FaultReactionActive:
      return session::DriveState::FaultReactionActive;
    case Cia402State::Fault:
      return session::DriveState::Fault;
  }
  return session::DriveState::Unknown;
}
std::uint16_t driveWarnings(const Cia402Tracker& t) noexcept {
  std::uint16_t w = 0;
  if (t.statuswordsSeen() == 0) return w;
  if (t.warning()) w |= session::drive_warning::kWarning;
  if (t.internalLimitActive()) w |= session::drive_warning::kInternalLimit;
  if (!t.remote()) w |= session::drive_warning::kNotRemote;
  return w;
}
// The master's heartbeat when it is due, between the SDO transfers of a lifecycle step (referencing): the drives'
// consumers (0x1016) are armed once configure() has run, and an SDO phase may outlast their timeout (a slow bus).
void keepAlive(can::SocketCanTransport& bus, const CanopenRobotConfig& config, std::int64_t& last_ns) noexcept {
  const std::int64_t now = can::monotonicNowNs();
  if (now - last_ns < config.master_heartbeat_ms * 1'000'000LL) return;
  (void)bus.send(heartbeatFrame(config.master_node, NmtState::Operational));
  last_ns = now;
}
constexpr std::uint16_t kNegativeLimitSwitch = 0x8A84;
constexpr std::uint16_t kPositiveLimitSwitch = 0x8A85;
}  // namespace

const char* toString(SafeStopCause c) noexcept {
  switch (c) {
    case SafeStopCause::None:
      return "none";
    case SafeStopCause::DriveFault:
      return "drive fault";
    case SafeStopCause::Emcy:
      return "emergency message";
    case SafeStopCause::CommTimeout:
      return "communication timeout";
    case SafeStopCause::BusOff:
      return "CAN bus-off";
    case SafeStopCause::TxStall:
      return "CAN TX queue stalled";
  }
  return "?";
}

void CanopenRobot::latchSafeStop(SafeStopCause cause, int joint) noexcept {
  if (safe_stop_.active()) return;
  safe_stop_.cause = cause;
  safe_stop_.joint = joint;
  safe_stop_.emcy_code = joint >= 0 ? emcy_code_[joint] : 0;
  char text[160];
  if (joint >= 0) {
    std::snprintf(text, sizeof text,
                  "safe stop: %s on drive node %d (EMCY 0x%04X); drives quick-stopped with zero torque",
                  toString(cause), config_.nodes[joint], safe_stop_.emcy_code);
  } else {
    std::snprintf(text, sizeof text, "safe stop: %s; drives quick-stopped with zero torque", toString(cause));
  }
  safe_stop_text_ = static_cast<const char*>(text);
}

CanopenRobot::CanopenRobot(can::SocketCanTransport bus, const CanopenRobotConfig& config)
    : bus_(std::move(bus)), config_(config), exchange_(config.nodes, kJoints) {
  if (!(config_.period_s >= 1e-3 && config_.period_s <= 0.1)) {
    throw std::invalid_argument("period_s must be within 0.001..0.1 s");
  }
  if (auto e = model::validate(config_.device)) throw std::invalid_argument("device: " + *e);
  if (!(config_.counts_per_rev > 0)) throw std::invalid_argument("counts_per_rev must be positive");
  if (config_.master_heartbeat_ms == 0 || config_.drive_heartbeat_ms == 0) {
    throw std::invalid_argument("heartbeat periods must be positive");
  }
  if (config_.drive_consumer_ms <= config_.master_heartbeat_ms) {
    throw std::invalid_argument("drive_consumer_ms must exceed master_heartbeat_ms");
  }
  if (config_.master_consumer_ms <= config_.drive_heartbeat_ms) {
    throw std::invalid_argument("master_consumer_ms must exceed drive_heartbeat_ms");
  }
  if (config_.abort_connection_option < 0 || config_.abort_connection_option > 3) {
    throw std::invalid_argument("abort_connection_option must be 0..3");
  }
  (void)checkedNodeId(config_.master_node, "master node id");
  for (int j = 0; j < kJoints; ++j) {
    if (config_.directions[j] != 1 && config_.directions[j] != -1) {
      throw std::invalid_argument("directions[" + std::to_string(j) + "] must be +1 or -1");
    }
    if (config_.profiles[j] == DriveProfile::Epos2Current &&
        !(config_.device.joints[static_cast<std::size_t>(j)].torque_constant_NmpA > 0.0)) {
      throw std::invalid_argument("joints[" + std::to_string(j) +
                                  "].torque_constant_NmpA must be positive for the epos2 profile (current = torque / "
                                  "(N K_c))");
    }
    const auto& spec = config_.device.joints[static_cast<std::size_t>(j)];
    if (!(config_.reference_pose_rad[j] >= spec.q_min_rad && config_.reference_pose_rad[j] <= spec.q_max_rad)) {
      throw std::invalid_argument("reference_pose_rad[" + std::to_string(j) + "] must lie within the joint's range " +
                                  std::to_string(spec.q_min_rad) + ".." + std::to_string(spec.q_max_rad) + " rad");
    }
    scaling_[j] = JointScaling::fromJoint(config_.device.joints[static_cast<std::size_t>(j)], config_.counts_per_rev,
                                          config_.directions[j], config_.offsets_rad[j]);
  }
  BusLoadConfig load;
  load.bitrate_bps = config_.bitrate_bps;
  load.period_s = config_.period_s;
  load.drives = kJoints;
  load.heartbeat_period_s = 1e-3 * std::min(config_.master_heartbeat_ms, config_.drive_heartbeat_ms);
  if (const std::string e = checkBusBudget(load); !e.empty()) throw std::invalid_argument(e);
  period_ns_ = std::llround(config_.period_s * 1e9);
  heartbeat_every_ = std::max(1, static_cast<int>(std::lround(config_.master_heartbeat_ms * 1e-3 / config_.period_s)));
  velocity_alpha_ = config_.velocity_filter_cutoff_hz > 0
                        ? 1.0 - std::exp(-2.0 * std::numbers::pi * config_.velocity_filter_cutoff_hz * config_.period_s)
                        : 1.0;
  resetMonitors();
}

void CanopenRobot::resetMonitors(bool keep_armed) noexcept {
  for (int j = 0; j < kJoints; ++j) {
    const bool seen = monitors_[j].seen();
    const NmtState last = monitors_[j].state();
    monitors_[j] =
        HeartbeatMonitor(config_.nodes[j], static_cast<std::int64_t>(config_.master_consumer_ms) * 1'000'000);
    // activate() restarts the monitors on the cyclic clock (0 from here). A drive whose heartbeat start-up
    // saw stays armed, as if that heartbeat came at 0: one that falls silent right after activate() (before
    // its next heartbeat) still expires within the consumer time, instead of never arming.
    if (keep_armed && seen) (void)monitors_[j].onFrame(heartbeatFrame(config_.nodes[j], last), 0);
  }
}

BackendStatus CanopenRobot::fail(const std::string& message, bool to_error) {
  last_error_ = message;
  if (to_error) state_ = BackendState::Error;
  return BackendStatus::Error;
}

void CanopenRobot::dispatch(const can::RxFrame& rx, std::int64_t now_ns) noexcept {
  const can_frame& f = rx.frame;
  if (exchange_.onFrame(f, rx.rx_time_mono_ns)) return;
  if (const auto hb = decodeHeartbeat(f); hb && hb->bootUp()) {
    for (int j = 0; j < kJoints; ++j) {
      if (hb->node == config_.nodes[j]) referenced_[j] = false;  // the drive restarted: its count is new
    }
  }
  for (int j = 0; j < kJoints; ++j) {
    if (monitors_[j].onFrame(f, now_ns)) return;
  }
  if (const auto e = decodeEmcy(f)) {
    for (int j = 0; j < kJoints; ++j) {
      if (config_.nodes[j] != e->node) continue;
      emcy_code_[j] = e->error_code;
      if (e->error_code != 0) emcy_error_[j] = true;
    }
  }
}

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

// Cycles with controlword bit 4 until every drive reports homing attained (bit 12) or one a homing error (bit 13).
bool CanopenRobot::runHoming(std::string& why) {
  const std::int64_t deadline = can::monotonicNowNs() + config_.lifecycle_timeout_ns;
  const std::array<Cia402Goal, kJoints> enabled{Cia402Goal::OperationEnabled, Cia402Goal::OperationEnabled,
                                                Cia402Goal::OperationEnabled};
  exchange_.setModeBits(homing::kControlwordStart);
  std::array<int, kJoints> started{};  // cycles since bit 4 went out to the drive in Operation enabled
  can::RxFrame rx;
  bool ok = false;
  for (;;) {
    bool done = true;
    for (int j = 0; j < kJoints; ++j) {
      const Cia402Tracker& t = exchange_.tracker(j);
      if (t.state() == Cia402State::Fault || t.state() == Cia402State::FaultReactionActive) {
        why = "drive node " + std::to_string(config_.nodes[j]) + " faulted during the homing (EMCY " +
              hex(emcy_code_[j]) + ": " + describeEmcyErrorCode(emcy_code_[j]) + ")";
        exchange_.setModeBits(0);
        return false;
      }
      // The statusword of a SYNC at least one cycle after the start (never the state before it).
      const bool seen = started[j] >= 2 && exchange_.sample(j).fresh;
      if (seen && (t.statusword() & homing::kStatuswordError) != 0) {
        why = "drive node " + std::to_string(config_.nodes[j]) + ": homing error (statusword bit 13, method " +
              std::to_string(homing::kMethodCurrentPosition) + ", joints[" + std::to_string(j) + "])";
        exchange_.setModeBits(0);
        return false;
      }
      done = done && seen && (t.statusword() & homing::kStatuswordAttained) != 0;
    }
    if (done) {
      ok = true;
      break;
    }
    std::int64_t now = can::monotonicNowNs();
    if (now >= deadline) {
      why = "homing timed out: ";
      for (int j = 0; j < kJoints; ++j) {
        why += std::string(j ? ", " : "") + "node " + std::to_string(config_.nodes[j]) + " " +
               toString(exchange_.tracker(j).state()) + " (statusword " + hex(exchange_.tracker(j).statusword()) + ")";
      }
      break;
    }
    const bool hb = now - last_master_heartbeat_ns_ >= config_.master_heartbeat_ms * 1'000'000LL;
    if (hb) last_master_heartbeat_ns_ = now;
    for (int j = 0; j < kJoints; ++j) {
      if (started[j] > 0 || exchange_.tracker(j).state() == Cia402State::OperationEnabled) ++started[j];
    }
    if (!sendCycle({0, 0, 0}, enabled, false, hb)) {
      why = "the CAN transport failed";
      break;
    }
    const std::int64_t end = now + period_ns_;
    while ((now = can::monotonicNowNs()) < end) {
      if (bus_.receive(rx, end - now) == can::RxStatus::Frame) dispatch(rx, now);
    }
  }
  exchange_.setModeBits(0);
  return ok;
}

BackendStatus CanopenRobot::referenceAtConfirmedPose() {
  if (state_ != BackendState::Inactive) {
    last_error_ =
        std::string("referencing in state ") + toString(state_) + " (it needs the drives configured, inactive)";
    return BackendStatus::NotActive;
  }
  if (safe_stop_.active()) {
    last_error_ = safe_stop_text_.str() + "; acknowledge it (recover) before referencing";
    return BackendStatus::Error;
  }
  referenced_ = {};
  std::string why;
  bool homed = true;
  for (int i = 0; i < kJoints && homed; ++i) {
    const auto home = static_cast<std::uint32_t>(scaling_[i].positionToIncrements(config_.reference_pose_rad[i]));
    const canopen::ProfileObjects objects = canopen::profileObjects(config_.profiles[i]);
    homed = sdoWrite(i, objects.home_move_index, 0U, 4) && sdoWrite(i, objects.home_position_index, home, 4) &&
            sdoWrite(i, homing::kMethodObject, static_cast<std::uint8_t>(homing::kMethodCurrentPosition), 1) &&
            selectMode(i, homing::kMode);
    if (!homed) why = last_error_.str();
  }
  if (homed) {
    const std::array<Cia402Goal, kJoints> enabled{Cia402Goal::OperationEnabled, Cia402Goal::OperationEnabled,
                                                  Cia402Goal::OperationEnabled};
    homed = runUntil(enabled, false, why) && runHoming(why);
  }
  std::array<bool, kJoints> referenced{};
  for (int j = 0; j < kJoints && homed; ++j) {
    const double q = scaling_[j].incrementsToPosition(exchange_.sample(j).position_inc);
    if (std::fabs(q - config_.reference_pose_rad[j]) > kReferenceCheckToleranceRad) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "drive node %d: after the homing the position reads %.4f rad, not the reference %.4f rad "
                    "(home position not applied?)",
                    config_.nodes[j], q, config_.reference_pose_rad[j]);
      why = text;
      homed = false;
    }
    referenced[j] = true;
  }
  // Always back: brakes (Switched on), power stage off, the cyclic mode of the profile.
  std::string back;
  const std::array<Cia402Goal, kJoints> on{Cia402Goal::SwitchedOn, Cia402Goal::SwitchedOn, Cia402Goal::SwitchedOn};
  const std::array<Cia402Goal, kJoints> off{Cia402Goal::Disabled, Cia402Goal::Disabled, Cia402Goal::Disabled};
  bool restored = runUntil(on, false, back) && runUntil(off, false, back);
  for (int i = 0; i < kJoints && restored; ++i) {
    restored = selectMode(i, profileObjects(config_.profiles[i]).mode);
    if (!restored) back = last_error_.str();
  }
  if (!homed || !restored) {
    last_error_ = "referencing failed: " + (homed ? back : why) + (homed || restored ? "" : "; then: " + back);
    return BackendStatus::Error;
  }
  referenced_ = referenced;
  last_error_.clear();
  return BackendStatus::Ok;
}

BackendStatus CanopenRobot::configure() {
  if (state_ != BackendState::Unconfigured) {
    last_error_ = std::string("configure() in state ") + toString(state_);
    return BackendStatus::NotActive;
  }
  emcy_error_ = {};  // what the drives reported before this start-up (the safe stop latch is separate)
  // Reset communication, then wait for the three boot-ups.
  if (bus_.send(nmtFrame(NmtCommand::ResetCommunication, 0)) != can::SendStatus::Ok) {
    return fail("NMT reset communication could not be sent", false);
  }
  std::array<bool, kJoints> booted{};
  const std::int64_t deadline = can::monotonicNowNs() + config_.lifecycle_timeout_ns;
  can::RxFrame rx;
  while (!(booted[0] && booted[1] && booted[2])) {
    const std::int64_t left = deadline - can::monotonicNowNs();
    if (left <= 0) {
      std::string missing;
      for (int j = 0; j < kJoints; ++j) {
        if (!booted[j]) missing += (missing.empty() ? "" : ", ") + std::to_string(config_.nodes[j]);
      }
      return fail("no boot-up from drive node(s) " + missing + " after NMT reset communication", false);
    }
    if (bus_.receive(rx, left) != can::RxStatus::Frame) continue;
    if (const auto hb = decodeHeartbeat(rx.frame); hb && hb->bootUp()) {
      for (int j = 0; j < kJoints; ++j) booted[j] = booted[j] || hb->node == config_.nodes[j];
    }
  }
  for (int i = 0; i < kJoints; ++i) {
    if (!configureDrive(i)) return fail(last_error_.str(), false);
  }
  if (bus_.send(nmtFrame(NmtCommand::Start, 0)) != can::SendStatus::Ok) {
    return fail("NMT start could not be sent", false);
  }
  resetMonitors();
  std::array<bool, kJoints> operational{};
  const std::int64_t deadline2 = can::monotonicNowNs() + config_.lifecycle_timeout_ns;
  while (!(operational[0] && operational[1] && operational[2])) {
    const std::int64_t now = can::monotonicNowNs();
    if (now >= deadline2) return fail("a drive did not report Operational after NMT start", false);
    if (now - last_master_heartbeat_ns_ >= config_.master_heartbeat_ms * 1'000'000LL) {
      (void)bus_.send(heartbeatFrame(config_.master_node, NmtState::Operational));
      last_master_heartbeat_ns_ = now;
    }
    if (bus_.receive(rx, 1'000'000) != can::RxStatus::Frame) continue;
    dispatch(rx, can::monotonicNowNs());
    for (int j = 0; j < kJoints; ++j) {
      operational[j] = monitors_[j].seen() && monitors_[j].state() == NmtState::Operational;
    }
  }
  last_error_.clear();
  state_ = BackendState::Inactive;
  return BackendStatus::Ok;
}

bool CanopenRobot::sendCycle(const std::array<std::int16_t, kJoints>& torque,
                             const std::array<Cia402Goal, kJoints>& goals, bool fault_reset, bool heartbeat) noexcept {
  std::array<can_frame, kMaxDrives> rpdos{};
  exchange_.buildRpdos(torque, goals, fault_reset, rpdos);
  bool ok = true;
  for (const auto& f : rpdos) ok = bus_.send(f) != can::SendStatus::Error && ok;
  if (heartbeat)
    ok = bus_.send(heartbeatFrame(config_.master_node, NmtState::Operational)) != can::SendStatus::Error && ok;
  ok = bus_.send(syncFrame()) != can::SendStatus::Error && ok;
  exchange_.beginCycle();
  return ok;
}

bool CanopenRobot::runUntil(const std::array<Cia402Goal, kJoints>& goals, bool fault_reset, std::string& why) {
  const std::int64_t deadline = can::monotonicNowNs() + config_.lifecycle_timeout_ns;
  can::RxFrame rx;
  for (;;) {
    bool done = true;
    for (int j = 0; j < kJoints; ++j) {
      const Cia402State s = exchange_.tracker(j).state();
      done = done && exchange_.tracker(j).statuswordsSeen() > 0 && reached(s, goals[j]);
      if (s == Cia402State::Fault && !fault_reset) {
        why = "drive node " + std::to_string(config_.nodes[j]) + " is in Fault (0x603F / EMCY " + hex(emcy_code_[j]) +
              ": " + describeEmcyErrorCode(emcy_code_[j]) + "); acknowledge the fault to reset it";
        return false;
      }
    }
    if (done) return true;
    std::int64_t now = can::monotonicNowNs();
    if (now >= deadline) {
      why = "CiA 402 transition timed out: ";
      for (int j = 0; j < kJoints; ++j) {
        why += std::string(j ? ", " : "") + "node " + std::to_string(config_.nodes[j]) + " " +
               toString(exchange_.tracker(j).state()) + " (goal " + toString(goals[j]) + ")";
      }
      return false;
    }
    const bool hb = now - last_master_heartbeat_ns_ >= config_.master_heartbeat_ms * 1'000'000LL;
    if (hb) last_master_heartbeat_ns_ = now;
    if (!sendCycle({0, 0, 0}, goals, fault_reset, hb)) {
      why = "the CAN transport failed";
      return false;
    }
    const std::int64_t end = now + period_ns_;
    while ((now = can::monotonicNowNs()) < end) {
      if (bus_.receive(rx, end - now) == can::RxStatus::Frame) dispatch(rx, now);
    }
  }
}

BackendStatus CanopenRobot::activate() {
  if (state_ != BackendState::Inactive) {
    last_error_ = std::string("activate() in state ") + toString(state_);
    return BackendStatus::NotActive;
  }
  if (safe_stop_.active()) {
    last_error_ = safe_stop_text_.str() + "; acknowledge it (recover) before enabling the drives";
    return BackendStatus::Error;
  }
  std::string why;
  const std::array<Cia402Goal, kJoints> on{Cia402Goal::SwitchedOn, Cia402Goal::SwitchedOn, Cia402Goal::SwitchedOn};
  if (!runUntil(on, false, why)) return fail(why, false);
  // One more SYNC, so that the first read() has this period's samples.
  (void)sendCycle({0, 0, 0}, on, false, false);
  resetMonitors(true);  // cyclic time from here on: cycles x period
  cycles_ = 0;
  missed_ = 0;
  have_prev_ = false;
  last_ = session::JointState{};
  quick_stop_ = false;
  quick_stop_active_since_.fill(0);
  last_error_.clear();
  state_ = BackendState::Active;
  return BackendStatus::Ok;
}

BackendStatus CanopenRobot::deactivate() {
  if (state_ != BackendState::Active) {
    last_error_ = std::string("deactivate() in state ") + toString(state_);
    return BackendStatus::NotActive;
  }
  std::string why;
  const std::array<Cia402Goal, kJoints> on{Cia402Goal::SwitchedOn, Cia402Goal::SwitchedOn, Cia402Goal::SwitchedOn};
  const std::array<Cia402Goal, kJoints> off{Cia402Goal::Disabled, Cia402Goal::Disabled, Cia402Goal::Disabled};
  state_ = BackendState::Inactive;
  // Brakes first (Switched on engages them), then the power stage off. After a safe stop the drives are
  // quick-stopped or disabled already: never power them up again on the way out.
  const bool stopped = safe_stop_.active() || quick_stop_;
  if ((!stopped && !runUntil(on, false, why)) || !runUntil(off, false, why)) return fail(why, true);
  quick_stop_ = false;
  quick_stop_active_since_.fill(0);
  last_error_.clear();
  return BackendStatus::Ok;
}

BackendStatus CanopenRobot::recover() {
  if (state_ != BackendState::Error && state_ != BackendState::Inactive) {
    last_error_ = std::string("recover() in state ") + toString(state_);
    return BackendStatus::NotActive;
  }
  if (state_ == BackendState::Error && info_[0].node == 0) {
    state_ = BackendState::Unconfigured;
    return BackendStatus::Ok;
  }
  std::string why;
  // The fault reset (an edge on controlword bit 7) is given on the way up to Switched on (brakes still
  // engaged), then the power stage goes off again.
  const std::array<Cia402Goal, kJoints> on{Cia402Goal::SwitchedOn, Cia402Goal::SwitchedOn, Cia402Goal::SwitchedOn};
  const std::array<Cia402Goal, kJoints> off{Cia402Goal::Disabled, Cia402Goal::Disabled, Cia402Goal::Disabled};
  if (!runUntil(on, true, why) || !runUntil(off, false, why)) return fail(why, true);
  emcy_code_ = {};
  emcy_error_ = {};
  safe_stop_ = SafeStop{};
  safe_stop_text_.clear();
  tx_stalled_cycles_ = 0;
  last_error_.clear();
  state_ = BackendState::Inactive;
  return BackendStatus::Ok;
}

BackendStatus CanopenRobot::read(session::JointState& out) noexcept {
  if (state_ != BackendState::Active) return BackendStatus::NotActive;
  const std::int64_t now = static_cast<std::int64_t>(cycles_) * period_ns_;  // cyclic time (see the header)
  can::RxFrame rx;
  const std::int64_t wait_until = can::monotonicNowNs() + config_.tpdo_wait_ns;
  for (int guard = 0; guard < 256; ++guard) {
    std::int64_t wait = 0;
    if (!exchange_.allFresh()) wait = std::max<std::int64_t>(0, wait_until - can::monotonicNowNs());
    const can::RxStatus st = bus_.receive(rx, wait);
    if (st == can::RxStatus::Frame) {
      dispatch(rx, now);
    } else if (st == can::RxStatus::Error) {
      last_error_ = "CAN transport failed in read()";
      state_ = BackendState::Error;
      return BackendStatus::Error;
    } else if (st == can::RxStatus::NoFrame) {
      break;
    }
  }
  session::JointState s = last_;
  bool lost = false;
  for (int j = 0; j < kJoints; ++j) {
    const DriveSample& d = exchange_.sample(j);
    const Cia402State st = exchange_.tracker(j).state();
    session::JointHealth& h = s.joints[static_cast<std::size_t>(j)];
    h.drive_fault = st == Cia402State::Fault || st == Cia402State::FaultReactionActive;
    h.brake_engaged = st != Cia402State::OperationEnabled && st != Cia402State::QuickStopActive;
    h.limit_switch_low = h.drive_fault && emcy_code_[j] == kNegativeLimitSwitch;
    h.limit_switch_high = h.drive_fault && emcy_code_[j] == kPositiveLimitSwitch;
    h.drive_state = driveState(st);
    h.fault_code = emcy_code_[j];
    h.warnings = driveWarnings(exchange_.tracker(j));
    h.position_referenced = referenced_[j];
    lost = lost || monitors_[j].expired(now);
    if (!d.fresh) continue;
    s.sample_time_ns[static_cast<std::size_t>(j)] = d.rx_time_ns;
    const double q = scaling_[j].incrementsToPosition(d.position_inc);
    const double raw = have_prev_ ? (q - q_prev_[j]) / config_.period_s : 0.0;
    s.dq_radps[j] = s.dq_radps[j] + velocity_alpha_ * (raw - s.dq_radps[j]);
    s.q_rad[j] = q;
    q_prev_[j] = q;
  }
  const bool fresh = exchange_.allFresh();
  if (fresh) {
    have_prev_ = true;
    missed_ = 0;
  } else {
    ++missed_;
    ++missed_total_;
  }
  s.comm_timeout = lost || missed_ > config_.max_missed_cycles;
  // The master's safe stop (header comment): the first cause found is latched.
  for (int j = 0; j < kJoints; ++j) {
    if (s.joints[static_cast<std::size_t>(j)].drive_fault) latchSafeStop(SafeStopCause::DriveFault, j);
    if (emcy_error_[j]) latchSafeStop(SafeStopCause::Emcy, j);
  }
  if (bus_.controllerState() == can::ControllerState::BusOff) latchSafeStop(SafeStopCause::BusOff, -1);
  if (tx_stalled_cycles_ > config_.max_tx_dropped_cycles) latchSafeStop(SafeStopCause::TxStall, -1);
  if (s.comm_timeout) latchSafeStop(SafeStopCause::CommTimeout, -1);
  if (safe_stop_.cause == SafeStopCause::BusOff || safe_stop_.cause == SafeStopCause::TxStall) s.comm_timeout = true;
  if (safe_stop_.cause == SafeStopCause::Emcy) s.joints[static_cast<std::size_t>(safe_stop_.joint)].drive_fault = true;
  last_ = s;
  out = s;
  return fresh && !s.comm_timeout ? BackendStatus::Ok : BackendStatus::Timeout;
}

BackendStatus CanopenRobot::quickStop() noexcept {
  if (state_ != BackendState::Active) return BackendStatus::NotActive;
  quick_stop_ = true;  // the RPDOs of the next write() carry it, applied at its SYNC
  return BackendStatus::Ok;
}

BackendStatus CanopenRobot::write(const session::JointCommand& command) noexcept {
  if (state_ != BackendState::Active) return BackendStatus::NotActive;
  std::array<std::int16_t, kJoints> torque{};
  std::array<Cia402Goal, kJoints> goals{};
  for (int j = 0; j < kJoints; ++j) {
    const bool brake = command.brake_engaged[static_cast<std::size_t>(j)];
    const bool stop = safe_stop_.active() || quick_stop_;
    std::uint64_t& since = quick_stop_active_since_[static_cast<std::size_t>(j)];
    if (exchange_.tracker(j).state() != Cia402State::QuickStopActive) {
      since = 0;
    } else if (since == 0) {
      since = cycles_ + 1;  // this write()'s cycle (never 0)
    }
    // A drive held in Quick stop active (0x605A = 5..8) is disabled for its brake (header comment).
    const bool held =
        since != 0 && static_cast<std::int64_t>(cycles_ + 1 - since) * period_ns_ >= config_.quick_stop_hold_ns;
    goals[j] = stop    ? (brake && held ? Cia402Goal::Disabled : Cia402Goal::QuickStop)
               : brake ? Cia402Goal::SwitchedOn
                       : Cia402Goal::OperationEnabled;
    const bool epos2 = config_.profiles[j] == DriveProfile::Epos2Current;
    torque[j] = brake || stop ? std::int16_t{0}
                : epos2       ? scaling_[j].torqueToMilliamps(command.torque_Nm[j])
                              : scaling_[j].torqueToPermille(command.torque_Nm[j]);
  }
  ++cycles_;
  const bool hb = cycles_ % static_cast<std::uint64_t>(heartbeat_every_) == 0;
  const std::uint64_t dropped_before = bus_.counters().tx_dropped;
  const bool sent = sendCycle(torque, goals, false, hb);
  tx_stalled_cycles_ = bus_.counters().tx_dropped > dropped_before ? tx_stalled_cycles_ + 1 : 0;
  if (!sent) {
    last_error_ = "CAN transport failed in write()";
    state_ = BackendState::Error;
    return BackendStatus::Error;
  }
  return BackendStatus::Ok;
}

}  // namespace ulel::hardware
