#include "ulel/hardware/canopen/cyclic_exchange.hpp"

#include <stdexcept>
#include <string>

#include "ulel/hardware/canopen/cob_id.hpp"

namespace ulel::hardware::canopen {

CyclicExchange::CyclicExchange(const std::array<std::uint8_t, kMaxDrives>& nodes, int count)
    : tpdo_(cyclicTorqueTpdo1()), rpdo_(cyclicTorqueRpdo1()) {
  if (count < 1 || count > kMaxDrives) {
    throw std::invalid_argument("drive count " + std::to_string(count) + " is outside 1.." +
                                std::to_string(kMaxDrives));
  }
  for (int i = 0; i < count; ++i) {
    (void)checkedNodeId(nodes[i], ("drive " + std::to_string(i) + " node id").c_str());
    for (int j = 0; j < i; ++j) {
      if (nodes[j] == nodes[i]) {
        throw std::invalid_argument("node id " + std::to_string(nodes[i]) + " is used by two drives");
      }
    }
  }
  nodes_ = nodes;
  count_ = count;
}

void CyclicExchange::beginCycle() noexcept {
  for (auto& s : samples_) s.fresh = false;
}

bool CyclicExchange::onFrame(const can_frame& frame, std::int64_t rx_time_ns) noexcept {
  if ((frame.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) != 0) return false;
  for (int i = 0; i < count_; ++i) {
    if (frame.can_id != tpdoCobId(1, nodes_[i])) continue;
    std::array<std::uint64_t, kMaxPdoEntries> raw{};
    if (!unpackPdo(tpdo_, frame, raw)) {
      ++malformed_;
      return true;
    }
    DriveSample& s = samples_[i];
    s.statusword = static_cast<std::uint16_t>(raw[0]);
    s.position_inc = static_cast<std::int32_t>(signExtend(raw[1], 32));
    s.torque_actual_permille = static_cast<std::int16_t>(signExtend(raw[2], 16));
    s.rx_time_ns = rx_time_ns;
    s.fresh = true;
    (void)trackers_[i].onStatusword(s.statusword);
    return true;
  }
  return false;
}

bool CyclicExchange::allFresh() const noexcept {
  for (int i = 0; i < count_; ++i) {
    if (!samples_[i].fresh) return false;
  }
  return true;
}

void CyclicExchange::buildRpdos(const std::array<std::int16_t, kMaxDrives>& torque_permille, Cia402Goal goal,
                                bool fault_reset_acknowledged, std::array<can_frame, kMaxDrives>& out) noexcept {
  buildRpdos(torque_permille, {goal, goal, goal}, fault_reset_acknowledged, out);
}

void CyclicExchange::buildRpdos(const std::array<std::int16_t, kMaxDrives>& torque_permille,
                                const std::array<Cia402Goal, kMaxDrives>& goals, bool fault_reset_acknowledged,
                                std::array<can_frame, kMaxDrives>& out) noexcept {
  for (int i = 0; i < count_; ++i) {
    const Cia402Goal goal = goals[static_cast<std::size_t>(i)];
    const DriveState state = trackers_[i].state();
    const bool torque_on = state == DriveState::OperationEnabled && goal == Cia402Goal::OperationEnabled;
    std::uint16_t cw = nextControlword(state, goal, controlwords_[i], fault_reset_acknowledged);
    if (torque_on) cw |= mode_bits_;
    controlwords_[i] = cw;
    const std::int16_t torque = torque_on ? torque_permille[i] : std::int16_t{0};
    out[i] = packPdo(rpdo_, rpdoCobId(1, nodes_[i]), {cw, static_cast<std::uint16_t>(torque), 0, 0, 0, 0, 0, 0});
  }
}

}  // namespace ulel::hardware::canopen
