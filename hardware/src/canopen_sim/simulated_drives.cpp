#include "ulel/hardware/canopen_sim/simulated_drives.hpp"

#include <poll.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ulel/hardware/canopen/cob_id.hpp"
#include "ulel/hardware/canopen/emcy.hpp"
#include "ulel/hardware/canopen/homing.hpp"
#include "ulel/hardware/canopen/sdo_abort.hpp"
#include "ulel/hardware/canopen/sdo_client.hpp"
#include "ulel/model/dynamics.hpp"

namespace ulel::hardware::canopen_sim {

using namespace canopen;

namespace {

constexpr std::uint16_t kPdoLengthError = 0x8210;  // CiA 301: PDO not processed due to length error
constexpr auto kHomingMode = static_cast<std::uint8_t>(homing::kMode);
constexpr std::int8_t kHomingOnCurrentPosition = homing::kMethodCurrentPosition;
constexpr std::int8_t kHomingOnCurrentPositionOld = homing::kMethodCurrentPositionOld;
constexpr std::uint16_t kHomingAttained = homing::kStatuswordAttained;
constexpr std::uint16_t kHomingError = homing::kStatuswordError;
constexpr std::uint16_t kHomingStart = homing::kControlwordStart;

struct Mappable {
  std::uint16_t index;
  std::uint8_t bits;
  bool rpdo;  // mappable into RPDOs only (the set-points) or TPDOs only (the actual values)
};
constexpr Mappable kMappable[] = {
    {0x6040, 16, true},  {0x6071, 16, true},  {0x6060, 8, true},   {0x6041, 16, false},
    {0x6064, 32, false}, {0x606C, 32, false}, {0x6077, 16, false}, {0x6061, 8, false},
    {0x60FD, 32, false}, {0x603F, 16, false}, {0x2030, 16, true},  {0x6078, 16, false},
};

const Mappable* findMappable(std::uint16_t index) {
  for (const auto& m : kMappable) {
    if (m.index == index) return &m;
  }
  return nullptr;
}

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

struct SimulatedDrives::Drive {
  int index = 0;
  std::uint8_t node = 1;
  ObjectDictionary od;
  std::unique_ptr<SdoServer> sdo;
  Cia402Device device;
  NmtState nmt = NmtState::PreOperational;
  // RPDO received since the last SYNC (synchronous transmission types apply it at the SYNC)
  bool rpdo_pending = false;
  std::array<std::uint64_t, kMaxPdoEntries> rpdo_raw{};
  PdoMapping rpdo_mapping{};
  // timers
  std::int64_t heartbeat_tx_ns = 0;
  bool heartbeat_silenced = false;
  bool master_seen = false;
  bool master_expired = false;
  std::int64_t master_rx_ns = 0;
  int sync_count = 0;
  // injection
  int drop_tpdos = 0;
  int delay_tpdos = 0;
  std::optional<can_frame> delayed_tpdo;
  struct AbortRule {
    std::uint16_t index;
    std::uint8_t sub;
    std::uint32_t code;
  };
  std::vector<AbortRule> aborts;
  bool force_low = false, force_high = false;
  // plant side
  bool braked = true;
  double brake_q_rad = 0.0;
  double applied_torque_Nm = 0.0;
  bool motor_active = false;
  std::uint8_t error_register = 0;
  // homing (see the header): the count shift, the flag, and the homing state of mode 6
  std::int32_t count_shift_inc = 0;
  bool referenced = false;
  bool homing_requested = false;  // bit 4 rose in mode 6, Operation enabled: run at the next SYNC
  bool homing_attained = false;
  bool homing_failed = false;
  bool inject_homing_error = false;
  std::uint16_t last_cw_homing = 0;  // the last controlword, for the edge of bit 4
};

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

void SimulatedDrives::send(const can_frame& f) {
  if (bus_off_ || stalled_) return;
  (void)bus_.send(f);
}

void SimulatedDrives::emcy(Drive& d, std::uint16_t code, std::uint8_t reg) {
  d.error_register = reg;
  send(emcyFrame(d.node, code, reg));
  ++counters_.emcys_sent;
}

void SimulatedDrives::resetApplication(Drive& d) {
  d.device = Cia402Device(config_.cia402);
  d.count_shift_inc = config_.power_on_count_inc[static_cast<std::size_t>(d.index)];
  d.referenced = false;
  d.homing_requested = d.homing_attained = d.homing_failed = false;
  d.rpdo_pending = false;
  d.braked = true;
  d.brake_q_rad = plant_->state().q_rad[d.index];
}

// Rebuilds the object dictionary: communication objects at their defaults, application objects from the
// drive's current state.
void SimulatedDrives::resetCommunication(Drive& d, std::int64_t now_ns) {
  Drive* dp = &d;
  ObjectDictionary od;
  const std::uint32_t serial = config_.identity.serial != 0 ? config_.identity.serial : 0x5100U + d.node;
  od.addNumber(0x1000, 0, 0x00020192, 4, OdAccess::ReadOnly);  // CiA 402 servo drive
  od.addNumber(0x1001, 0, 0, 1, OdAccess::ReadOnly);
  const bool epos2 = profile(d) == DriveProfile::Epos2Current;
  const std::string name = epos2 ? "EPOS2 (simulated)" : "EPOS4 (simulated)";
  od.add(0x1008, 0, std::vector<std::uint8_t>(name.begin(), name.end()), OdAccess::ReadOnly, false);
  od.addNumber(0x1016, 0, 1, 1, OdAccess::ReadOnly);
  od.addNumber(0x1016, 1, 0, 4, OdAccess::ReadWrite);
  od.addNumber(0x1017, 0, config_.default_heartbeat_ms, 2, OdAccess::ReadWrite);
  od.addNumber(0x1018, 0, 4, 1, OdAccess::ReadOnly);
  od.addNumber(0x1018, 1, config_.identity.vendor_id, 4, OdAccess::ReadOnly);
  od.addNumber(0x1018, 2, epos2 ? kEpos2ProductCode : config_.identity.product_code, 4, OdAccess::ReadOnly);
  od.addNumber(0x1018, 3, config_.identity.revision, 4, OdAccess::ReadOnly);
  od.addNumber(0x1018, 4, serial, 4, OdAccess::ReadOnly);

  // PDO communication and mapping: RPDO1 0x1400/0x1600, TPDO1 0x1800/0x1A00.
  for (int dir = 0; dir < 2; ++dir) {
    const bool rpdo = dir == 0;
    const std::uint16_t comm = rpdo ? 0x1400 : 0x1800;
    const std::uint16_t map = rpdo ? 0x1600 : 0x1A00;
    const std::uint32_t cob = rpdo ? rpdoCobId(1, d.node) : tpdoCobId(1, d.node);
    od.addNumber(comm, 0, 2, 1, OdAccess::ReadOnly);
    od.addNumber(comm, 1, cob, 4, OdAccess::ReadWrite);
    od.addNumber(comm, 2, 255, 1, OdAccess::ReadWrite, [](const std::vector<std::uint8_t>& v) {
      return v[0] <= 240 || v[0] >= 252 ? 0U : sdo_abort::kInvalidValue;
    });
    // Default mapping: RPDO1 controlword; TPDO1 statusword (EPOS4-like defaults).
    od.addNumber(map, 0, 1, 1, OdAccess::ReadWrite, [dp, comm, map](const std::vector<std::uint8_t>& v) {
      if (v[0] > kMaxPdoEntries) return sdo_abort::kValueTooHigh;
      const auto cob_now = dp->od.number(comm, 1).value_or(0x80000000U);
      if ((cob_now & 0x80000000U) == 0) return sdo_abort::kDeviceState;  // the PDO must be invalid
      int bits = 0;
      for (int s = 1; s <= v[0]; ++s)
        bits += static_cast<int>(dp->od.number(map, static_cast<std::uint8_t>(s)).value_or(0) & 0xFF);
      return bits > kMaxPdoBits ? sdo_abort::kPdoLengthExceeded : 0U;
    });
    for (int s = 1; s <= kMaxPdoEntries; ++s) {
      const std::uint32_t def = s == 1 ? (rpdo ? 0x60400010U : 0x60410010U) : 0U;
      od.addNumber(map, static_cast<std::uint8_t>(s), def, 4, OdAccess::ReadWrite,
                   [dp, map, rpdo](const std::vector<std::uint8_t>& v) {
                     if (dp->od.number(map, 0).value_or(1) != 0) return sdo_abort::kDeviceState;
                     const PdoEntry e = decodeMappingEntry(static_cast<std::uint32_t>(fromLeBytes(v)));
                     const Mappable* m = findMappable(e.index);
                     if (m == nullptr || e.sub != 0 || e.bits != m->bits || rpdo != m->rpdo ||
                         !dp->od.number(e.index, e.sub).has_value()) {  // an object this profile lacks
                       return sdo_abort::kCannotBeMapped;
                     }
                     return 0U;
                   });
    }
  }

  // Device profile (values kept from the application state across a communication reset).
  const auto keep = [&](std::uint16_t index, std::uint64_t def) { return d.od.number(index, 0).value_or(def); };
  od.addNumber(0x603F, 0, d.device.errorCode(), 2, OdAccess::ReadOnly);
  od.addNumber(0x6040, 0, keep(0x6040, 0), 2, OdAccess::ReadWrite, [this, dp](const std::vector<std::uint8_t>& v) {
    onControlword(*dp, static_cast<std::uint16_t>(fromLeBytes(v)), now_ns_);
    return 0U;
  });
  od.addNumber(0x6041, 0, d.device.statusword(), 2, OdAccess::ReadOnly);
  od.addNumber(0x605A, 0, static_cast<std::uint16_t>(d.device.config().quick_stop_option), 2, OdAccess::ReadWrite,
               [dp](const std::vector<std::uint8_t>& v) {
                 const auto x = static_cast<std::int16_t>(fromLeBytes(v));
                 if (x < 0 || x > 8) return sdo_abort::kInvalidValue;
                 auto c = dp->device.config();
                 c.quick_stop_option = x;
                 dp->device.setConfig(c);
                 return 0U;
               });
  od.addNumber(0x6007, 0, static_cast<std::uint16_t>(d.device.config().abort_connection_option), 2, OdAccess::ReadWrite,
               [dp](const std::vector<std::uint8_t>& v) {
                 const auto x = static_cast<std::int16_t>(fromLeBytes(v));
                 if (x < 0 || x > 3) return sdo_abort::kInvalidValue;
                 auto c = dp->device.config();
                 c.abort_connection_option = x;
                 dp->device.setConfig(c);
                 return 0U;
               });
  // The one torque mode of the profile (and 0, no mode): CST 10 on an EPOS4, current mode -3 on an EPOS2.
  const std::uint8_t torque_mode = static_cast<std::uint8_t>(profileObjects(profile(d)).mode);
  // And homing mode 6 (see the header comment).
  od.addNumber(0x6060, 0, keep(0x6060, 0), 1, OdAccess::ReadWrite, [torque_mode](const std::vector<std::uint8_t>& v) {
    return v[0] == 0 || v[0] == torque_mode || v[0] == kHomingMode ? 0U : sdo_abort::kInvalidValue;
  });
  od.addNumber(0x6098, 0, keep(0x6098, static_cast<std::uint8_t>(kHomingOnCurrentPosition)), 1, OdAccess::ReadWrite,
               [](const std::vector<std::uint8_t>& v) {
                 const auto m = static_cast<std::int8_t>(v[0]);
                 return m == kHomingOnCurrentPosition || m == kHomingOnCurrentPositionOld ? 0U
                                                                                          : sdo_abort::kInvalidValue;
               });
  const canopen::ProfileObjects homing_objects = profileObjects(profile(d));
  od.addNumber(homing_objects.home_position_index, 0, keep(homing_objects.home_position_index, 0), 4,
               OdAccess::ReadWrite);
  od.addNumber(homing_objects.home_move_index, 0, keep(homing_objects.home_move_index, 0), 4, OdAccess::ReadWrite);
  od.addNumber(kReferencedObject, 0, d.referenced ? 1U : 0U, 1, OdAccess::ReadOnly);
  od.addNumber(0x6061, 0, keep(0x6060, 0), 1, OdAccess::ReadOnly);
  od.addNumber(0x6064, 0, 0, 4, OdAccess::ReadOnly);
  od.addNumber(0x606C, 0, 0, 4, OdAccess::ReadOnly);
  if (epos2) {  // maxon current mode: 0x2030 set-point, 0x6078 actual, both mA; motor data 0x6410
    od.addNumber(0x2030, 0, keep(0x2030, 0), 2, OdAccess::ReadWrite);
    od.addNumber(0x6078, 0, 0, 2, OdAccess::ReadOnly);
    od.addNumber(0x6410, 0, 2, 1, OdAccess::ReadOnly);
    od.addNumber(0x6410, 1, static_cast<std::uint16_t>(scaling_[d.index].torqueToMilliamps(nominal_torque_Nm(d))), 2,
                 OdAccess::ReadWrite);  // continuous current limit, mA
    od.addNumber(0x6410, 2, static_cast<std::uint16_t>(scaling_[d.index].torqueToMilliamps(peak_torque_Nm(d))), 2,
                 OdAccess::ReadWrite);  // output current limit, mA
  } else {
    od.addNumber(0x6071, 0, keep(0x6071, 0), 2, OdAccess::ReadWrite);
    od.addNumber(0x6076, 0, scaling_[d.index].rated_torque_uNm, 4, OdAccess::ReadOnly);
    od.addNumber(0x6077, 0, 0, 2, OdAccess::ReadOnly);
  }
  od.addNumber(0x60FD, 0, 0, 4, OdAccess::ReadOnly);
  d.od = std::move(od);
  d.sdo = std::make_unique<SdoServer>(d.node, d.od);

  d.nmt = NmtState::PreOperational;
  d.rpdo_pending = false;
  d.master_seen = false;
  d.master_expired = false;
  d.sync_count = 0;
  d.heartbeat_tx_ns = now_ns;
  refresh(d);
  send(heartbeatFrame(d.node, NmtState::BootUp));
}

void SimulatedDrives::refresh(Drive& d) {
  const auto& m = plant_->measurement();
  const auto& truth = plant_->state();
  const auto& spec = config_.plant.device.joints[static_cast<std::size_t>(d.index)];
  const JointScaling& s = scaling_[d.index];
  const bool homing_mode = d.od.number(0x6061, 0).value_or(0) == kHomingMode;
  std::uint16_t sw = d.device.statusword();
  if (homing_mode && d.homing_attained) sw |= kHomingAttained | statusword::kTargetReached;
  if (homing_mode && d.homing_failed) sw |= kHomingError;
  d.od.setNumber(0x6041, 0, sw);
  d.od.setNumber(kReferencedObject, 0, d.referenced ? 1U : 0U);
  d.od.setNumber(0x603F, 0, d.device.errorCode());
  d.od.setNumber(0x1001, 0,
                 d.device.state() == Cia402State::Fault ? (d.error_register | kErrGeneric) : d.error_register);
  d.od.setNumber(0x6061, 0, d.od.number(0x6060, 0).value_or(0));
  d.od.setNumber(0x6064, 0, static_cast<std::uint32_t>(s.positionToIncrements(m.q_rad[d.index]) + d.count_shift_inc));
  const double rpm = s.direction * m.dq_radps[d.index] * s.transmission_ratio * 60.0 / (2.0 * std::numbers::pi);
  d.od.setNumber(0x606C, 0, static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(rpm))));
  const double tau_actual = d.motor_active ? truth.tau_motor_Nm[d.index] : 0.0;
  if (profile(d) == DriveProfile::Epos2Current) {
    d.od.setNumber(0x6078, 0, static_cast<std::uint16_t>(s.torqueToMilliamps(tau_actual)));
  } else {
    d.od.setNumber(0x6077, 0, static_cast<std::uint16_t>(s.torqueToPermille(tau_actual)));
  }
  const bool low = d.force_low || truth.q_rad[d.index] <= spec.q_min_rad;
  const bool high = d.force_high || truth.q_rad[d.index] >= spec.q_max_rad;
  d.od.setNumber(0x60FD, 0, (low ? 1U : 0U) | (high ? 2U : 0U));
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

void SimulatedDrives::applyRpdo(Drive& d, std::int64_t now_ns) {
  if (!d.rpdo_pending) return;
  d.rpdo_pending = false;
  for (int k = 0; k < d.rpdo_mapping.count; ++k) {
    const PdoEntry& e = d.rpdo_mapping.entries[static_cast<std::size_t>(k)];
    const std::uint64_t v = d.rpdo_raw[static_cast<std::size_t>(k)];
    d.od.setNumber(e.index, e.sub, v);
    if (e.index == 0x6040) onControlword(d, static_cast<std::uint16_t>(v), now_ns);
  }
}

void SimulatedDrives::onControlword(Drive& d, std::uint16_t cw, std::int64_t now_ns) {
  const bool was_start = (d.last_cw_homing & kHomingStart) != 0;
  d.last_cw_homing = cw;
  d.device.onControlword(cw, now_ns);
  const bool homing_mode = d.od.number(0x6061, 0).value_or(0) == kHomingMode;
  if (!homing_mode) return;
  if ((cw & kHomingStart) != 0 && !was_start && d.device.state() == Cia402State::OperationEnabled) {
    d.homing_requested = true;  // CiA 402: a rising edge of bit 4 starts the homing
    d.homing_attained = d.homing_failed = false;
  } else if ((cw & kHomingStart) == 0) {
    d.homing_requested = false;  // bit 4 back to 0 interrupts a homing that has not run
  }
}

// Method 37 (35): the current position becomes the home position, 0x6064 reads the profile's home position object
// there. These drives do not move to a home: a non-zero home move distance is a homing error (a real drive would
// move the arm by it).
void SimulatedDrives::runHoming(Drive& d) {
  d.homing_requested = false;
  const canopen::ProfileObjects objects = profileObjects(profile(d));
  if (d.inject_homing_error || d.device.state() != Cia402State::OperationEnabled ||
      d.od.number(objects.home_move_index, 0).value_or(0) != 0) {
    d.homing_failed = true;
    return;
  }
  const std::int32_t home = static_cast<std::int32_t>(d.od.number(objects.home_position_index, 0).value_or(0));
  const std::int32_t raw = scaling_[d.index].positionToIncrements(plant_->measurement().q_rad[d.index]);
  d.count_shift_inc = home - raw;
  d.referenced = true;
  d.homing_attained = true;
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
    if (config_.limit_switch_faults && inputs != 0 && d.device.state() == Cia402State::OperationEnabled) {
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

// Torques for the coming period, then the plant advances one period.
void SimulatedDrives::stepPlant() {
  const sim::PlantState& truth = plant_->state();
  const model::Geometry& geo = config_.plant.device.geometry;
  const Chi chi = plant_->trueExoskeletonChi() + plant_->armChi();
  Vec3 inertia = model::inertiaMatrix(geo, chi, truth.q_rad).diagonal();
  if (config_.plant.include_reflected_inertia) inertia += config_.plant.device.reflectedInertia();
  const Vec3 g = model::gravityVector(geo, chi, truth.q_rad);
  const double w = config_.brake_bandwidth_radps;
  Vec3 tau = Vec3::Zero();
  for (auto& dp : drives_) {
    Drive& d = *dp;
    const int j = d.index;
    const Cia402State st = d.device.state();
    const ProfileObjects po = profileObjects(profile(d));
    const bool cst = d.od.number(0x6061, 0).value_or(0) == static_cast<std::uint8_t>(po.mode);
    d.motor_active = false;
    if (d.nmt == NmtState::Operational && st == Cia402State::OperationEnabled && cst) {
      d.braked = false;
      d.motor_active = true;
      const auto setpoint = static_cast<std::int16_t>(d.od.number(po.setpoint_index, 0).value_or(0));
      tau[j] = profile(d) == DriveProfile::Epos2Current ? scaling_[j].milliampsToTorqueNm(setpoint)
                                                        : scaling_[j].permilleToTorqueNm(setpoint);
    } else if (st == Cia402State::QuickStopActive || st == Cia402State::FaultReactionActive) {
      d.braked = false;
      d.motor_active = true;
      tau[j] = g[j] - inertia[j] * 2.0 * w * truth.dq_radps[j];  // the quick-stop ramp
    } else {
      if (!d.braked) d.brake_q_rad = truth.q_rad[j];
      d.braked = true;
      tau[j] = g[j] + inertia[j] * (w * w * (d.brake_q_rad - truth.q_rad[j]) - 2.0 * w * truth.dq_radps[j]);
    }
    d.applied_torque_Nm = tau[j];
  }
  plant_->step(tau);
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
    if (d.device.state() == Cia402State::NotReadyToSwitchOn) {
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
    if (d.device.state() == Cia402State::FaultReactionActive || d.device.state() == Cia402State::QuickStopActive) {
      d.device.step(now_ns);  // timed transitions also run without SYNC
    }
  }
}

void SimulatedDrives::setHeartbeatSilenced(int drive, bool silenced) {
  std::lock_guard<std::mutex> lock(mutex_);
  drives_[checked(drive)]->heartbeat_silenced = silenced;
}

void SimulatedDrives::sendEmcy(int drive, std::uint16_t code, std::uint8_t error_register, std::int64_t) {
  std::lock_guard<std::mutex> lock(mutex_);
  emcy(*drives_[checked(drive)], code, error_register);
}

void SimulatedDrives::raiseFault(int drive, std::uint16_t code, std::int64_t now_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  Drive& d = *drives_[checked(drive)];
  d.device.raiseFault(code, now_ns);
  emcy(d, code, kErrGeneric);
  refresh(d);
}

void SimulatedDrives::dropTpdos(int drive, int count) {
  std::lock_guard<std::mutex> lock(mutex_);
  drives_[checked(drive)]->drop_tpdos = count;
}

void SimulatedDrives::delayTpdos(int drive, int count) {
  std::lock_guard<std::mutex> lock(mutex_);
  drives_[checked(drive)]->delay_tpdos = count;
}

void SimulatedDrives::abortSdo(int drive, std::uint16_t index, std::uint8_t sub, std::uint32_t code) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto& rules = drives_[checked(drive)]->aborts;
  std::erase_if(rules, [&](const Drive::AbortRule& r) { return r.index == index && r.sub == sub; });
  if (code != 0) rules.push_back({index, sub, code});
}

void SimulatedDrives::forceLimitSwitch(int drive, bool high, bool pressed) {
  std::lock_guard<std::mutex> lock(mutex_);
  Drive& d = *drives_[checked(drive)];
  (high ? d.force_high : d.force_low) = pressed;
  refresh(d);
}

void SimulatedDrives::setBusOff(bool off) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (off != bus_off_) {  // bus-off, or the controller's restart after it
    can_frame f{};
    f.can_id = CAN_ERR_FLAG | (off ? CAN_ERR_BUSOFF : CAN_ERR_RESTARTED);
    f.len = CAN_ERR_DLC;
    (void)bus_.send(f);
  }
  bus_off_ = off;
}

void SimulatedDrives::setRxTxStalled(bool stalled) {
  std::lock_guard<std::mutex> lock(mutex_);
  stalled_ = stalled;
}

void SimulatedDrives::clearInjections() {
  setBusOff(false);
  std::lock_guard<std::mutex> lock(mutex_);
  stalled_ = false;
  for (auto& dp : drives_) {
    Drive& d = *dp;
    d.heartbeat_silenced = false;
    d.drop_tpdos = 0;
    d.delay_tpdos = 0;
    d.aborts.clear();
    d.force_low = d.force_high = false;
    d.inject_homing_error = false;
    refresh(d);
  }
}

void SimulatedDrives::setHomingError(int drive, bool error) {
  std::lock_guard<std::mutex> lock(mutex_);
  drives_[checked(drive)]->inject_homing_error = error;
}

bool SimulatedDrives::referenced(int drive) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return drives_[checked(drive)]->referenced;
}

NmtState SimulatedDrives::nmtState(int drive) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return drives_[checked(drive)]->nmt;
}
Cia402State SimulatedDrives::cia402State(int drive) const {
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
