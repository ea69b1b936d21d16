#pragma once
// The session screen's pre-check panel: what must hold before a session may start, checked with
// the service's own rules and without storing anything.
//   access    the actor may run sessions (AccessControl: RunSessions);
//   range     the protocol fits the device and the patient's prescribed range, the subject and
//             the simulated spasms are valid (buildSimulatedSession(), the service's step 2);
//   duration  the planned session (ramp-in, exercise, ramp-out), from that same plan;
//   backend   the simulated arm is built and the station's robot is free (its device lock); for the
//             real robot (CanRobotBackend): the bus is free (its device lock), and the robot check
//             (robot_precheck.hpp, on a worker thread) passes, with one row per drive (drives);
//   database  the file is writable and PRAGMA quick_check finds nothing. quick_check reads the
//             whole file: databaseProblem() runs on a worker thread with its own read-only
//             connection (the page uses QtConcurrent), never on the GUI thread.
// Starting then constructs the SessionService, which checks all of it again (a race with another
// station is refused there) before the session row exists.
#include <QString>
#include <optional>
#include <string>
#include <vector>

#include <exception>

#include "access/access_control.hpp"
#include "session/session_choices.hpp"
#include "session/session_request.hpp"
#include "session/session_request_error.hpp"

namespace ulel::database {
class Database;
}

namespace ulel::app {

struct PreCheckItem {
  enum class Status { Pending, Passed, Failed };
  Status status = Status::Pending;
  QString text;
  [[nodiscard]] bool passed() const noexcept { return status == Status::Passed; }
};

/// A row of its own in the list (a drive of the real robot): its name and its check.
struct PreCheckRow {
  QString name;
  PreCheckItem item;
};

struct PreCheck {
  PreCheckItem access, range, duration, backend, database;
  /// The real robot's drives (robot_precheck.hpp), after the backend row; empty for the simulated arm.
  /// The page adds the "Referencing" row after them (robot_precheck.hpp referenceItem).
  std::vector<PreCheckRow> drives;
  std::optional<double> duration_s;  ///< planned session length (s), when the range check passed
  /// The request's field a failed row's refusal names (SessionRequestError::field()); None otherwise.
  SessionField field = SessionField::None;
  [[nodiscard]] bool ready() const noexcept {
    for (const auto& d : drives)
      if (!d.item.passed()) return false;
    return access.passed() && range.passed() && duration.passed() && backend.passed() && database.passed();
  }
};

/// Every check but the database's (left Pending) and, for the real robot, the robot check's (the
/// backend row then says whether the bus is free; the page adds the robot check's rows). Reads the
/// patient and the protocol; writes nothing.
[[nodiscard]] PreCheck checkSessionRequest(database::Database& db, const std::optional<Actor>& actor,
                                           const SessionRequest& request);
/// What a session-layer exception says to the user: SessionRequestError, AccessError, SessionBackendError
/// and coded errors in the user's language, anything else its what(). *field: the request's field it names
/// (SessionField::None otherwise). The database check: databaseProblem() (session/session_choices.hpp).
[[nodiscard]] QString sessionErrorText(const std::exception_ptr& error, SessionField* field = nullptr);
/// The text of the database row for databaseProblem()'s answer.
[[nodiscard]] PreCheckItem databaseItem(const std::optional<std::string>& problem);

}  // namespace ulel::app
