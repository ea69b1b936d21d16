// The Run-session screen driven through its real widgets in lockstep: a session to completion,
// and sessions ended by the header's emergency stop and by F12 mid-exercise; the database
// afterwards (status, therapist, events, audit rows).
#include <QApplication>
#include <QLabel>
#include <QLineSeries>
#include <QTableWidget>
#include <QTest>
#include <cmath>

#include "gui/session/live_plot.hpp"
#include "session_gui_helpers.hpp"

namespace ulel::app::testing {
namespace {

using session::Phase;
using session::SessionStatus;
using SessionRunTest = SessionGuiTest;

bool hasEStopEvent(const std::vector<database::StoredEvent>& events) {
  return std::any_of(events.begin(), events.end(), [](const database::StoredEvent& e) {
    return e.code == "command.accepted" && e.command == "emergency-stop";
  });
}

TEST_F(SessionRunTest, RunsALockstepSessionToCompletionAndStoresIt) {
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("short")));
  EXPECT_TRUE(page_->preCheck().ready());
  EXPECT_TRUE(page_->preCheck().duration_s.has_value());
  EXPECT_FALSE(window_->emergencyStopButton()->isVisible());
  ASSERT_NO_FATAL_FAILURE(startSession());
  // From its construction the station knows the session: the header's e-stop shows.
  EXPECT_EQ(station_->activeSession(), page_->service());
  EXPECT_TRUE(window_->emergencyStopButton()->isVisible());
  EXPECT_FALSE(button("logOffButton")->isEnabled());
  EXPECT_EQ(QApplication::activeModalWidget(), nullptr);
  ASSERT_TRUE(waitForOutcome());
  EXPECT_EQ(QApplication::activeModalWidget(), nullptr);

  // The page let go of the session: no e-stop, log off allowed again.
  EXPECT_EQ(station_->activeSession(), nullptr);
  EXPECT_FALSE(window_->emergencyStopButton()->isVisible());
  const SessionOutcome& o = *page_->outcome();
  EXPECT_EQ(o.summary.status, SessionStatus::Completed);
  EXPECT_TRUE(find<QLabel>(QStringLiteral("sessionOutcome"))->text().contains(QStringLiteral("Completed")));

  // The database: one completed session, by the logged-in therapist, with its audit trail.
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 1);
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions WHERE status = 'completed' AND therapist_id = " +
                  std::to_string(therapist_id_) + " AND patient_id = " + std::to_string(patient_id_)),
            1);
  const auto actions = auditActions(o.session_id);
  EXPECT_TRUE(contains(actions, database::audit_action::kSessionStart));
  EXPECT_TRUE(contains(actions, database::audit_action::kSessionCompleted));
  EXPECT_FALSE(contains(actions, database::audit_action::kSessionEmergencyStop));

  // The outcome table: each joint's RTE and MCV as stored.
  auto* table = find<QTableWidget>(QStringLiteral("outcomeTable"));
  ASSERT_NE(table, nullptr);
  ASSERT_TRUE(o.record.joints[1].rte_percent.has_value());
  ASSERT_TRUE(o.record.joints[1].mcv_Nm.has_value());
  for (int j = 0; j < kJoints; ++j) {
    const auto& r = o.record.joints[static_cast<std::size_t>(j)];
    EXPECT_EQ(table->item(j, 0)->text(),
              r.rte_percent ? QLocale().toString(*r.rte_percent, 'f', 2) : QStringLiteral("—"));
    EXPECT_EQ(table->item(j, 1)->text(), r.mcv_Nm ? QLocale().toString(*r.mcv_Nm, 'f', 2) : QStringLiteral("—"));
  }

  // The plots hold the end of the session: the elbow follows its reference (degrees).
  LivePlot* plot = page_->plot();
  EXPECT_GT(plot->samplesShown(), 500u);  // ~14 s at 100 Hz, less what the lockstep tap dropped
  const auto q = plot->points(1, LivePlot::Measured);
  const auto qd = plot->points(1, LivePlot::Reference);
  ASSERT_GT(q.size(), 100);
  ASSERT_EQ(q.size(), qd.size());
  double worst_deg = 0.0, lowest = 1e9, highest = -1e9;
  for (qsizetype i = 0; i < q.size(); ++i) {
    EXPECT_DOUBLE_EQ(q[i].x(), qd[i].x());
    worst_deg = std::max(worst_deg, std::abs(q[i].y() - qd[i].y()));
    lowest = std::min(lowest, qd[i].y());
    highest = std::max(highest, qd[i].y());
  }
  EXPECT_LT(worst_deg, 3.0);
  // Degrees, not radians: the last 10 s span the exercise's 30..80° (and the ramp-out to 30°).
  EXPECT_GT(highest, 60.0);
  EXPECT_LT(lowest, 35.0);
  EXPECT_LE(q.last().x() - q.first().x(), LivePlot::kWindow_s + 1e-9);
}

TEST_F(SessionRunTest, HeaderEmergencyStopMidExerciseStoresAStoppedSessionWithTheEvent) {
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("long")));
  ASSERT_NO_FATAL_FAILURE(startSession());
  ASSERT_TRUE(waitForPhase(Phase::Exercise));
  QPushButton* estop = window_->emergencyStopButton();
  ASSERT_TRUE(estop->isVisible());
  QTest::mouseClick(estop, Qt::LeftButton);
  ASSERT_TRUE(waitForOutcome());
  const SessionOutcome& o = *page_->outcome();
  EXPECT_EQ(o.summary.status, SessionStatus::Stopped);
  EXPECT_LT(o.summary.duration_s, 100.0);  // long before the ~170 s the protocol lasts
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions WHERE status = 'stopped' AND therapist_id = " +
                  std::to_string(therapist_id_)),
            1);
  EXPECT_TRUE(hasEStopEvent(database::SessionRepository(station_->database()).events(o.session_id)));
  EXPECT_TRUE(contains(auditActions(o.session_id), database::audit_action::kSessionEmergencyStop));
  EXPECT_TRUE(contains(auditActions(o.session_id), database::audit_action::kSessionStopped));
  const QString shown = find<QLabel>(QStringLiteral("sessionOutcome"))->text();
  EXPECT_TRUE(shown.contains(QStringLiteral("Stopped"))) << shown.toStdString();
  EXPECT_TRUE(shown.contains(QStringLiteral("emergency stop"))) << shown.toStdString();
  EXPECT_EQ(station_->activeSession(), nullptr);
}

TEST_F(SessionRunTest, F12StopsTheSessionFromTheKeyboard) {
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("long")));
  ASSERT_NO_FATAL_FAILURE(startSession());
  ASSERT_TRUE(waitForPhase(Phase::Exercise));
  window_->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
  QTest::keyClick(window_.get(), Qt::Key_F12);
  ASSERT_TRUE(waitForOutcome());
  const SessionOutcome& o = *page_->outcome();
  EXPECT_EQ(o.summary.status, SessionStatus::Stopped);
  EXPECT_TRUE(hasEStopEvent(o.events));
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions WHERE status = 'stopped'"), 1);
}

TEST_F(SessionRunTest, ThePagesOwnEmergencyStopStopsTheSession) {
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("long")));
  ASSERT_NO_FATAL_FAILURE(startSession());
  ASSERT_TRUE(waitForPhase(Phase::Exercise));
  auto* estop = button("sessionEmergencyStop");
  ASSERT_TRUE(estop->isEnabled());
  EXPECT_GE(estop->height(), 48);
  QTest::mouseClick(estop, Qt::LeftButton);
  ASSERT_TRUE(waitForOutcome());
  EXPECT_EQ(page_->outcome()->summary.status, SessionStatus::Stopped);
  EXPECT_TRUE(hasEStopEvent(page_->outcome()->events));
  EXPECT_FALSE(estop->isEnabled());  // nothing left to stop
}

}  // namespace
}  // namespace ulel::app::testing
