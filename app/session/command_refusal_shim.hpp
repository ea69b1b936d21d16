#pragma once
// TEMPORARY stand-in for core's ulel/session/command_rules.hpp (branch h11-engine), so the
// service can return CommandRefusal results before that commit is merged. Replaced by
// SessionEngine::request() and the core header once it lands; it implements no rule table:
// a posted command is None, a full mailbox MailboxFull, and the engine decides the rest.
#include <cstdint>

#include "ulel/session/session_engine.hpp"

namespace ulel::session {

enum class CommandRefusal : std::uint8_t {
  None,
  NotStarted,
  AlreadyStarted,
  NotPaused,
  AlreadyPaused,
  NotActive,
  AlreadyStopping,
  SessionEnded,
  MailboxFull
};

[[nodiscard]] inline const char* toString(CommandRefusal r) noexcept {
  switch (r) {
    case CommandRefusal::None:
      return "none";
    case CommandRefusal::NotStarted:
      return "not-started";
    case CommandRefusal::AlreadyStarted:
      return "already-started";
    case CommandRefusal::NotPaused:
      return "not-paused";
    case CommandRefusal::AlreadyPaused:
      return "already-paused";
    case CommandRefusal::NotActive:
      return "not-active";
    case CommandRefusal::AlreadyStopping:
      return "already-stopping";
    case CommandRefusal::SessionEnded:
      return "session-ended";
    case CommandRefusal::MailboxFull:
      return "mailbox-full";
  }
  return "unknown";
}

[[nodiscard]] inline const char* describe(CommandRefusal r) noexcept {
  switch (r) {
    case CommandRefusal::None:
      return "accepted";
    case CommandRefusal::NotStarted:
      return "the session has not started";
    case CommandRefusal::SessionEnded:
      return "the session has ended";
    case CommandRefusal::MailboxFull:
      return "too many commands at once; try again";
    default:
      return toString(r);
  }
}

/// The adapter: post() and its one failure.
[[nodiscard]] inline CommandRefusal requestCommand(SessionEngine& engine, SessionCommand command) noexcept {
  return engine.post(command) ? CommandRefusal::None : CommandRefusal::MailboxFull;
}

}  // namespace ulel::session
