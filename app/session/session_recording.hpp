#pragma once
// The storage side of one session run, in the order a station needs it:
//  1. the station's device lock for the backend and device (a second session on
//     the same robot is refused with a SessionRequestError naming the running one),
//     taken with lockDevice() before the backend is activated;
//  2. once the backend is active, the session row, owned by this process through its lease (no other
//     process or connection marks it interrupted while this one lives);
//  3. a connection of the recorder's own (SQLite connections are not shared
//     between threads here), with a short busy timeout: a busy database is
//     the recorder's to retry (recorder.hpp), the telemetry keeps flowing;
//  4. the SqliteSessionSink on that connection.
// Destroyed in reverse order: the lease and the device lock go last, after the
// sink has finished (or, if the process dies, with the process).
#include <cstdint>
#include <memory>
#include <string>

#include "ulel/database/database.hpp"
#include "ulel/database/device_lock.hpp"
#include "ulel/database/session_lease.hpp"
#include "ulel/database/sessions.hpp"
#include "ulel/database/sqlite_session_sink.hpp"

namespace ulel::app {

class SessionRecording {
 public:
  /// The station's lock on the robot `backend`/`device` (e.g. "sim"/"sim", session/backend_kind.hpp); nothing is
  /// written. Throws SessionRequestError for a database without a file (the recorder needs a connection
  /// of its own), if another session drives that robot, or if the database directory does not
  /// allow the lock files.
  [[nodiscard]] static database::DeviceLock lockDevice(const database::Database& db, const std::string& backend,
                                                       const std::string& device, const std::string& holder);

  /// db: the command's connection (creates the row). device_lock: lockDevice()'s, for
  /// session.backend. Throws DatabaseError as SessionRepository::create; the lock is released then.
  /// end_clock: the clock of the session's ended_at (record_clock.hpp; the one of session.started_at).
  SessionRecording(database::Database& db, database::DeviceLock device_lock, const database::NewSession& session,
                   const std::string& holder_description, database::RecordClock end_clock = {});

  [[nodiscard]] std::int64_t id() const noexcept { return lease_.sessionId(); }
  [[nodiscard]] database::SqliteSessionSink& sink() noexcept { return *sink_; }
  /// The recorder thread's connection (use it only from the thread that drains the recorder).
  [[nodiscard]] database::Database& recorderConnection() noexcept { return *recorder_db_; }

 private:
  database::DeviceLock device_lock_;
  database::SessionLease lease_;
  std::unique_ptr<database::Database> recorder_db_;
  std::unique_ptr<database::SqliteSessionSink> sink_;
};

}  // namespace ulel::app
