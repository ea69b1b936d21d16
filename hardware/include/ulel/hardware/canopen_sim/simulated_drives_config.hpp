#pragma once
// What the simulated drives (simulated_drives.hpp) are configured with, and the counters they keep.
#include <array>
#include <cstdint>

#include "ulel/hardware/canopen/cia402_device.hpp"
#include "ulel/hardware/canopen/cst_scaling.hpp"
#include "ulel/hardware/canopen/drive_profile.hpp"
#include "ulel/hardware/canopen/homing.hpp"
#include "ulel/sim/plant.hpp"
#include "ulel/types.hpp"

namespace ulel::hardware::canopen_sim {

inline constexpr int kDrives = kJoints;
/// Periods without SYNC after which the drives step the plant on their own clock (the arm does not stop
/// because the master did: the brakes, quick stops and 0x6007 reactions then act on a moving arm).
inline constexpr int kFreeRunAfterPeriods = 5;
/// SimulatedDrivesConfig::sync_clock_gap_ns by default: wall time without SYNC after which the drives' clock follows
/// CLOCK_MONOTONIC. Long: a lockstep master pauses for its recorder, and in the VM everything is ~100x slower.
inline constexpr std::int64_t kSyncClockGapNs = 30'000'000'000;

/// EPOS4-style identity (0x1018). maxon's CiA vendor id is 0x000000FB.
struct DriveIdentity {
  std::uint32_t vendor_id = 0x000000FB;
  std::uint32_t product_code = 0x65500000;  ///< simulated EPOS4 (documented as such in 0x1008)
  std::uint32_t revision = 0x01700000;
  std::uint32_t serial = 0;  ///< 0: 0x5100 + node
};

inline constexpr std::uint32_t kEpos2ProductCode = 0x63500000;  ///< simulated EPOS2 (0x1018 sub 2)
/// The simulated drives' "position referenced" object (see the header comment and canopen/homing.hpp).
inline constexpr std::uint16_t kReferencedObject = canopen::homing::kReferencedObject;

struct SimulatedDrivesConfig {
  std::array<std::uint8_t, kDrives> nodes{1, 2, 3};
  /// Per drive: EPOS4 in CST (0x6071 per mille of 0x6076) or EPOS2 in current mode (0x2030 mA, no 0x6076).
  std::array<canopen::DriveProfile, kDrives> profiles{canopen::DriveProfile::Epos4Cst, canopen::DriveProfile::Epos4Cst,
                                                      canopen::DriveProfile::Epos4Cst};
  sim::PlantConfig plant{};
  Vec3 q0_rad = Vec3(0.3, 1.0, 0.0);
  std::array<canopen::JointScaling, kDrives> scaling{};  ///< default: from plant.device, 16384 counts, +1, 0 rad
  bool scaling_from_device = true;                       ///< ignore `scaling` and derive it from plant.device
  canopen::Cia402DeviceConfig cia402{};
  DriveIdentity identity{};
  double brake_bandwidth_radps = 40.0;
  bool limit_switch_faults = true;
  std::uint16_t default_heartbeat_ms = 0;  ///< 0x1017 after a communication reset (0: off, as the master sets it)
  /// The background thread's clock (start()). false: CLOCK_MONOTONIC, as a real drive. true: the SYNC
  /// clock: while SYNCs arrive (no gap longer than sync_clock_gap_ns of wall time), the drives' time is the last SYNC's
  /// plus one period, so it advances exactly one period per SYNC however fast the master sends them; before the first
  /// SYNC, after such a gap and after an NMT reset (a new master's start-up, until its first SYNC) it follows
  /// CLOCK_MONOTONIC (never going back), so a master that died is still detected and the next one starts.
  /// Off the bus (setBusOff) the drives take no SYNC, but their clock still advances one period per SYNC on the wire.
  /// With it a master in lockstep (SessionEngine ClockMode::Lockstep) sees heartbeats, timed CiA 402 transitions and
  /// scheduled failures at the same cycles every run. Simulation only: `ulel drives simulate --sync-clock`.
  bool sync_clock = false;
  /// sync_clock: wall time without SYNC, ns, after which the drives' clock follows CLOCK_MONOTONIC (a real drive's
  /// clock: its heartbeat consumer then times the silent master). Tests of a master's silence shorten it.
  std::int64_t sync_clock_gap_ns = kSyncClockGapNs;
  /// Per drive: added to the plant's absolute count while the drive is not referenced (after power-on and reset
  /// node): the arbitrary start of an incremental count. Homing removes it (see the header comment).
  std::array<std::int32_t, kDrives> power_on_count_inc{};
};

/// Frames the simulated drives sent and what they did, for tests and the CLI log.
struct DriveCounters {
  std::uint64_t syncs = 0;
  std::uint64_t tpdos_sent = 0;
  std::uint64_t rpdos_received = 0;
  std::uint64_t rpdos_malformed = 0;
  std::uint64_t heartbeats_sent = 0;
  std::uint64_t emcys_sent = 0;
  std::uint64_t master_heartbeat_timeouts = 0;
};

}  // namespace ulel::hardware::canopen_sim
