#pragma once
// Which operator command applies in which session phase, and why a command that does
// not apply is refused. One pure rule table, used twice: SessionEngine::request()
// checks a command against phase() before posting it (so a front end can show the
// reason at once), and the RT thread checks it again when it handles the command
// (the phase may have changed in between) and emits an EventKind::Command event with
// EventCode::CommandRefused and the refusal when it refuses.
//
// The rules follow the state machine in session_engine.hpp:
//   Start          only in Idle.
//   Pause          in RampIn, Exercise and RampOut (the phases that follow the reference).
//   Resume         only in Paused.
//   Stop           in Idle, PreChecks, RampIn, Exercise, RampOut and Paused.
//   EmergencyStop  in every phase until the session is over (Completed or Stopped). In
//                  Faulted it is accepted: a controlled stop may still be holding the arm
//                  with the motors; the engine then engages the brakes at once.
#include <cstdint>

#include "ulel/session/command_mailbox.hpp"
#include "ulel/session/telemetry.hpp"

namespace ulel::session {

/// Why a command was not applied. None: it applies (request(): it was queued).
enum class CommandRefusal : std::uint8_t {
  None,
  NotStarted,       ///< pause/resume before Start
  AlreadyStarted,   ///< Start once the session has started
  NotPaused,        ///< Resume while the session is not paused
  AlreadyPaused,    ///< Pause while paused
  NotActive,        ///< Pause during the pre-checks (the arm is not moving yet)
  AlreadyStopping,  ///< Pause, Resume or Stop while stopping to the rest pose
  SessionEnded,     ///< anything once the session is over (Completed, Stopped, Faulted)
  MailboxFull,      ///< request(): the command queue was full; try again
};

/// The rule table above. Pure, RT-safe.
[[nodiscard]] CommandRefusal commandRefusal(SessionCommand c, Phase p) noexcept;
/// Stable key, e.g. "command.not_paused" ("" for None). Front ends translate by key.
[[nodiscard]] const char* toString(CommandRefusal r) noexcept;
/// English sentence for logs and the English front end.
[[nodiscard]] const char* describe(CommandRefusal r) noexcept;

}  // namespace ulel::session
