#pragma once
// `ulel session run --backend canopen`: the real robot's options, and the SessionRequest they make.
//
//   --interface IF         the CAN interface (default: the device file's "can.interface", else can0)
//   --device-config FILE   the device configuration with its "can" object (can_device_config_file.hpp);
//                          like --config it needs ManageDeviceConfig
//   --period-ms N          the control period: 1, 2, 5 or 10 ms (default: the file's, else 1)
//   --sync-clock-drives    the drives are `ulel drives simulate --sync-clock`: the session runs in lockstep
//                          with them (tests, training); without it, a CAN session runs at the wall clock
#include <QCommandLineParser>

#include "session/session_request.hpp"

namespace ulel::app {

void addCanBackendOptions(QCommandLineParser& parser);

/// Fills request.backend (CanRobotBackend), request.device and request.clock from the options. Throws
/// UsageError naming the option: a period other than 1, 2, 5, 10 ms, a bad device file, --config
/// together with --device-config, or an option of the simulated arm (--subject, --spasm, ...).
void applyCanBackendOptions(const QCommandLineParser& parser, SessionRequest& request);

}  // namespace ulel::app
