#pragma once
// Referencing the real robot's incremental encoders (issue 10): the therapist places the
// exoskeleton at the device's reference pose (CanopenRobotConfig::reference_pose_rad, the
// device file's can.joints[].reference_rad) and confirms; the drives then home on the
// current position (CiA 402 homing method 37, canopen_robot.hpp), so that the current
// position reads the reference angles. The drives keep the reference while powered: a
// later session finds them referenced; a drive that reboots loses it.
//
// For every front end: `ulel hardware reference --confirm-pose`, `session run --backend canopen
// --confirm-reference-pose` (SessionService), and the GUI (call referenceByConfirmedPose()
// off the GUI thread: it blocks on the bus for up to a few lifecycle timeouts). Not RT.
#include <array>
#include <memory>

#include "session/session_request.hpp"
#include "ulel/database/database.hpp"
#include "ulel/hardware/canopen_robot.hpp"
#include "ulel/model/device_config.hpp"

namespace ulel::app {

/// What the referencing found, per joint (shoulder, elbow, wrist).
struct ReferencingResult {
  std::array<std::uint8_t, kJoints> nodes{};
  std::array<bool, kJoints> referenced{};
  Vec3 q_rad = Vec3::Zero();  ///< the reference pose the drives now read, rad
};

/// The station's whole referencing step: locks the CAN interface (database device lock, as a session
/// does: a session running on that bus refuses it), opens the bus (or can.open_bus), starts the drives up
/// (configure: NMT, SDO; drives disabled, brakes on), references them at the confirmed pose and leaves them
/// disabled. `device` replaces can.can.robot.device (one device description, as in a session).
/// Throws SessionRequestError (a bad configuration, the bus in use) or SessionBackendError (the bus, the drives, a
/// homing error: named).
[[nodiscard]] ReferencingResult referenceByConfirmedPose(const database::Database& db, const CanRobotBackend& can,
                                                         const model::DeviceConfig& device);

/// Opens the bus (can.open_bus, else SocketCAN on can.can.interface with the master's filters) and starts the
/// drives up (configure: NMT, SDO configuration; disabled, brakes on), as a session and the referencing do.
/// Throws SessionRequestError (the configuration, named) or SessionBackendError (the transport, the drives).
[[nodiscard]] std::unique_ptr<hardware::CanopenRobot> openConfiguredCanRobot(const CanRobotBackend& can,
                                                                             const hardware::CanopenRobotConfig& rc);

/// The referencing on a configured (Inactive) robot. Throws SessionBackendError naming the cause.
void referenceConfirmedPose(hardware::CanopenRobot& robot);
/// Throws SessionRequestError (ReferencePose) naming the first unreferenced joint and its drive, and what to do.
void requireReferenced(const hardware::CanopenRobot& robot);

}  // namespace ulel::app
