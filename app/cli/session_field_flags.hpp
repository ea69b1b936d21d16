#pragma once
// The command line's names for the parts of a session request: `ulel session run` reports a
// SessionRequestError (session/session_request_error.hpp) with the option that sets its field,
// "--spasticity: the spasticity gain must be positive (N·m·s/rad)".
#include <QString>

#include "cli/cli_support.hpp"
#include "session/session_request_error.hpp"

namespace ulel::app {

/// The `ulel session run` option that sets `field` ("--patient", "--period-ms", …); "" for SessionField::None.
/// The device configuration is --device-config on the CAN backend, --config on the simulated one.
[[nodiscard]] QString sessionFieldFlag(SessionField field, bool can_backend);

/// The error as the command line prints it: "<flag>: <message>" (the message alone without a field), in the
/// user's language; the UsageError main prints with exit code 2.
[[nodiscard]] UsageError sessionUsageError(const SessionRequestError& e, bool can_backend);

}  // namespace ulel::app
