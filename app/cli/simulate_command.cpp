#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
namespace ulel::app {
int runSimulateCommand(const QStringList&) { throw UsageError("not available yet"); }
}  // namespace ulel::app
