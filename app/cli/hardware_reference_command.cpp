// `ulel hardware reference --confirm-pose`: the referencing step of the real robot
// (robot_referencing.hpp). The therapist (or the clinical engineer) has placed the
// exoskeleton at the device's reference pose (can.joints[].reference_rad of the device
// file); the drives then home on the current position and keep the reference while
// powered, so that the following sessions start referenced. Without --confirm-pose
// nothing is done: the confirmation is the operator's, never assumed.
#include <QCommandLineParser>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/database_option.hpp"
#include "session/robot_referencing.hpp"
#include "ulel/angles.hpp"
#include "ulel/hardware/can_device_config_file.hpp"
#include "ulel/joints.hpp"

namespace ulel::app {

int runHardwareReference(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(
      Cli::tr("ulel hardware reference --interface IF --confirm-pose: reference the drives' incremental encoders.\n"
              "Place the exoskeleton at the device's reference pose first (the device file's\n"
              "can.joints[].reference_rad); the drives then home on the current position (CiA 402 method 37),\n"
              "nothing moves, and they stay referenced until they power off or reset. Sessions over CAN refuse\n"
              "unreferenced drives."));
  p.addHelpOption();
  p.addOption({"interface", Cli::tr("CAN interface (default: the device file's, else can0)."), "IF"});
  p.addOption({"device-config", Cli::tr("Device configuration file (JSON) with its \"can\" object."), "FILE"});
  p.addOption({"confirm-pose", Cli::tr("Confirm that the exoskeleton is at the device's reference pose.")});
  addDatabaseOption(p);
  parseArguments(p, QStringList{"ulel hardware reference"} + args);
  if (!p.positionalArguments().isEmpty())
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "expected: ulel hardware reference --confirm-pose ..."));
  if (!p.isSet("confirm-pose"))
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli",
                                       "--confirm-pose is required: place the exoskeleton at the device's reference "
                                       "pose, then confirm it with --confirm-pose"));
  CanRobotBackend can;
  if (p.isSet("device-config")) {
    try {
      can.can = hardware::loadCanDeviceConfig(p.value("device-config").toStdString());
    } catch (const hardware::DeviceConfigError& e) {
      throw UsageError(e);
    }
  }
  if (p.isSet("interface")) {
    can.can.interface = p.value("interface").toStdString();
    if (can.can.interface.empty())
      throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--interface must name a CAN interface"));
  }
  auto db = openDatabase(p, DatabaseAccess::Write);  // the station's device lock on the bus
  const ReferencingResult r = referenceByConfirmedPose(*db, can, can.can.robot.device);
  QString out;
  for (int j = 0; j < kJoints; ++j) {
    out += Cli::tr("node %1 (%2): %3 at %4°\n")
               .arg(r.nodes[j])
               .arg(QCoreApplication::translate("joint", jointNameOf(j).data()))
               .arg(r.referenced[j] ? Cli::tr("referenced") : Cli::tr("not referenced"))
               .arg(r.q_rad[j] * kDegPerRad, 0, 'f', 1);
  }
  printOut(out);
  return 0;
}

}  // namespace ulel::app
