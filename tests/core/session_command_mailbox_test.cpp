#include "ulel/session/command_mailbox.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace ulel::session {
namespace {

TEST(SessionCommandMailbox, DeliversInOrder) {
  CommandMailbox box;
  SessionCommand c{};
  EXPECT_FALSE(box.poll(c));
  EXPECT_TRUE(box.post(SessionCommand::Start));
  EXPECT_TRUE(box.post(SessionCommand::Pause));
  EXPECT_TRUE(box.post(SessionCommand::Resume));
  ASSERT_TRUE(box.poll(c));
  EXPECT_EQ(c, SessionCommand::Start);
  ASSERT_TRUE(box.poll(c));
  EXPECT_EQ(c, SessionCommand::Pause);
  ASSERT_TRUE(box.poll(c));
  EXPECT_EQ(c, SessionCommand::Resume);
  EXPECT_FALSE(box.poll(c));
}

TEST(SessionCommandMailbox, EmergencyStopJumpsTheQueueAndIsDeliveredOnce) {
  CommandMailbox box;
  box.post(SessionCommand::Pause);
  box.post(SessionCommand::EmergencyStop);
  box.post(SessionCommand::Resume);
  SessionCommand c{};
  ASSERT_TRUE(box.poll(c));
  EXPECT_EQ(c, SessionCommand::EmergencyStop);
  ASSERT_TRUE(box.poll(c));
  EXPECT_EQ(c, SessionCommand::Pause);
  ASSERT_TRUE(box.poll(c));
  EXPECT_EQ(c, SessionCommand::Resume);  // the queued e-stop copy is skipped
  EXPECT_FALSE(box.poll(c));
}

TEST(SessionCommandMailbox, EmergencyStopSurvivesAFullRing) {
  CommandMailbox box;
  int accepted = 0;
  for (int i = 0; i < 100; ++i) accepted += box.post(SessionCommand::Pause) ? 1 : 0;
  EXPECT_LT(accepted, 100);
  EXPECT_FALSE(box.post(SessionCommand::EmergencyStop));  // ring full ...
  SessionCommand c{};
  ASSERT_TRUE(box.poll(c));
  EXPECT_EQ(c, SessionCommand::EmergencyStop);  // ... but the flag delivers it first
}

TEST(SessionCommandMailbox, CrossThreadDelivery) {
  CommandMailbox box;
  std::thread gui([&] {
    for (int i = 0; i < 300; ++i) {
      while (!box.post(i % 2 == 0 ? SessionCommand::Pause : SessionCommand::Resume)) std::this_thread::yield();
    }
  });
  int got = 0;
  SessionCommand c{};
  bool alternating = true;
  while (got < 300) {
    if (box.poll(c)) {
      alternating = alternating && c == (got % 2 == 0 ? SessionCommand::Pause : SessionCommand::Resume);
      ++got;
    }
  }
  gui.join();
  EXPECT_TRUE(alternating);
}

}  // namespace
}  // namespace ulel::session
