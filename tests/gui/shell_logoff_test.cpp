// Automatic log-off after inactivity: it fires, input restarts it, and it never fires while a
// session runs (a real SessionService in lockstep on a patient and protocol of the scratch
// database), only after the session has ended.
#include <QLineEdit>
#include <QTest>

#include "gui/shell/inactivity_monitor.hpp"
#include "gui_fixture.hpp"
#include "patients/patient_identifier.hpp"
#include "session/session_service.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/protocols_store.hpp"

namespace ulel::app::testing {
namespace {

class ShellLogoffTest : public GuiTest {
 protected:
  InactivityMonitor* monitor() const { return window_->findChild<InactivityMonitor*>(); }
};

TEST_F(ShellLogoffTest, DefaultsToTheSettingsTenMinutes) {
  ASSERT_NE(monitor(), nullptr);
  EXPECT_EQ(station_->settings().auto_logoff_min, 10);
  EXPECT_EQ(monitor()->timeoutMs(), 10 * 60 * 1000);
  EXPECT_FALSE(monitor()->armed());  // nobody logged in
  station_->logIn(Actor::setupMode());
  EXPECT_TRUE(monitor()->armed());
  auto s = station_->settings();
  s.auto_logoff_min = 3;
  station_->setSettings(s);
  EXPECT_EQ(monitor()->timeoutMs(), 3 * 60 * 1000);
  EXPECT_LE(monitor()->remainingMs(), 3 * 60 * 1000);
  EXPECT_GT(monitor()->remainingMs(), 60 * 1000);
}

TEST_F(ShellLogoffTest, LogsOffAfterInactivity) {
  ASSERT_NE(monitor(), nullptr);
  monitor()->setTimeoutMs(100);
  station_->logIn(Actor::setupMode());
  ASSERT_TRUE(station_->actor().has_value());
  ASSERT_TRUE(waitFor([&] { return !station_->actor().has_value(); }, 20000));
  EXPECT_FALSE(monitor()->armed());
  EXPECT_TRUE(find<QWidget>(QStringLiteral("loginScreen"))->isVisible());
}

TEST_F(ShellLogoffTest, InputRestartsTheTimer) {
  ASSERT_NE(monitor(), nullptr);
  station_->logIn(Actor::setupMode());
  QTest::qWait(300);
  const int before = monitor()->remainingMs();
  ASSERT_LT(before, 10 * 60 * 1000 - 250);  // the clock ran
  QTest::keyClick(window_.get(), Qt::Key_Shift);
  EXPECT_GT(monitor()->remainingMs(), before);  // back to the full period
}

TEST_F(ShellLogoffTest, NeverLogsOffWhileASessionRunsOnlyAfterItEnded) {
  ASSERT_NE(monitor(), nullptr);
  database::PatientData p;
  p.identifier = "P-7";
  p.name = "Louise Bernard";
  (void)patientRepository(station_->database()).add(p);
  database::ProtocolStore(station_->database())
      .add("elbow", "Elbow",
           R"({"format": "ulel-protocol", "version": 1, "id": "elbow", "name": "Elbow", "mode": "sequential",
               "joints": {"elbow": {"min_deg": 30, "max_deg": 80, "period_s": 8}}, "repetitions": 20,
               "sets": 1, "rest_between_sets_s": 0, "controller": "aitsmc", "observer": "smo", "rest_pose_deg": [10, 30, 0],
               "ramp_in": {"min_duration_s": 3, "max_speed_degps": 10, "max_accel_degps2": 20},
               "ramp_out": {"min_duration_s": 3, "max_speed_degps": 10, "max_accel_degps2": 20}})");
  station_->logIn(Actor::setupMode());
  SessionRequest request;
  request.patient_identifier = "P-7";
  request.protocol_id = "elbow";
  request.clock = session::ClockMode::Lockstep;
  SessionService session(station_->database(), *station_->actor(), request);
  station_->setActiveSession(&session);
  ASSERT_EQ(session.start(), session::CommandRefusal::None);
  monitor()->setTimeoutMs(50);
  EXPECT_FALSE(monitor()->armed());
  QTest::qWait(500);  // ten periods
  EXPECT_TRUE(station_->actor().has_value());
  EXPECT_NE(station_->activeSession(), nullptr);

  // A lockstep session runs as fast as it can: on an idle machine it may have ended by now.
  const session::CommandRefusal stop = session.stop();
  ASSERT_TRUE(stop == session::CommandRefusal::None || stop == session::CommandRefusal::SessionEnded)
      << session::toString(stop);
  ASSERT_TRUE(session.waitUntilEnded(std::chrono::minutes(2)));
  (void)session.finish();
  station_->setActiveSession(nullptr);
  EXPECT_TRUE(monitor()->armed());
  ASSERT_TRUE(waitFor([&] { return !station_->actor().has_value(); }, 20000));
}

}  // namespace
}  // namespace ulel::app::testing
