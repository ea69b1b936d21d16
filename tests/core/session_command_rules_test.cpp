// The command rule table against the state machine documented in session_engine.hpp:
// every (command, phase) pair, written out independently of the implementation.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <set>
#include <string>

#include "ulel/session/command_rules.hpp"

namespace ulel::session {
namespace {

using R = CommandRefusal;
constexpr std::array<Phase, 10> kPhases = {Phase::Idle,    Phase::PreChecks, Phase::RampIn,    Phase::Exercise,
                                           Phase::Paused,  Phase::RampOut,   Phase::Completed, Phase::Stopping,
                                           Phase::Stopped, Phase::Faulted};
constexpr std::array<SessionCommand, 5> kCommands = {SessionCommand::Start, SessionCommand::Pause,
                                                     SessionCommand::Resume, SessionCommand::Stop,
                                                     SessionCommand::EmergencyStop};

// Rows: commands in kCommands order; columns: phases in kPhases order.
//                           Idle   PreChecks  RampIn  Exercise  Paused  RampOut  Completed  Stopping  Stopped  Faulted
constexpr R kExpected[5][10] = {
    /* Start  */ {R::None, R::AlreadyStarted, R::AlreadyStarted, R::AlreadyStarted, R::AlreadyStarted,
                  R::AlreadyStarted, R::SessionEnded, R::AlreadyStarted, R::SessionEnded, R::SessionEnded},
    /* Pause  */
    {R::NotStarted, R::NotActive, R::None, R::None, R::AlreadyPaused, R::None, R::SessionEnded, R::AlreadyStopping,
     R::SessionEnded, R::SessionEnded},
    /* Resume */
    {R::NotStarted, R::NotPaused, R::NotPaused, R::NotPaused, R::None, R::NotPaused, R::SessionEnded,
     R::AlreadyStopping, R::SessionEnded, R::SessionEnded},
    /* Stop   */
    {R::None, R::None, R::None, R::None, R::None, R::None, R::SessionEnded, R::AlreadyStopping, R::SessionEnded,
     R::SessionEnded},
    /* EStop  */
    {R::None, R::None, R::None, R::None, R::None, R::None, R::SessionEnded, R::None, R::SessionEnded, R::None},
};

TEST(SessionCommandRules, EveryCommandInEveryPhaseFollowsTheDocumentedStateMachine) {
  for (std::size_t c = 0; c < kCommands.size(); ++c) {
    for (std::size_t p = 0; p < kPhases.size(); ++p) {
      EXPECT_EQ(commandRefusal(kCommands[c], kPhases[p]), kExpected[c][p])
          << toString(kCommands[c]) << " in " << toString(kPhases[p]);
    }
  }
}

TEST(SessionCommandRules, TheEmergencyStopIsRefusedOnlyOnceTheSessionIsOver) {
  for (Phase p : kPhases) {
    const bool over = p == Phase::Completed || p == Phase::Stopped;
    EXPECT_EQ(commandRefusal(SessionCommand::EmergencyStop, p) != R::None, over) << toString(p);
  }
}

TEST(SessionCommandRules, EveryRefusalHasAStableDistinctKeyAndASentence) {
  std::set<std::string> keys;
  for (R r : {R::NotStarted, R::AlreadyStarted, R::NotPaused, R::AlreadyPaused, R::NotActive, R::AlreadyStopping,
              R::SessionEnded, R::MailboxFull}) {
    const std::string key = toString(r);
    EXPECT_EQ(key.rfind("command.", 0), 0u) << key;
    EXPECT_TRUE(keys.insert(key).second) << key;
    EXPECT_GT(std::strlen(describe(r)), 10u) << key;
  }
  EXPECT_STREQ(toString(R::NotPaused), "command.not_paused");
  EXPECT_STREQ(toString(R::None), "");
}

}  // namespace
}  // namespace ulel::session
