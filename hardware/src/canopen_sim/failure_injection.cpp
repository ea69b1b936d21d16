#include "ulel/hardware/canopen_sim/failure_injection.hpp"

#include <cmath>
#include <stdexcept>

#include "canopen_sim/drive.hpp"
#include "ulel/hardware/canopen/emcy.hpp"

namespace ulel::hardware::canopen_sim {

using namespace canopen;

namespace {
struct KindName {
  FailureKind kind;
  const char* name;
};
constexpr KindName kKinds[] = {
    {FailureKind::HeartbeatLoss, "heartbeat-loss"},
    {FailureKind::Emcy, "emcy"},
    {FailureKind::DriveFault, "fault"},
    {FailureKind::BusOff, "bus-off"},
    {FailureKind::TpdoMissing, "tpdo-missing"},
    {FailureKind::TpdoLate, "tpdo-late"},
    {FailureKind::TxStall, "tx-stall"},
    {FailureKind::SdoAbort, "sdo-abort"},
    {FailureKind::HomingError, "homing-error"},
    {FailureKind::Clear, "clear"},
};
constexpr int kForever = 1 << 30;

std::string kindList() {
  std::string s;
  for (const auto& k : kKinds) s += (s.empty() ? "" : ", ") + std::string(k.name);
  return s;
}
}  // namespace

const char* toString(FailureKind k) noexcept {
  for (const auto& e : kKinds) {
    if (e.kind == k) return e.name;
  }
  return "?";
}

Failure parseFailure(const std::string& text, const std::array<std::uint8_t, kDrives>& nodes) {
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  Failure f;
  bool known = false;
  for (const auto& k : kKinds) {
    if (kind == k.name) {
      f.kind = k.kind;
      known = true;
    }
  }
  if (!known) throw std::invalid_argument("unknown failure '" + kind + "' (expected one of " + kindList() + ")");
  if (colon == std::string::npos) return f;
  const std::string node = text.substr(colon + 1);
  std::size_t used = 0;
  int id = -1;
  try {
    id = std::stoi(node, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != node.size()) throw std::invalid_argument("failure node '" + node + "' is not a node id");
  for (int i = 0; i < kDrives; ++i) {
    if (nodes[static_cast<std::size_t>(i)] == id) {
      f.drive = i;
      return f;
    }
  }
  throw std::invalid_argument("failure node " + std::to_string(id) + " is not one of the simulated drives");
}

ScheduledFailure parseScheduledFailure(const std::string& text, const std::array<std::uint8_t, kDrives>& nodes) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw std::invalid_argument("expected AT_S:KIND[:NODE], got '" + text + "'");
  const std::string at = text.substr(0, colon);
  ScheduledFailure s;
  std::size_t used = 0;
  try {
    s.at_s = std::stod(at, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != at.size() || !std::isfinite(s.at_s) || s.at_s < 0) {
    throw std::invalid_argument("failure time '" + at + "' is not a number of seconds >= 0");
  }
  s.failure = parseFailure(text.substr(colon + 1), nodes);
  return s;
}

void inject(SimulatedDrives& drives, const Failure& f, std::int64_t now_ns) {
  switch (f.kind) {
    case FailureKind::HeartbeatLoss:
      drives.setHeartbeatSilenced(f.drive, true);
      break;
    case FailureKind::Emcy:
      drives.sendEmcy(f.drive, kInjectedEmcyCode, canopen::kErrGeneric | canopen::kErrTemperature, now_ns);
      break;
    case FailureKind::DriveFault:
      drives.raiseFault(f.drive, kInjectedFaultCode, now_ns);
      break;
    case FailureKind::BusOff:
      drives.setBusOff(true);
      break;
    case FailureKind::TpdoMissing:
      drives.dropTpdos(f.drive, kForever);
      break;
    case FailureKind::TpdoLate:
      drives.delayTpdos(f.drive, kForever);
      break;
    case FailureKind::TxStall:
      drives.setRxTxStalled(true);
      break;
    case FailureKind::SdoAbort:
      drives.abortEverySdo(f.drive, kInjectedSdoAbortCode);
      break;
    case FailureKind::HomingError:
      drives.setHomingError(f.drive, true);
      break;
    case FailureKind::Clear:
      drives.clearInjections();
      break;
  }
}

// ---- the setters of SimulatedDrives (under the lock) ----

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

}  // namespace ulel::hardware::canopen_sim
