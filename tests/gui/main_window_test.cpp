// The main window's frame: who is logged in, the log-off rule, and the emergency stop that only
// shows while a session runs and reaches the session from the F12 shortcut on any screen.
#include <QLabel>
#include <QPushButton>
#include <QTest>

#include "gui_fixture.hpp"

namespace ulel::app::testing {
namespace {

using MainWindowTest = GuiTest;

TEST_F(MainWindowTest, ShowsNobodyUntilLoggedInAndTheActorAfterwards) {
  auto* who = find<QLabel>(QStringLiteral("therapistName"));
  ASSERT_NE(who, nullptr);
  EXPECT_FALSE(station_->actor().has_value());
  EXPECT_TRUE(who->text().contains(QStringLiteral("Nobody")));
  station_->logIn(Actor::setupMode());
  EXPECT_TRUE(who->text().contains(QStringLiteral("Setup mode")));
  auto* log_off = find<QPushButton>(QStringLiteral("logOffButton"));
  ASSERT_NE(log_off, nullptr);
  EXPECT_TRUE(log_off->isVisible());
  QTest::mouseClick(log_off, Qt::LeftButton);
  EXPECT_FALSE(station_->actor().has_value());
}

TEST_F(MainWindowTest, EmergencyStopIsHiddenWithoutASession) {
  auto* estop = find<QPushButton>(QStringLiteral("emergencyStopButton"));
  ASSERT_NE(estop, nullptr);
  EXPECT_FALSE(estop->isVisible());
  EXPECT_FALSE(station_->emergencyStop());  // nothing to stop
}

}  // namespace
}  // namespace ulel::app::testing
