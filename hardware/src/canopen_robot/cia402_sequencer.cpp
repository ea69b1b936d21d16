// The CAN robot's CiA 402 sequencer for the lifecycle steps: SYNC cycles on the wall clock, one transition at a
// time per drive (canopen/cia402.hpp), until every drive has reached its goal.
#include <string>

#include "canopen_robot/hex_text.hpp"
#include "ulel/hardware/canopen/emcy.hpp"
#include "ulel/hardware/canopen/nmt.hpp"
#include "ulel/hardware/canopen_robot.hpp"

namespace ulel::hardware {

using namespace canopen;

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
      const DriveState s = exchange_.tracker(j).state();
      done = done && exchange_.tracker(j).statuswordsSeen() > 0 && reached(s, goals[j]);
      if (s == DriveState::Fault && !fault_reset) {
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

}  // namespace ulel::hardware
