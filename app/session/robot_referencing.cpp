#include "session/robot_referencing.hpp"

#include <QString>
#include <memory>
#include <stdexcept>

#include "session/session_recording.hpp"
#include "session/session_request_error.hpp"
#include "session/session_service.hpp"
#include "ulel/hardware/canopen_robot_factory.hpp"
#include "ulel/joints.hpp"
#include "ulel/session/backend_kind.hpp"

namespace ulel::app {

std::unique_ptr<hardware::CanopenRobot> openConfiguredCanRobot(const CanRobotBackend& can,
                                                               const hardware::CanopenRobotConfig& rc) {
  std::unique_ptr<hardware::CanopenRobot> robot;
  try {
    robot = can.open_bus ? std::make_unique<hardware::CanopenRobot>(can.open_bus(), rc)
                         : hardware::openCanopenRobot(can.can.interface, rc);
  } catch (const std::invalid_argument& e) {  // the configuration (reference pose, bus budget, nodes, ...), named
    throw SessionRequestError(SessionField::DeviceConfig, "session.can_config.invalid",
                              QT_TRANSLATE_NOOP("ulel::session", "the CAN configuration: %1"),
                              {QString::fromUtf8(e.what())});
  } catch (const std::exception& e) {  // the transport (no AF_CAN, no such interface, ...)
    throw SessionBackendError(QT_TRANSLATE_NOOP("ulel::session", "the CAN bus %1: %2"),
                              {QString::fromStdString(can.can.interface), QString::fromUtf8(e.what())});
  }
  if (robot->configure() != session::BackendStatus::Ok)
    throw SessionBackendError(QT_TRANSLATE_NOOP("ulel::session", "the drives did not start up: %1"),
                              {QString::fromUtf8(robot->lastError())});
  return robot;
}

void referenceConfirmedPose(hardware::CanopenRobot& robot) {
  if (robot.referenceAtConfirmedPose() != session::BackendStatus::Ok)
    throw SessionBackendError(QT_TRANSLATE_NOOP("ulel::session", "the drives could not be referenced: %1"),
                              {QString::fromUtf8(robot.lastError())});
}

void requireReferenced(const hardware::CanopenRobot& robot) {
  for (int j = 0; j < kJoints; ++j) {
    if (robot.positionReferenced(j)) continue;
    throw SessionRequestError(
        SessionField::ReferencePose, "session.reference.not_referenced",
        QT_TRANSLATE_NOOP("ulel::session",
                          "the %1 drive (node %2) is not referenced (incremental encoder): place the exoskeleton at "
                          "the device's reference pose and confirm it"),
        {UiText("joint", jointNameOf(j).data()), UiText(QString::number(robot.config().nodes[j]))});
  }
}

ReferencingResult referenceByConfirmedPose(const database::Database& db, const CanRobotBackend& can,
                                           const model::DeviceConfig& device) {
  hardware::CanopenRobotConfig rc = can.can.robot;
  rc.device = device;
  const std::string backend(session::toString(session::BackendKind::Canopen));
  const database::DeviceLock lock =
      SessionRecording::lockDevice(db, backend, can.can.interface, "referencing at the confirmed pose");
  const std::unique_ptr<hardware::CanopenRobot> robot = openConfiguredCanRobot(can, rc);
  referenceConfirmedPose(*robot);
  ReferencingResult r;
  r.nodes = rc.nodes;
  r.q_rad = rc.reference_pose_rad;
  for (int j = 0; j < kJoints; ++j) r.referenced[j] = robot->positionReferenced(j);
  return r;
}

}  // namespace ulel::app
