#include "session/session_recording.hpp"

#include <chrono>

#include "cli/cli_support.hpp"
#include "ulel/database/error.hpp"

namespace ulel::app {

SessionRecording::SessionRecording(database::Database& db, const database::NewSession& session,
                                   const std::string& device, const std::string& holder_description) {
  if (db.path().empty() || db.path() == ":memory:")
    throw UsageError("a recorded session needs a database file (the recorder opens a connection of its own)");
  try {
    device_lock_ = database::DeviceLock::acquire(db.path(), session.backend, device, holder_description);
  } catch (const database::DatabaseError& e) {
    throw UsageError(e);  // busy robot, or no write access beside the database: nothing was written
  }
  lease_ = database::SessionRepository(db).createOwned(session);
  device_lock_.describe(holder_description + ", session " + std::to_string(lease_.sessionId()));
  database::DatabaseOptions options;
  options.busy_timeout = std::chrono::milliseconds(100);  // retried by the recorder, with backoff
  options.mark_running_sessions_interrupted = false;      // the command's connection did that
  options.create_if_missing = false;
  recorder_db_ = std::make_unique<database::Database>(db.path(), options);
  sink_ = std::make_unique<database::SqliteSessionSink>(*recorder_db_, lease_.sessionId());
}

}  // namespace ulel::app
