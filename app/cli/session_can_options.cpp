#include "cli/session_can_options.hpp"

#include <string>

#include "cli/cli_support.hpp"
#include "session/can_backend_choice.hpp"

namespace ulel::app {

void addCanBackendOptions(QCommandLineParser& p) {
  p.addOption(
      {"interface", Cli::tr("--backend canopen: the CAN interface (default: the device file's, else can0)."), "IF"});
  p.addOption({"device-config", Cli::tr("--backend canopen: device configuration file (JSON) with its \"can\" object."),
               "FILE"});
  p.addOption({"period-ms",
               Cli::tr("--backend canopen: control period, 1, 2, 5 or 10 ms (default: the device file's, else 1)."),
               "N"});
  p.addOption(
      {"confirm-reference-pose",
       Cli::tr("--backend canopen: the exoskeleton is at the device's reference pose (can.joints[].reference_rad); "
               "reference the drives there before the session (needed once after the drives power up).")});
  p.addOption(
      {"sync-clock-drives",
       Cli::tr("--backend canopen: the drives are `ulel drives simulate --sync-clock`; run in lockstep with them.")});
}

void applyCanBackendOptions(const QCommandLineParser& p, SessionRequest& request) {
  for (const char* sim_only : {"subject", "spasticity", "start-pose", "seed", "spasm"}) {
    if (p.isSet(sim_only))
      throw UsageError(
          QT_TRANSLATE_NOOP("ulel::cli", "--%1 is an option of the simulated arm, not of --backend canopen"),
          {QString::fromLatin1(sim_only)});
  }
  if (p.isSet("device-config") && p.isSet("config"))
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--config and --device-config: give one device configuration"));
  CanBackendChoice choice;
  if (p.isSet("device-config")) choice.device_config_path = p.value("device-config").toStdString();
  if (p.isSet("interface")) choice.interface = p.value("interface").toStdString();
  if (p.isSet("period-ms")) choice.period_ms = parseInteger(p.value("period-ms"), "period-ms");
  choice.drives_on_sync_clock = p.isSet("sync-clock-drives");
  applyCanBackendChoice(choice, request);  // the GUI's station robot makes its request with the same call
  std::get<CanRobotBackend>(request.backend).confirm_reference_pose = p.isSet("confirm-reference-pose");
  request.clock = choice.drives_on_sync_clock && !p.isSet("realtime") ? session::ClockMode::Lockstep
                                                                      : session::ClockMode::WallClock;
}

}  // namespace ulel::app
