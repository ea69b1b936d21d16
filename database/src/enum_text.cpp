#include "enum_text.hpp"

#include "ulel/database/error.hpp"

namespace ulel::database::detail {

using session::EventKind;
using session::SessionStatus;

// The stored text is core's name of the status (sessions.status CHECKs the same words).
const char* statusText(SessionStatus s) noexcept { return session::toString(s); }

SessionStatus parseStatus(std::string_view text) {
  for (auto s : {SessionStatus::Running, SessionStatus::Completed, SessionStatus::Stopped, SessionStatus::Faulted,
                 SessionStatus::Interrupted}) {
    if (text == statusText(s)) return s;
  }
  throw DatabaseError("unknown session status '" + std::string(text) + "' in database");
}

// The stored text is core's name of the kind (events.kind CHECKs the same words).
const char* eventKindText(EventKind k) noexcept { return session::toString(k); }

EventKind parseEventKind(std::string_view text) {
  if (const auto k = session::eventKindFromString(text)) return *k;
  throw DatabaseError("unknown event kind '" + std::string(text) + "' in database");
}

}  // namespace ulel::database::detail
