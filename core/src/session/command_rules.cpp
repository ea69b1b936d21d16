#include "ulel/session/command_rules.hpp"

namespace ulel::session {

namespace {

bool over(Phase p) noexcept { return p == Phase::Completed || p == Phase::Stopped || p == Phase::Faulted; }
bool following(Phase p) noexcept { return p == Phase::RampIn || p == Phase::Exercise || p == Phase::RampOut; }

}  // namespace

CommandRefusal commandRefusal(SessionCommand c, Phase p) noexcept {
  if (c == SessionCommand::EmergencyStop) {
    return p == Phase::Completed || p == Phase::Stopped ? CommandRefusal::SessionEnded : CommandRefusal::None;
  }
  if (over(p)) return CommandRefusal::SessionEnded;
  switch (c) {
    case SessionCommand::Start:
      return p == Phase::Idle ? CommandRefusal::None : CommandRefusal::AlreadyStarted;
    case SessionCommand::Pause:
      if (following(p)) return CommandRefusal::None;
      if (p == Phase::Idle) return CommandRefusal::NotStarted;
      if (p == Phase::PreChecks) return CommandRefusal::NotActive;
      if (p == Phase::Paused) return CommandRefusal::AlreadyPaused;
      return CommandRefusal::AlreadyStopping;
    case SessionCommand::Resume:
      if (p == Phase::Paused) return CommandRefusal::None;
      if (p == Phase::Idle) return CommandRefusal::NotStarted;
      if (p == Phase::Stopping) return CommandRefusal::AlreadyStopping;
      return CommandRefusal::NotPaused;
    case SessionCommand::Stop:
      return p == Phase::Stopping ? CommandRefusal::AlreadyStopping : CommandRefusal::None;
    case SessionCommand::EmergencyStop:
      break;
  }
  return CommandRefusal::None;
}

const char* toString(CommandRefusal r) noexcept {
  switch (r) {
    case CommandRefusal::None:
      return "";
    case CommandRefusal::NotStarted:
      return "command.not_started";
    case CommandRefusal::AlreadyStarted:
      return "command.already_started";
    case CommandRefusal::NotPaused:
      return "command.not_paused";
    case CommandRefusal::AlreadyPaused:
      return "command.already_paused";
    case CommandRefusal::NotActive:
      return "command.not_active";
    case CommandRefusal::AlreadyStopping:
      return "command.already_stopping";
    case CommandRefusal::SessionEnded:
      return "command.session_ended";
    case CommandRefusal::MailboxFull:
      return "command.mailbox_full";
  }
  return "command.unknown";
}

const char* describe(CommandRefusal r) noexcept {
  switch (r) {
    case CommandRefusal::None:
      return "";
    case CommandRefusal::NotStarted:
      return "The session has not started yet.";
    case CommandRefusal::AlreadyStarted:
      return "The session has already started.";
    case CommandRefusal::NotPaused:
      return "The session is not paused.";
    case CommandRefusal::AlreadyPaused:
      return "The session is already paused.";
    case CommandRefusal::NotActive:
      return "The arm is not moving yet (pre-checks under way).";
    case CommandRefusal::AlreadyStopping:
      return "The session is already stopping.";
    case CommandRefusal::SessionEnded:
      return "The session has ended.";
    case CommandRefusal::MailboxFull:
      return "Too many commands at once; try again.";
  }
  return "Unknown refusal.";
}

}  // namespace ulel::session
