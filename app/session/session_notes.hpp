#pragma once
// The therapist's note on a session, for every front end (the session screen's outcome, `ulel
// session note`): anyone who may run sessions writes it once the session has ended; writing
// again adds a new version (the older ones are kept, database::SessionRepository::addNote),
// audited 'session.note'. The review and the PDF report show the newest version.
#include <cstdint>
#include <string>

#include "access/access_control.hpp"

namespace ulel::database {
class Database;
}

namespace ulel::app {

/// Returns the note's id. Throws AccessDenied (Permission::RunSessions), database::NotFoundError
/// (no such session), database::ValidationError (session.note.invalid, session.note.running).
/// `access` checks the actor (the front end's AccessControl on the same database).
std::int64_t writeSessionNote(AccessControl& access, database::Database& db, const Actor& by, std::int64_t session_id,
                              const std::string& text);

}  // namespace ulel::app
