#pragma once
// The `ulel` subcommands. Each takes its own arguments (argv without the
// program and subcommand names), returns the process exit code, and throws
// UsageError for bad input (main prints it and exits with 2).
#include <QStringList>

namespace ulel::app {

int runModelCommand(const QStringList& args);
int runSimulateCommand(const QStringList& args);
int runExperimentsCommand(const QStringList& args);
int runPatientCommand(const QStringList& args);
int runProtocolCommand(const QStringList& args);
int runSessionCommand(const QStringList& args);
int runReportCommand(const QStringList& args);
int runDemoCommand(const QStringList& args);
int runIdentifyCommand(const QStringList& args);
int runTherapistCommand(const QStringList& args);
int runAuditCommand(const QStringList& args);
int runClinicCommand(const QStringList& args);
int runDrivesCommand(const QStringList& args);
int runHardwareCommand(const QStringList& args);
/// `ulel hardware reference` (args after "reference"): hardware_reference_command.cpp.
int runHardwareReference(const QStringList& args);
int runGuiCommand(const QStringList& args);

}  // namespace ulel::app
