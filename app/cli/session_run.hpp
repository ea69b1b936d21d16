#pragma once
// Running one session from the command line (`ulel session run`, `ulel demo`): the
// SessionService does the work; this starts it, turns SIGINT/SIGTERM into the
// service's controlled stop, and prints the stored results.
#include "access/access_control.hpp"
#include "session/session_request.hpp"

namespace ulel::database {
class Database;
}

namespace ulel::app {

/// Runs `request` as `actor` on db and prints the results (text, or JSON with json). Returns the
/// exit code: 0 Completed, 3 otherwise. Throws what SessionService throws (nothing is stored then).
int runSessionAndReport(database::Database& db, const Actor& actor, const SessionRequest& request, bool json);

}  // namespace ulel::app
