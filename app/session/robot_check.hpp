#pragma once
// The real robot's check before a session: what `ulel hardware check` lists (cli/hardware_command.cpp)
// and what the GUI's pre-check shows per drive (gui/session/session_precheck.hpp), from one probe.
// SDO reads only: nothing is started, reset or moved, so a session may follow at once.
//
// Per drive: node, device type (0x1000), device name (0x1008), identity (0x1018: vendor, product,
// revision i.e. firmware, serial), NMT state (from its heartbeat, waited for up to two heartbeat
// periods), CiA 402 state (decoded from the statusword 0x6041), fault code (0x603F), limit
// switches (0x60FD bits 0 and 1), and referencing.
//
// The rules (driveIssues): a drive that does not answer, is not a CiA 402 drive, whose statusword is
// none of the CiA 402 states or shows Fault / Fault reaction active, that reports a fault code, or
// that stands on a limit switch fails the check; so do a bus that does not open and a control period
// the bus cannot carry (bus_load.hpp). An unknown NMT state (a drive without a heartbeat) does not:
// the master sets the heartbeat itself at start-up.
//
// Referencing: the encoders are incremental; a drive reports whether it has been homed since its power-on
// in 0x2FF0 (hardware/canopen/homing.hpp; a drive without the object counts as not referenced). Not
// being referenced does not fail the check: the session's start-up references the drives once the
// therapist confirms the reference pose (CanRobotBackend::confirm_reference_pose).
//
// Threads: blocking (bounded SDO timeouts), for a worker thread, never the GUI's or the RT thread.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "session/session_request.hpp"
#include "ulel/hardware/can/socketcan_transport.hpp"
#include "ulel/hardware/canopen/bus_load.hpp"
#include "ulel/hardware/canopen/cia402.hpp"
#include "ulel/hardware/canopen/nmt.hpp"
#include "ulel/types.hpp"

namespace ulel::app {

struct DriveReport {
  std::uint8_t node = 0;
  bool found = false;
  std::string not_found;  ///< why it did not answer 0x1000 (the SDO client's message), when !found
  std::uint32_t device_type = 0;
  std::optional<std::string> device_name;  ///< 0x1008; nullopt: not readable
  std::uint32_t vendor_id = 0, product_code = 0, revision = 0, serial = 0;
  std::optional<hardware::canopen::NmtState> nmt;  ///< nullopt: no heartbeat seen
  bool heartbeat_off = false;                      ///< 0x1017 reads 0
  std::optional<std::uint16_t> statusword;
  std::uint16_t fault_code = 0;                        ///< 0x603F; 0: none
  std::optional<bool> negative_limit, positive_limit;  ///< pressed; nullopt: 0x60FD not readable
  /// 0x2FF0 (see the header); nullopt only for a drive that was not found.
  std::optional<bool> referenced;

  [[nodiscard]] bool isCia402Drive() const noexcept { return (device_type & 0xFFFFU) == 402U; }
  [[nodiscard]] session::DriveState cia402State() const noexcept;
};

/// What fails a drive's check (see the header).
enum class DriveIssue : std::uint8_t { NotFound, NotCia402Drive, StateUnknown, Fault, FaultCode, LimitSwitch };
[[nodiscard]] std::vector<DriveIssue> driveIssues(const DriveReport& drive);

/// Reads the three drives on `bus` (nodes: shoulder, elbow, wrist), each SDO transfer bounded by sdo_timeout_ns.
[[nodiscard]] std::array<DriveReport, kJoints> probeDrives(hardware::can::SocketCanTransport& bus,
                                                           const std::array<std::uint8_t, kJoints>& nodes,
                                                           std::int64_t sdo_timeout_ns);

/// The COB-IDs the probe receives for `nodes` (SDO responses, heartbeats, EMCY).
[[nodiscard]] std::vector<std::uint32_t> probeCobIds(const std::array<std::uint8_t, kJoints>& nodes);

struct RobotCheckReport {
  std::string interface;
  std::string bus_error;  ///< the bus did not open (English, the transport's words); drives unread then
  std::array<DriveReport, kJoints> drives{};
  double period_s = 0.0;
  double bitrate_bps = 0.0;
  hardware::canopen::BusLoad load{};
  std::string budget_problem;  ///< "" when the cyclic exchange fits the bus budget (checkBusBudget)
  [[nodiscard]] bool passed() const;
};

/// The check of the robot a session request names: opens its bus (CanRobotBackend::open_bus, else a
/// SocketCAN socket on can.interface), probes can.robot.nodes with can.robot's SDO timeout, and the
/// bus load of can.robot's period and bit rate. Never throws for the bus or the drives: bus_error says.
[[nodiscard]] RobotCheckReport checkCanRobot(const CanRobotBackend& can);

}  // namespace ulel::app
