#include "session/session_recording.hpp"

#include <chrono>
#include <utility>

#include "session/session_request_error.hpp"
#include "ulel/database/error.hpp"

namespace ulel::app {

database::DeviceLock SessionRecording::lockDevice(const database::Database& db, const std::string& backend,
                                                  const std::string& device, const std::string& holder) {
  if (db.path().empty() || db.path() == ":memory:")
    throw SessionRequestError(
        SessionField::None, "session.database.no_file",
        QT_TRANSLATE_NOOP("ulel::session",
                          "a recorded session needs a database file (the recorder opens a connection of its own)"));
  try {
    return database::DeviceLock::acquire(db.path(), backend, device, holder);
  } catch (const database::DatabaseError& e) {
    throw SessionRequestError(SessionField::None,
                              e);  // busy robot, or no write access beside the database: nothing was written
  }
}

SessionRecording::SessionRecording(database::Database& db, database::DeviceLock device_lock,
                                   const database::NewSession& session, const std::string& holder_description,
                                   database::RecordClock end_clock)
    : device_lock_(std::move(device_lock)) {
  lease_ = database::SessionRepository(db).createOwned(session);
  device_lock_.describe(holder_description + ", session " + std::to_string(lease_.sessionId()));
  database::DatabaseOptions options;
  options.busy_timeout = std::chrono::milliseconds(100);  // retried by the recorder, with backoff
  options.mark_running_sessions_interrupted = false;      // the command's connection did that
  options.create_if_missing = false;
  recorder_db_ = std::make_unique<database::Database>(db.path(), options);
  sink_ = std::make_unique<database::SqliteSessionSink>(*recorder_db_, lease_.sessionId(), 1000, std::move(end_clock));
}

}  // namespace ulel::app
