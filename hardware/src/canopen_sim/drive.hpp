#pragma once
// Internal to the simulated drives (canopen_sim/*.cpp): one drive's state, and the constants its parts share.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "ulel/hardware/canopen/cia402_device.hpp"
#include "ulel/hardware/canopen/homing.hpp"
#include "ulel/hardware/canopen/nmt.hpp"
#include "ulel/hardware/canopen/pdo_mapping.hpp"
#include "ulel/hardware/canopen/sdo_server.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"

namespace ulel::hardware::canopen_sim {

using namespace canopen;

inline constexpr auto kHomingMode = static_cast<std::uint8_t>(homing::kMode);
inline constexpr std::int8_t kHomingOnCurrentPosition = homing::kMethodCurrentPosition;
inline constexpr std::int8_t kHomingOnCurrentPositionOld = homing::kMethodCurrentPositionOld;
inline constexpr std::uint16_t kHomingAttained = homing::kStatuswordAttained;
inline constexpr std::uint16_t kHomingError = homing::kStatuswordError;
inline constexpr std::uint16_t kHomingStart = homing::kControlwordStart;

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

}  // namespace ulel::hardware::canopen_sim
