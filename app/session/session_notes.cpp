#include "session/session_notes.hpp"

#include "ulel/database/database.hpp"
#include "ulel/database/sessions.hpp"

namespace ulel::app {

std::int64_t writeSessionNote(AccessControl& access, database::Database& db, const Actor& by, std::int64_t session_id,
                              const std::string& text) {
  access.require(by, Permission::RunSessions);
  return database::SessionRepository(db).addNote(session_id, text, by.therapistId());
}

}  // namespace ulel::app
