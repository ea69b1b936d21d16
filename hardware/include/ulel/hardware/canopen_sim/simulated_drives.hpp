#pragma once
// Three simulated maxon EPOS4 (or EPOS2, per drive: SimulatedDrivesConfig::
// profiles, drive_profile.hpp) drives on one CAN transport, with the core plant
// (sim::Plant) behind them: what `ulel drives simulate` runs, and what the
// master's tests talk to over a socketpair. Each drive i (node nodes[i]) moves
// joint i of the plant. The drives follow CiA 301 / CiA 402 as an EPOS4 does:
//
// NMT. Power-on (construction) and reset communication / reset node: the
//   communication objects (0x1000..0x1FFF) return to their defaults, the drive
//   sends its boot-up (0x700 + n, 0x00) and is Pre-operational. Reset node also
//   resets the application (CiA 402 state machine to Not ready to switch on,
//   0x6040/0x6060/0x6071 to 0). Start -> Operational, Stop -> Stopped (only NMT
//   and heartbeat), Enter pre-operational. SDO works in Pre-operational and
//   Operational, PDOs and SYNC only in Operational.
// SDO. An SdoServer per node on the object dictionary below; PDO mapping writes
//   follow CiA 301: mapping entries are writable only while sub 0 is 0 and the
//   PDO is invalid (COB-ID bit 31), sub 0 checks mappability (0x06040041) and
//   length (0x06040042).
// SYNC (Operational only), per drive, in this order:
//   1. the last RPDO1 received (synchronous, transmission type 0..240) is
//      applied: controlword to the CiA 402 state machine, target torque latched;
//   2. the state machine advances (timed transitions);
//   3. TPDO1 (its mapping, read from the object dictionary) is sent with the
//      plant's measurement at this SYNC instant;
//   4. the plant advances one period with the latched torques.
//   Without SYNC for kFreeRunAfterPeriods periods (the master silent, bus-off)
//   the drives step the plant on their own clock at its period.
//   So a command sent between SYNC k and SYNC k+1 acts from SYNC k+1 on: the
//   bus itself is the one-period command delay, and the plant behind the drives
//   runs with PlantConfig::command_delay off (forced in the constructor).
// Torque. Only in Operation enabled and mode 10 (0x6061): tau = 0x6071 per mille
//   of 0x6076 times N (JointScaling). Holding brake: the EPOS4 brake function
//   engages the brake in every other state; it is the holding-brake law the
//   simulated robot uses too (a stiff PD about the position where it engaged plus the true gravity).
//   Quick stop active: a damping torque stops the joint (the quick-stop ramp).
// Heartbeat. Producer every 0x1017 ms. Consumer of the master per 0x1016 sub 1
//   (node << 16 | time ms), armed by the first heartbeat received: on a timeout
//   the drive sends EMCY 0x8130 and applies 0x6007 (Cia402Device).
// Limit switches. 0x60FD bit 0 (negative) / bit 1 (positive) when the true
//   position passes the device's q_min / q_max (or forced by injection); a
//   pressed switch in Operation enabled faults the drive (EPOS4 EMCY 0x8A85
//   positive / 0x8A84 negative limit switch error).
// Homing (CiA 402 homing mode, 0x6060 = 6) and the "position referenced" flag.
//   The encoders are incremental: after power-on and after reset node the drive is not
//   referenced and 0x6064 counts from an arbitrary power-on count (the plant's absolute count
//   plus SimulatedDrivesConfig::power_on_count_inc; nothing may rely on it). Objects: 0x6098
//   homing method (37, or 35 as older documents number it: "homing on the current position";
//   anything else is refused with 0x06090030), the profile's home position (0x30B0 EPOS4, 0x2081
//   EPOS2; increments) and home move distance (0x30B1, 0x607C; these drives never move to a home,
//   so a non-zero distance ends the homing in a homing error). In mode 6 and Operation enabled a
//   rising edge of controlword bit 4 (homing operation start) runs the method at the next SYNC:
//   the drive shifts its count so that 0x6064 reads the home position at the current position (nothing moves: in mode 6
//   the drive holds the joint as the brake emulation does), then statusword bit 12 (homing attained) and bit 10 (target
//   reached) are set in mode 6; an injected homing error sets bit 13 (homing error) instead, and the drive stays
//   unreferenced. Bits 12/13 are mode-specific: only in mode 6. The drive keeps its shift and its flag over a
//   communication reset and a mode change (as an EPOS until power-off); reset node and power-on clear both. 0x2FF0
//   (manufacturer area, read-only UNSIGNED8, kReferencedObject): 1 once referenced; what the master reads back to know
//   that a powered drive is still referenced (a real drive without the object is treated as unreferenced).
//
// Failure injection (on command, between polls; failure_injection.hpp parses
// them from text): heartbeat loss, EMCY, a drive fault, missing or late TPDOs,
// an SDO abort on a chosen object (or every object), bus-off (an error frame
// CAN_ERR_BUSOFF to the master, then the drives neither send nor take frames:
// off the bus, their master-heartbeat consumers run out and 0x6007 applies), and
// a stalled TX queue (the drives stop reading the bus, so the master's socket
// buffer fills and its bounded sends drop, and send nothing).
//
// Threading. poll() from one thread at a time; start() runs it in a
// background thread on CLOCK_MONOTONIC until stop(). Not RT (the drives are the
// other side of the bus, not the control loop).
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "ulel/hardware/can/socketcan_transport.hpp"
#include "ulel/hardware/canopen/cia402_device.hpp"
#include "ulel/hardware/canopen/cst_scaling.hpp"
#include "ulel/hardware/canopen/drive_profile.hpp"
#include "ulel/hardware/canopen/homing.hpp"
#include "ulel/hardware/canopen/nmt.hpp"
#include "ulel/hardware/canopen/pdo_mapping.hpp"
#include "ulel/hardware/canopen/sdo_server.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives_config.hpp"
#include "ulel/sim/plant.hpp"

namespace ulel::hardware::canopen_sim {

class SimulatedDrives {
 public:
  /// Takes the bus (socketpair end or a real CAN socket). Throws std::invalid_argument naming the field
  /// (node ids, plant configuration). Sends the three boot-ups at `now_ns`.
  SimulatedDrives(can::SocketCanTransport bus, const SimulatedDrivesConfig& config, std::int64_t now_ns);
  ~SimulatedDrives();
  SimulatedDrives(const SimulatedDrives&) = delete;
  SimulatedDrives& operator=(const SimulatedDrives&) = delete;

  /// Handles every frame already received (no waiting), then the timers (heartbeat producer and consumer)
  /// at now_ns. Returns the number of frames handled.
  int poll(std::int64_t now_ns);
  /// Waits up to timeout_ns for a frame, then poll(clock now). For the background thread.
  int pollBlocking(std::int64_t timeout_ns);

  /// Runs pollBlocking() in a thread on CLOCK_MONOTONIC until stop(). Not while calling poll() yourself.
  void start();
  void stop();

  // ---- failure injection (between polls, or while started: they are applied under the lock) ----
  /// The drive stops (true) or resumes (false) its heartbeat.
  void setHeartbeatSilenced(int drive, bool silenced);
  /// Sends one EMCY frame now.
  void sendEmcy(int drive, std::uint16_t code, std::uint8_t error_register, std::int64_t now_ns);
  /// A drive fault (over-current, ...): fault reaction, then Fault with 0x603F = code, and the EMCY.
  void raiseFault(int drive, std::uint16_t code, std::int64_t now_ns);
  /// The next `count` TPDOs of the drive are not sent.
  void dropTpdos(int drive, int count);
  /// The next `count` TPDOs of the drive go out one SYNC late (just before the following one).
  void delayTpdos(int drive, int count);
  /// Every SDO request for index:sub on the drive is aborted with `code` (0 clears).
  void abortSdo(int drive, std::uint16_t index, std::uint8_t sub, std::uint32_t code);
  /// Every SDO request on the drive is aborted with `code` (0 clears). index 0 in abortSdo() means the same.
  void abortEverySdo(int drive, std::uint32_t code) { abortSdo(drive, 0, 0, code); }
  /// Forces a limit switch (positive: high side) pressed or released.
  void forceLimitSwitch(int drive, bool high, bool pressed);
  /// Bus-off (true): sends one error frame with CAN_ERR_BUSOFF (what the master's controller would report),
  /// then the drives are off the bus: they send nothing and discard what arrives; their timers still run
  /// (the master-heartbeat consumer expires and 0x6007 applies). false: back on the bus.
  void setBusOff(bool off);
  /// A stalled bus (true): the drives stop reading frames (the peer's TX queue fills) and send nothing.
  void setRxTxStalled(bool stalled);
  /// The drive's next homing ends with statusword bit 13 (homing error) instead of referencing (true), or
  /// normally again (false).
  void setHomingError(int drive, bool error);
  /// Heals every injected failure (heartbeat, TPDO drops/delays, SDO aborts, bus-off, stall, forced
  /// switches). A drive fault stays latched in the drive until a fault reset, as on an EPOS.
  void clearInjections();

  // ---- inspection (between polls) ----
  [[nodiscard]] canopen::NmtState nmtState(int drive) const;
  [[nodiscard]] session::DriveState cia402State(int drive) const;
  [[nodiscard]] const canopen::ObjectDictionary& dictionary(int drive) const;
  [[nodiscard]] const sim::Plant& plant() const noexcept { return *plant_; }
  [[nodiscard]] DriveCounters counters() const;
  [[nodiscard]] bool brakeEngaged(int drive) const;
  /// The drive has been homed since its last power-on / reset node.
  [[nodiscard]] bool referenced(int drive) const;
  [[nodiscard]] double appliedTorqueNm(int drive) const;
  /// The drive's set-point: 0x6071 (per mille of 0x6076) on an EPOS4, 0x2030 (mA) on an EPOS2; read under
  /// the lock (safe while started).
  [[nodiscard]] std::int16_t targetTorquePermille(
      int drive) const;  ///< the torque the drive commanded in the last SYNC
  [[nodiscard]] const SimulatedDrivesConfig& config() const noexcept { return config_; }
  /// The drives' clock at the last poll, ns. The background thread runs on CLOCK_MONOTONIC shifted so that
  /// it never goes back behind a lockstep clock used before start().
  [[nodiscard]] std::int64_t now() const;
  [[nodiscard]] const std::array<canopen::JointScaling, kDrives>& scaling() const noexcept { return scaling_; }

 private:
  struct Drive;
  void handle(const can_frame& f, std::int64_t now_ns);
  void timers(std::int64_t now_ns);
  void onSync(std::int64_t now_ns);
  void stepPlant();
  [[nodiscard]] std::int64_t clockAt(std::int64_t wall_ns);
  void applyRpdo(Drive& d, std::int64_t now_ns);
  void onControlword(Drive& d, std::uint16_t cw, std::int64_t now_ns);
  void runHoming(Drive& d);
  void refresh(Drive& d);
  void resetCommunication(Drive& d, std::int64_t now_ns);
  void resetApplication(Drive& d);
  void send(const can_frame& f);
  void emcy(Drive& d, std::uint16_t code, std::uint8_t reg);
  [[nodiscard]] int checked(int drive) const;
  [[nodiscard]] canopen::DriveProfile profile(const Drive& d) const;
  [[nodiscard]] double nominal_torque_Nm(const Drive& d) const;
  [[nodiscard]] double peak_torque_Nm(const Drive& d) const;

  SimulatedDrivesConfig config_;
  can::SocketCanTransport bus_;
  std::array<canopen::JointScaling, kDrives> scaling_{};
  std::unique_ptr<sim::Plant> plant_;
  std::array<std::unique_ptr<Drive>, kDrives> drives_;
  DriveCounters counters_{};
  std::int64_t now_ns_ = 0;
  std::int64_t clock_offset_ns_ = 0;
  mutable std::mutex mutex_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::int64_t last_sync_ns_ = 0;       ///< the last SYNC (or free-running step) that advanced the plant
  std::int64_t last_sync_wall_ns_ = 0;  ///< CLOCK_MONOTONIC when the background thread last saw a SYNC
  std::int64_t off_bus_sync_ns_ = 0;    ///< the drives' time of the last SYNC seen while off the bus (bus-off)
  /// sync_clock: a SYNC came since the last NMT reset (node or communication). A master's start-up begins with the
  /// reset, so between two sessions the drives' clock follows CLOCK_MONOTONIC again and does not stand still at the
  /// last session's last SYNC while the next master waits for boot-ups, heartbeats and timed transitions.
  bool synced_since_reset_ = false;
  std::atomic<bool> bus_off_{false};
  std::atomic<bool> stalled_{false};
};

}  // namespace ulel::hardware::canopen_sim
