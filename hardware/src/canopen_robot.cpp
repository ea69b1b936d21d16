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
std::uint16_t driveWarnings(const Cia402Tracker& t) noexcept {
  std::uint16_t w = 0;
  if (t.statuswordsSeen() == 0) return w;
  if (t.warning()) w |= session::drive_warning::kWarning;
  if (t.internalLimitActive()) w |= session::drive_warning::kInternalLimit;
  if (!t.remote()) w |= session::drive_warning::kNotRemote;
  return w;
}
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
  validateCanopenRobotConfig(config_);
  for (int j = 0; j < kJoints; ++j) {
    scaling_[j] = JointScaling::fromJoint(config_.device.joints[static_cast<std::size_t>(j)], config_.counts_per_rev,
                                          config_.directions[j], config_.offsets_rad[j]);
  }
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
  const auto on = everyDrive(Cia402Goal::SwitchedOn);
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
  const auto on = everyDrive(Cia402Goal::SwitchedOn);
  const auto off = everyDrive(Cia402Goal::Disabled);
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
  const auto on = everyDrive(Cia402Goal::SwitchedOn);
  const auto off = everyDrive(Cia402Goal::Disabled);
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
    const DriveState st = exchange_.tracker(j).state();
    session::JointHealth& h = s.joints[static_cast<std::size_t>(j)];
    h.drive_fault = st == DriveState::Fault || st == DriveState::FaultReactionActive;
    h.brake_engaged = st != DriveState::OperationEnabled && st != DriveState::QuickStopActive;
    h.limit_switch_low = h.drive_fault && emcy_code_[j] == kNegativeLimitSwitchError;
    h.limit_switch_high = h.drive_fault && emcy_code_[j] == kPositiveLimitSwitchError;
    h.drive_state = st;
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
    if (exchange_.tracker(j).state() != DriveState::QuickStopActive) {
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
