// The drives' side of the bus: the poll loop and its thread, the drives' clock, the dispatch of NMT, SYNC,
// heartbeat, SDO and RPDO frames, the TPDOs at a SYNC and the timers (heartbeats, free run without SYNC).
#include <poll.h>

#include <algorithm>
#include <cmath>

#include "canopen_sim/drive.hpp"
#include "ulel/hardware/canopen/cob_id.hpp"
#include "ulel/hardware/canopen/emcy.hpp"

namespace ulel::hardware::canopen_sim {

using namespace canopen;

namespace {

can_frame emcyFrame(std::uint8_t node, std::uint16_t code, std::uint8_t reg) {
  can_frame f{};
  f.can_id = emcyCobId(node);
  f.len = 8;
  f.data[0] = static_cast<std::uint8_t>(code & 0xFF);
  f.data[1] = static_cast<std::uint8_t>(code >> 8);
  f.data[2] = reg;
  return f;
}

can_frame sdoAbortFrame(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t code) {
  can_frame f{};
  f.can_id = sdoResponseCobId(node);
  f.len = 8;
  f.data[0] = 0x80;
  f.data[1] = static_cast<std::uint8_t>(index & 0xFF);
  f.data[2] = static_cast<std::uint8_t>(index >> 8);
  f.data[3] = sub;
  for (int i = 0; i < 4; ++i) f.data[4 + i] = static_cast<std::uint8_t>(code >> (8 * i));
  return f;
}

}  // namespace

void SimulatedDrives::send(const can_frame& f) {
  if (bus_off_ || stalled_) return;
  (void)bus_.send(f);
}

void SimulatedDrives::emcy(Drive& d, std::uint16_t code, std::uint8_t reg) {
  d.error_register = reg;
  send(emcyFrame(d.node, code, reg));
  ++counters_.emcys_sent;
}

int SimulatedDrives::poll(std::int64_t now_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  now_ns_ = now_ns;
  const auto period_ns = static_cast<std::int64_t>(std::llround(config_.plant.control_period_s * 1e9));
  int handled = 0;
  bool synced = false;
  can::RxFrame rx;
  for (int guard = 0; !stalled_ && guard < 10'000; ++guard) {
    const can::RxStatus st = bus_.receive(rx, 0);
    if (st == can::RxStatus::Frame) {
      const bool is_sync =
          (rx.frame.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG | CAN_SFF_MASK)) == kSyncCobId;
      if (config_.sync_clock && is_sync && synced) {
        // SYNCs that queued up while this thread was not running (a loaded host): on the SYNC clock each one is a
        // period of the drives' time, with the heartbeats and timed transitions that fall between them.
        timers(now_ns_);
        now_ns_ += period_ns;
      }
      synced = synced || is_sync;
      synced_since_reset_ = synced_since_reset_ || is_sync;
      if (!bus_off_) {
        handle(rx.frame, now_ns_);
      } else if (is_sync) {
        off_bus_sync_ns_ = now_ns_;  // not taken, but the SYNC clock goes on (see sync_clock)
      }
      ++handled;
    } else if (st != can::RxStatus::ErrorFrame && st != can::RxStatus::Malformed) {
      break;
    }
  }
  timers(now_ns_);
  return handled;
}

// Under the lock: the drives' time for frames handled at CLOCK_MONOTONIC wall_ns (see sync_clock).
std::int64_t SimulatedDrives::clockAt(std::int64_t wall_ns) {
  const auto period_ns = static_cast<std::int64_t>(std::llround(config_.plant.control_period_s * 1e9));
  // Off the bus the drives take no SYNC, but their time goes on with the master's SYNCs (their heartbeat
  // consumer runs out after as many cycles as a real drive's in as much time).
  const std::int64_t last_sync = std::max(last_sync_ns_, off_bus_sync_ns_);
  if (config_.sync_clock && synced_since_reset_ && last_sync != 0 &&
      wall_ns - last_sync_wall_ns_ <= config_.sync_clock_gap_ns)
    return std::max(now_ns_, last_sync + period_ns);
  std::int64_t t = wall_ns + clock_offset_ns_;
  if (t < now_ns_) {  // the SYNC clock ran ahead of the wall clock: go on from where it is
    clock_offset_ns_ += now_ns_ - t;
    t = now_ns_;
  }
  return t;
}

int SimulatedDrives::pollBlocking(std::int64_t timeout_ns) {
  pollfd p{bus_.fd(), stalled_ ? short{0} : short{POLLIN}, 0};
  (void)::poll(&p, 1, static_cast<int>((timeout_ns + 999'999) / 1'000'000));
  const std::int64_t wall = can::monotonicNowNs();
  std::int64_t t = 0;
  std::uint64_t syncs = 0;
  std::int64_t off_bus_sync = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    t = clockAt(wall);
    syncs = counters_.syncs;
    off_bus_sync = off_bus_sync_ns_;
  }
  const int handled = poll(t);
  std::lock_guard<std::mutex> lock(mutex_);
  if (counters_.syncs != syncs || off_bus_sync_ns_ != off_bus_sync) last_sync_wall_ns_ = wall;
  return handled;
}

std::int64_t SimulatedDrives::now() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return now_ns_;
}

void SimulatedDrives::start() {
  if (running_.exchange(true)) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    clock_offset_ns_ = std::max<std::int64_t>(0, now_ns_ - can::monotonicNowNs());
  }
  thread_ = std::thread([this] {
    while (running_.load()) (void)pollBlocking(1'000'000);
  });
}

void SimulatedDrives::stop() {
  if (!running_.exchange(false)) return;
  if (thread_.joinable()) thread_.join();
}

void SimulatedDrives::handle(const can_frame& f, std::int64_t now_ns) {
  if ((f.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) != 0) return;
  const std::uint32_t id = f.can_id & CAN_SFF_MASK;
  if (id == kNmtCobId) {
    if (f.len != 2) return;
    for (auto& dp : drives_) {
      Drive& d = *dp;
      if (f.data[1] != 0 && f.data[1] != d.node) continue;
      switch (static_cast<NmtCommand>(f.data[0])) {
        case NmtCommand::Start:
          d.nmt = NmtState::Operational;
          break;
        case NmtCommand::Stop:
          d.nmt = NmtState::Stopped;
          break;
        case NmtCommand::EnterPreOperational:
          d.nmt = NmtState::PreOperational;
          break;
        case NmtCommand::ResetNode:
          resetApplication(d);
          resetCommunication(d, now_ns);
          synced_since_reset_ = false;
          break;
        case NmtCommand::ResetCommunication:
          resetCommunication(d, now_ns);
          synced_since_reset_ = false;
          break;
      }
    }
    return;
  }
  if (id == kSyncCobId) {
    onSync(now_ns);
    return;
  }
  for (auto& dp : drives_) {
    Drive& d = *dp;
    const auto consumer = d.od.number(0x1016, 1).value_or(0);
    const auto master = static_cast<std::uint8_t>((consumer >> 16) & 0x7F);
    if (consumer != 0 && id == heartbeatCobId(master) && f.len == 1) {
      d.master_seen = true;
      d.master_expired = false;
      d.master_rx_ns = now_ns;
      continue;
    }
    if (id == sdoRequestCobId(d.node)) {
      if (d.nmt == NmtState::Stopped || f.len != 8) continue;
      const std::uint8_t ccs = f.data[0] >> 5;
      const auto index = static_cast<std::uint16_t>(f.data[1] | (f.data[2] << 8));
      if (ccs == 1 || ccs == 2) {
        bool aborted = false;
        for (const auto& r : d.aborts) {
          if (r.index == 0 || (r.index == index && r.sub == f.data[3])) {
            send(sdoAbortFrame(d.node, index, f.data[3], r.code));
            aborted = true;
          }
        }
        if (aborted) continue;
      }
      refresh(d);
      const auto reply = d.sdo->onFrame(f);
      if (reply) send(*reply);
      refresh(d);
      continue;
    }
    const auto rcob = d.od.number(0x1400, 1).value_or(0x80000000U);
    if ((rcob & 0x80000000U) == 0 && id == (rcob & CAN_SFF_MASK) && d.nmt == NmtState::Operational) {
      PdoMapping m;
      m.direction = PdoDirection::Rpdo;
      const int n = static_cast<int>(d.od.number(0x1600, 0).value_or(0));
      for (int s = 1; s <= n; ++s) {
        const PdoEntry e = decodeMappingEntry(
            static_cast<std::uint32_t>(d.od.number(0x1600, static_cast<std::uint8_t>(s)).value_or(0)));
        m.entries[static_cast<std::size_t>(m.count++)] = e;
      }
      std::array<std::uint64_t, kMaxPdoEntries> raw{};
      if (!unpackPdo(m, f, raw)) {
        ++counters_.rpdos_malformed;
        emcy(d, kPdoLengthError, kErrCommunication);
        continue;
      }
      ++counters_.rpdos_received;
      d.rpdo_mapping = m;
      d.rpdo_raw = raw;
      d.rpdo_pending = true;
      if (d.od.number(0x1400, 2).value_or(255) >= 252) {  // event-driven: applied on reception
        applyRpdo(d, now_ns);
      }
    }
  }
}

void SimulatedDrives::onSync(std::int64_t now_ns) {
  ++counters_.syncs;
  bool any_operational = false;
  for (auto& dp : drives_) {
    Drive& d = *dp;
    if (d.nmt != NmtState::Operational) continue;
    any_operational = true;
    applyRpdo(d, now_ns);
    d.device.step(now_ns);
    if (d.homing_requested) runHoming(d);
    refresh(d);
    // limit switches: a pressed switch while enabled faults the drive
    const auto inputs = d.od.number(0x60FD, 0).value_or(0);
    if (config_.limit_switch_faults && inputs != 0 && d.device.state() == DriveState::OperationEnabled) {
      const std::uint16_t code = (inputs & 2U) != 0 ? kPositiveLimitSwitchError : kNegativeLimitSwitchError;
      d.device.raiseFault(code, now_ns);
      emcy(d, code, kErrGeneric | kErrDeviceProfile);
      refresh(d);
    }
    // TPDO1
    const auto tcob = d.od.number(0x1800, 1).value_or(0x80000000U);
    const auto ttype = d.od.number(0x1800, 2).value_or(255);
    ++d.sync_count;
    if (d.delayed_tpdo) {
      send(*d.delayed_tpdo);
      ++counters_.tpdos_sent;
      d.delayed_tpdo.reset();
    }
    if ((tcob & 0x80000000U) == 0 && ttype <= 240 && (ttype == 0 || d.sync_count % static_cast<int>(ttype) == 0)) {
      PdoMapping m;
      m.direction = PdoDirection::Tpdo;
      const int n = static_cast<int>(d.od.number(0x1A00, 0).value_or(0));
      std::array<std::uint64_t, kMaxPdoEntries> raw{};
      for (int s = 1; s <= n; ++s) {
        const PdoEntry e = decodeMappingEntry(
            static_cast<std::uint32_t>(d.od.number(0x1A00, static_cast<std::uint8_t>(s)).value_or(0)));
        raw[static_cast<std::size_t>(m.count)] = d.od.number(e.index, e.sub).value_or(0);
        m.entries[static_cast<std::size_t>(m.count++)] = e;
      }
      const can_frame tpdo = packPdo(m, tcob & CAN_SFF_MASK, raw);
      if (d.drop_tpdos > 0) {
        --d.drop_tpdos;
      } else if (d.delay_tpdos > 0) {
        --d.delay_tpdos;
        d.delayed_tpdo = tpdo;
      } else {
        send(tpdo);
        ++counters_.tpdos_sent;
      }
    }
  }
  if (!any_operational) return;
  last_sync_ns_ = now_ns;
  stepPlant();
}

void SimulatedDrives::timers(std::int64_t now_ns) {
  // Without SYNC (the master silent, the bus off) the drives and the arm go on at the plant's period.
  const auto period_ns = static_cast<std::int64_t>(std::llround(config_.plant.control_period_s * 1e9));
  if (last_sync_ns_ != 0 && now_ns - last_sync_ns_ > kFreeRunAfterPeriods * period_ns) {
    while (now_ns - last_sync_ns_ > kFreeRunAfterPeriods * period_ns) {
      for (auto& dp : drives_) dp->device.step(last_sync_ns_);
      last_sync_ns_ += period_ns;
      stepPlant();
    }
    for (auto& dp : drives_) refresh(*dp);
  }
  for (auto& dp : drives_) {
    Drive& d = *dp;
    if (d.device.state() == DriveState::NotReadyToSwitchOn) {
      d.device.step(now_ns);  // transition 1: automatic once powered
      refresh(d);
    }
    const auto period_ms = d.od.number(0x1017, 0).value_or(0);
    if (period_ms > 0 && now_ns - d.heartbeat_tx_ns >= static_cast<std::int64_t>(period_ms) * 1'000'000) {
      d.heartbeat_tx_ns = now_ns;
      if (!d.heartbeat_silenced) {
        send(heartbeatFrame(d.node, d.nmt));
        ++counters_.heartbeats_sent;
      }
    }
    const auto consumer = d.od.number(0x1016, 1).value_or(0);
    const auto time_ms = static_cast<std::int64_t>(consumer & 0xFFFF);
    if (d.master_seen && !d.master_expired && time_ms > 0 && now_ns - d.master_rx_ns > time_ms * 1'000'000) {
      d.master_expired = true;
      ++counters_.master_heartbeat_timeouts;
      emcy(d, kHeartbeatConsumerError, kErrGeneric | kErrCommunication);
      d.device.onCommunicationLoss(now_ns);
      refresh(d);
    }
    if (d.device.state() == DriveState::FaultReactionActive || d.device.state() == DriveState::QuickStopActive) {
      d.device.step(now_ns);  // timed transitions also run without SYNC
    }
  }
}

}  // namespace ulel::hardware::canopen_sim
