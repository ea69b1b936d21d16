// The session screen never waits for the end of a session: the SessionController finishes it on a worker
// (the engine's join, the brake handshake and deactivate(), the storage drain), and the GUI's event loop keeps
// answering meanwhile. Measured with a 10 ms QTimer on the GUI thread: the longest gap between two of its ticks
// stays under 100 ms, through a 10 s storage stall (another connection holds the database's write lock) and
// through a deactivate of the station's robot whose drives stop answering for 2 s. Meanwhile the page shows what
// it waits for, and the emergency stop stays live until the drives are disabled.
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTest>

#include "session/session_controller.hpp"
#include "session_robot_fixture.hpp"
#include "ulel/database/database.hpp"

namespace ulel::app::testing {
namespace {

using session::DriveState;
using Stage = SessionController::Stage;

class SessionFinishTest : public SessionRobotFixture {
 protected:
  QString message() const { return find<QLabel>(QStringLiteral("sessionMessage"))->text(); }
};

TEST_F(SessionFinishTest, AFinishDuringATenSecondStorageStallKeepsTheEventLoopAnswering) {
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("short")));
  ASSERT_NO_FATAL_FAILURE(startSession());
  database::DatabaseOptions o;
  o.busy_timeout = std::chrono::milliseconds(5000);
  o.mark_running_sessions_interrupted = false;
  database::Database locker(station_->database().path(), o);
  TickGapMeter meter;
  QObject context;  // the slots below go with the test
  bool locked = false, released = false, saving_shown = false;
  // The session has ended and the worker starts its finish: from now on the database refuses writes for 10 s.
  QObject::connect(&page_->controller(), &SessionController::phase, &context, [&](Stage stage) {
    if (stage != Stage::StoppingRobot || locked) return;
    locker.execute("BEGIN IMMEDIATE");
    locked = true;
    meter.start();
    QTimer::singleShot(10000, &context, [&] {
      saving_shown = page_->finishing() && message() == QStringLiteral("Saving the session…") &&
                     find<QProgressBar>(QStringLiteral("sessionBusy"))->isVisible();
      locker.execute("ROLLBACK");
      released = true;
    });
  });
  ASSERT_TRUE(waitForOutcome(120000)) << message().toStdString();
  meter.stop();
  ASSERT_TRUE(locked);
  EXPECT_TRUE(released);  // the end was stored once the lock went, not before
  EXPECT_TRUE(saving_shown) << message().toStdString();
  EXPECT_GE(meter.ticks(), 100);
  EXPECT_LT(meter.maxGap_ms(), 100) << "the GUI thread did not answer for " << meter.maxGap_ms() << " ms";
  EXPECT_EQ(page_->outcome()->summary.status, session::SessionStatus::Completed);
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions WHERE status = 'completed'"), 1);
  EXPECT_EQ(station_->activeSession(), nullptr);
  EXPECT_TRUE(button("sessionStart")->isEnabled());
}

TEST_F(SessionFinishTest, ARobotThatTakesTwoSecondsToStopKeepsTheEventLoopAnsweringAndTheEmergencyStopLive) {
  ASSERT_NO_FATAL_FAILURE(makeDrives());
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("short")));
  ASSERT_NO_FATAL_FAILURE(chooseRobot(1));
  ASSERT_NO_FATAL_FAILURE(startSession());
  TickGapMeter meter;
  QObject context;
  bool stalled = false, estop_live = false, stopping_shown = false;
  // The session has ended; the worker engages the brakes and deactivates the drives, which answer nothing for 2 s.
  QObject::connect(&page_->controller(), &SessionController::phase, &context, [&](Stage stage) {
    if (stage != Stage::StoppingRobot || stalled) return;
    drives_->setRxTxStalled(true);
    stalled = true;
    meter.start();
    QTimer::singleShot(1000, &context, [&] {
      stopping_shown = page_->controller().stage() == Stage::StoppingRobot &&
                       message() == QStringLiteral("Stopping the robot…") &&
                       find<QProgressBar>(QStringLiteral("sessionBusy"))->isVisible();
      estop_live = button("sessionEmergencyStop")->isEnabled();
    });
    QTimer::singleShot(2000, &context, [&] { drives_->setRxTxStalled(false); });
  });
  ASSERT_TRUE(waitForOutcome(120000)) << message().toStdString();
  meter.stop();
  ASSERT_TRUE(stalled);
  EXPECT_TRUE(stopping_shown) << message().toStdString();
  EXPECT_TRUE(estop_live);
  EXPECT_FALSE(button("sessionEmergencyStop")->isEnabled());  // the drives are disabled now
  EXPECT_GE(meter.ticks(), 100);
  EXPECT_LT(meter.maxGap_ms(), 100) << "the GUI thread did not answer for " << meter.maxGap_ms() << " ms";
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions WHERE status = 'running'"), 0);
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions WHERE backend = 'canopen'"), 1);
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_TRUE(drives_->brakeEngaged(j)) << j;
    EXPECT_NE(drives_->cia402State(j), DriveState::OperationEnabled) << j;
  }
}

}  // namespace
}  // namespace ulel::app::testing
