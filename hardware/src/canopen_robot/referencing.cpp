// The CAN robot's referencing at the confirmed pose (canopen_robot.hpp, "Referencing"): the homing objects
// over SDO, homing mode 6 and its SYNC cycles, the check of the position, and the way back.
#include <cmath>
#include <cstdio>
#include <string>

#include "canopen_robot/hex_text.hpp"
#include "ulel/hardware/canopen/emcy.hpp"
#include "ulel/hardware/canopen/homing.hpp"
#include "ulel/hardware/canopen_robot.hpp"

namespace ulel::hardware {

using namespace canopen;
using session::BackendState;
using session::BackendStatus;

// Cycles with controlword bit 4 until every drive reports homing attained (bit 12) or one a homing error (bit 13).
bool CanopenRobot::runHoming(std::string& why) {
  const std::int64_t deadline = can::monotonicNowNs() + config_.lifecycle_timeout_ns;
  const auto enabled = everyDrive(Cia402Goal::OperationEnabled);
  exchange_.setModeBits(homing::kControlwordStart);
  std::array<int, kJoints> started{};  // cycles since bit 4 went out to the drive in Operation enabled
  can::RxFrame rx;
  bool ok = false;
  for (;;) {
    bool done = true;
    for (int j = 0; j < kJoints; ++j) {
      const Cia402Tracker& t = exchange_.tracker(j);
      if (t.state() == DriveState::Fault || t.state() == DriveState::FaultReactionActive) {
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
      if (started[j] > 0 || exchange_.tracker(j).state() == DriveState::OperationEnabled) ++started[j];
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
    const auto enabled = everyDrive(Cia402Goal::OperationEnabled);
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
  const auto on = everyDrive(Cia402Goal::SwitchedOn);
  const auto off = everyDrive(Cia402Goal::Disabled);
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

}  // namespace ulel::hardware
