#include "gui/session/robot_precheck.hpp"

#include <QCoreApplication>
#include <QLocale>
#include <QStringList>

#include "text/joint_text.hpp"
#include "ulel/hardware/canopen/emcy.hpp"

namespace ulel::app {

namespace {

using hardware::canopen::NmtState;
using session::DriveState;

QString hex(std::uint64_t v, int width) {
  return QStringLiteral("0x%1").arg(QStringLiteral("%1").arg(v, width, 16, QLatin1Char('0')).toUpper());
}

QString cia402Text(DriveState s) {
  switch (s) {
    case DriveState::NotReadyToSwitchOn:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "not ready to switch on");
    case DriveState::SwitchOnDisabled:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "switch on disabled");
    case DriveState::ReadyToSwitchOn:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "ready to switch on");
    case DriveState::SwitchedOn:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "switched on");
    case DriveState::OperationEnabled:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "operation enabled");
    case DriveState::QuickStopActive:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "quick stop active");
    case DriveState::FaultReactionActive:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "fault reaction active");
    case DriveState::Fault:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "fault");
    case DriveState::Unknown:
      break;
  }
  return QCoreApplication::translate("ulel::app::RobotPreCheck", "unknown");
}

QString nmtText(const DriveReport& d) {
  if (!d.nmt)
    return d.heartbeat_off ? QCoreApplication::translate("ulel::app::RobotPreCheck", "unknown (heartbeat off)")
                           : QCoreApplication::translate("ulel::app::RobotPreCheck", "unknown (no heartbeat)");
  switch (*d.nmt) {
    case NmtState::BootUp:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "boot-up");
    case NmtState::Stopped:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "stopped");
    case NmtState::Operational:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "operational");
    case NmtState::PreOperational:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "pre-operational");
  }
  return QCoreApplication::translate("ulel::app::RobotPreCheck", "unknown");
}

QString switchText(const std::optional<bool>& pressed) {
  if (!pressed) return QCoreApplication::translate("ulel::app::RobotPreCheck", "unknown");
  return *pressed ? QCoreApplication::translate("ulel::app::RobotPreCheck", "PRESSED")
                  : QCoreApplication::translate("ulel::app::RobotPreCheck", "released");
}

QString issueText(DriveIssue i, const DriveReport& d) {
  switch (i) {
    case DriveIssue::NotFound:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "node %1 does not answer (%2)")
          .arg(d.node)
          .arg(QString::fromStdString(d.not_found));
    case DriveIssue::NotCia402Drive:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "not a CiA 402 drive (device type %1)")
          .arg(hex(d.device_type, 8));
    case DriveIssue::StateUnknown:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "its CiA 402 state cannot be read");
    case DriveIssue::Fault:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "the drive is in %1")
          .arg(cia402Text(d.cia402State()));
    case DriveIssue::FaultCode:
      return QCoreApplication::translate("ulel::app::RobotPreCheck", "fault %1 %2")
          .arg(hex(d.fault_code, 4), QString::fromLatin1(hardware::canopen::describeEmcyErrorCode(d.fault_code)));
    case DriveIssue::LimitSwitch:
      return QCoreApplication::translate("ulel::app::RobotPreCheck",
                                         "a limit switch is pressed: move the joint off it");
  }
  return {};
}

QString driveName(int joint) {
  return QCoreApplication::translate("ulel::app::RobotPreCheck", "Drive %1").arg(jointLabel(joint));
}

}  // namespace

CanBackendChoice robotChoice(const StationRobot& robot) {
  CanBackendChoice c;
  if (!robot.interface.trimmed().isEmpty()) c.interface = robot.interface.trimmed().toStdString();
  if (!robot.device_config.trimmed().isEmpty()) c.device_config_path = robot.device_config.trimmed().toStdString();
  if (robot.period_ms != 0) c.period_ms = robot.period_ms;
  return c;
}

QString robotDescription(const StationRobot& robot) {
  if (!robot.can)
    return QCoreApplication::translate("ulel::app::RobotPreCheck",
                                       "No real robot on this station: sessions run on the simulated arm.");
  QStringList parts;
  parts << (robot.interface.trimmed().isEmpty()
                ? QCoreApplication::translate("ulel::app::RobotPreCheck",
                                              "CANopen drives on the device file's CAN interface")
                : QCoreApplication::translate("ulel::app::RobotPreCheck", "CANopen drives on %1")
                      .arg(robot.interface.trimmed()));
  parts << (robot.device_config.trimmed().isEmpty()
                ? QCoreApplication::translate("ulel::app::RobotPreCheck", "built-in device configuration")
                : QCoreApplication::translate("ulel::app::RobotPreCheck", "device file %1")
                      .arg(robot.device_config.trimmed()));
  parts << (robot.period_ms == 0
                ? QCoreApplication::translate("ulel::app::RobotPreCheck", "the device file's period")
                : QCoreApplication::translate("ulel::app::RobotPreCheck", "%1 ms period").arg(robot.period_ms));
  return parts.join(QStringLiteral(" · "));
}

PreCheckItem robotItem(const RobotCheckReport& r) {
  const QString bus = QString::fromStdString(r.interface);
  if (!r.bus_error.empty())
    return {PreCheckItem::Status::Failed,
            QCoreApplication::translate("ulel::app::RobotPreCheck",
                                        "The CAN bus %1 does not open: %2. Check the interface (ip link) and the "
                                        "settings, then check again.")
                .arg(bus, QString::fromStdString(r.bus_error))};
  if (!r.budget_problem.empty())
    return {PreCheckItem::Status::Failed,
            QCoreApplication::translate("ulel::app::RobotPreCheck", "The bus cannot carry the session: %1")
                .arg(QString::fromStdString(r.budget_problem))};
  QStringList problems;
  int found = 0;
  for (int j = 0; j < kJoints; ++j) {
    const DriveReport& d = r.drives[static_cast<std::size_t>(j)];
    if (d.found) ++found;
    for (DriveIssue i : driveIssues(d))
      problems << QCoreApplication::translate("ulel::app::RobotPreCheck", "%1: %2").arg(driveName(j), issueText(i, d));
  }
  const QString load = QCoreApplication::translate("ulel::app::RobotPreCheck", "bus load %1 % at %2 ms")
                           .arg(QLocale().toString(100.0 * r.load.load, 'f', 1))
                           .arg(QLocale().toString(r.period_s * 1e3, 'f', 0));
  if (!problems.isEmpty())
    return {PreCheckItem::Status::Failed,
            QCoreApplication::translate("ulel::app::RobotPreCheck",
                                        "The robot is not ready (%1 of 3 drives found on %2): %3. Check the "
                                        "drives' power, cabling and faults, then check again.")
                .arg(found)
                .arg(bus, problems.join(QStringLiteral("; ")))};
  return {PreCheckItem::Status::Passed,
          QCoreApplication::translate("ulel::app::RobotPreCheck", "3 drives ready on %1, %2").arg(bus, load)};
}

std::vector<PreCheckRow> driveRows(const RobotCheckReport& r) {
  std::vector<PreCheckRow> rows;
  if (!r.bus_error.empty()) return rows;
  for (int j = 0; j < kJoints; ++j) {
    const DriveReport& d = r.drives[static_cast<std::size_t>(j)];
    const auto issues = driveIssues(d);
    QStringList lines;
    if (!d.found) {
      lines << issueText(DriveIssue::NotFound, d);
    } else {
      lines << QCoreApplication::translate("ulel::app::RobotPreCheck", "node %1, %2")
                   .arg(d.node)
                   .arg(d.device_name ? QString::fromStdString(*d.device_name)
                                      : QCoreApplication::translate("ulel::app::RobotPreCheck", "no device name"));
      lines << QCoreApplication::translate("ulel::app::RobotPreCheck",
                                           "identity: vendor %1, product %2, firmware %3, serial %4")
                   .arg(hex(d.vendor_id, 8), hex(d.product_code, 8), hex(d.revision, 8), hex(d.serial, 8));
      lines << QCoreApplication::translate("ulel::app::RobotPreCheck", "NMT %1; CiA 402: %2 (statusword %3)")
                   .arg(nmtText(d), cia402Text(d.cia402State()),
                        d.statusword ? hex(*d.statusword, 4) : QStringLiteral("—"));
      lines << QCoreApplication::translate("ulel::app::RobotPreCheck", "limit switches: negative %1, positive %2; %3")
                   .arg(switchText(d.negative_limit), switchText(d.positive_limit),
                        d.fault_code != 0 ? issueText(DriveIssue::FaultCode, d)
                                          : QCoreApplication::translate("ulel::app::RobotPreCheck", "no fault"));
      // The drive's reference state (lost at a power-off or reset; unknown until the check reads it).
      lines << (d.referenced
                    ? (*d.referenced
                           ? QCoreApplication::translate("ulel::app::RobotPreCheck", "position referenced")
                           : QCoreApplication::translate("ulel::app::RobotPreCheck", "position not referenced"))
                    : QCoreApplication::translate("ulel::app::RobotPreCheck",
                                                  "position referenced at the session's start (incremental encoder)"));
      for (DriveIssue i : issues)
        if (i != DriveIssue::FaultCode) lines << issueText(i, d);
    }
    rows.push_back({driveName(j),
                    {issues.empty() ? PreCheckItem::Status::Passed : PreCheckItem::Status::Failed,
                     lines.join(QLatin1Char('\n'))}});
  }
  return rows;
}

PreCheckItem referenceItem(const RobotCheckReport& r, bool pose_confirmed, const Vec3& reference_pose_rad) {
  QStringList unreferenced;
  for (int j = 0; j < kJoints; ++j) {
    const DriveReport& d = r.drives[static_cast<std::size_t>(j)];
    if (d.found && !(d.referenced && *d.referenced)) unreferenced << driveName(j);
  }
  if (unreferenced.isEmpty())
    return {PreCheckItem::Status::Passed,
            QCoreApplication::translate("ulel::app::RobotPreCheck", "every drive is referenced since its power-on")};
  const QString pose = QCoreApplication::translate("ulel::app::RobotPreCheck", "shoulder %1°, elbow %2°, wrist %3°")
                           .arg(degreesText(reference_pose_rad[0]), degreesText(reference_pose_rad[1]),
                                degreesText(reference_pose_rad[2]));
  const QString drives = unreferenced.join(QStringLiteral(", "));
  if (pose_confirmed)
    return {PreCheckItem::Status::Passed,
            QCoreApplication::translate("ulel::app::RobotPreCheck",
                                        "%1 not referenced: referenced at Start at the confirmed reference pose (%2)")
                .arg(drives, pose)};
  return {PreCheckItem::Status::Failed,
          QCoreApplication::translate("ulel::app::RobotPreCheck",
                                      "%1 not referenced (incremental encoders): place the exoskeleton at its "
                                      "reference pose (%2) and confirm it above")
              .arg(drives, pose)};
}

std::vector<PreCheckRow> pendingDriveRows() {
  std::vector<PreCheckRow> rows;
  for (int j = 0; j < kJoints; ++j)
    rows.push_back({driveName(j),
                    {PreCheckItem::Status::Pending,
                     QCoreApplication::translate("ulel::app::RobotPreCheck", "Reading the drive…")}});
  return rows;
}

}  // namespace ulel::app
