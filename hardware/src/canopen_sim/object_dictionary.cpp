// One drive's object dictionary (CiA 301 communication objects, CiA 402 and maxon application objects) and
// its rebuild on a communication reset.
#include <string>
#include <vector>

#include "canopen_sim/drive.hpp"
#include "ulel/hardware/canopen/cob_id.hpp"
#include "ulel/hardware/canopen/sdo_abort.hpp"
#include "ulel/hardware/canopen/sdo_client.hpp"

namespace ulel::hardware::canopen_sim {

using namespace canopen;

namespace {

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

}  // namespace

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

}  // namespace ulel::hardware::canopen_sim
