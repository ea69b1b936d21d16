// Alarms on the session screen: an injected spasm of the simulated arm appears in the list with
// its text and icon, counts as waiting, and is acknowledged with the button; the model's
// priorities (safety trip before spasm before storage before timing).
#include <QLabel>
#include <QListView>
#include <QTest>

#include "gui/session/session_alarms.hpp"
#include "session_gui_helpers.hpp"

namespace ulel::app::testing {
namespace {

using SessionAlarmsTest = SessionGuiTest;

session::SessionEvent event(double t, session::EventKind kind, session::EventCode code) {
  session::SessionEvent e;
  e.t_s = t;
  e.kind = kind;
  e.code = code;
  e.joint = 1;
  return e;
}

TEST(SessionAlarmModel, SortsByPriorityThenTimeAndCountsWhatWaits) {
  SessionAlarmModel m;
  using session::EventCode;
  using session::EventKind;
  EXPECT_FALSE(m.add(event(1.0, EventKind::Transition, EventCode::Transition)));  // not an alarm
  EXPECT_FALSE(m.add(event(1.0, EventKind::Info, EventCode::SpasmCalm)));
  EXPECT_TRUE(m.add(event(2.0, EventKind::Alarm, EventCode::StorageRetry)));
  EXPECT_TRUE(m.add(event(3.0, EventKind::SafetyTrip, EventCode::SpasmTrip)));
  EXPECT_TRUE(m.add(event(4.0, EventKind::SafetyTrip, EventCode::JointLimit)));
  m.addTiming(0.5, QStringLiteral("late"));
  ASSERT_EQ(m.rowCount(), 4);
  auto priority = [&](int row) { return m.data(m.index(row), SessionAlarmModel::PriorityRole).toInt(); };
  EXPECT_EQ(priority(0), static_cast<int>(AlarmPriority::SafetyTrip));
  EXPECT_EQ(priority(1), static_cast<int>(AlarmPriority::Spasm));
  EXPECT_EQ(priority(2), static_cast<int>(AlarmPriority::StorageFault));
  EXPECT_EQ(priority(3), static_cast<int>(AlarmPriority::Timing));
  EXPECT_EQ(m.unacknowledgedCount(), 4);
  EXPECT_TRUE(m.acknowledge(1));
  EXPECT_FALSE(m.acknowledge(1));  // once
  EXPECT_FALSE(m.acknowledge(9));
  EXPECT_EQ(m.unacknowledgedCount(), 3);
  EXPECT_TRUE(m.data(m.index(1), Qt::DisplayRole).toString().contains(QStringLiteral("acknowledged")));
  for (int r = 0; r < m.rowCount(); ++r) EXPECT_FALSE(m.data(m.index(r), Qt::DecorationRole).value<QIcon>().isNull());
  EXPECT_EQ(m.acknowledgeAll(), 3);
  EXPECT_EQ(m.unacknowledgedCount(), 0);
}

TEST_F(SessionAlarmsTest, AnInjectedSpasmRaisesAnAlarmThatIsAcknowledged) {
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("short")));
  auto* spasms = find<QLineEdit>(QStringLiteral("sessionSpasms"));
  ASSERT_NE(spasms, nullptr);
  QTest::keyClicks(spasms, QStringLiteral("nonsense"));
  EXPECT_FALSE(page_->preCheck().range.passed());  // a bad spasm spec is refused before anything runs
  EXPECT_FALSE(button("sessionStart")->isEnabled());
  spasms->clear();
  // Mid-exercise (the ramp-in ends after about 2 s), 6 N·m on the elbow for 1 s.
  QTest::keyClicks(spasms, QStringLiteral("6:elbow:6:1"));
  EXPECT_TRUE(page_->preCheck().range.passed()) << page_->preCheck().range.text.toStdString();
  ASSERT_NO_FATAL_FAILURE(startSession());
  ASSERT_TRUE(waitForOutcome());
  SessionAlarmModel* alarms = page_->alarms();
  ASSERT_GE(alarms->count(AlarmPriority::Spasm), 1);
  int row = -1;
  for (int r = 0; r < alarms->rowCount() && row < 0; ++r)
    if (alarms->data(alarms->index(r), SessionAlarmModel::PriorityRole).toInt() ==
        static_cast<int>(AlarmPriority::Spasm))
      row = r;
  ASSERT_GE(row, 0);
  const QString text = alarms->data(alarms->index(row), Qt::DisplayRole).toString();
  EXPECT_TRUE(text.contains(QStringLiteral("Spasm on the elbow"))) << text.toStdString();
  const int waiting = alarms->unacknowledgedCount();
  ASSERT_GE(waiting, 1);
  auto* count_label = find<QLabel>(QStringLiteral("alarmCount"));
  EXPECT_TRUE(count_label->text().contains(QString::number(waiting))) << count_label->text().toStdString();

  // Acknowledge the chosen one, then the rest.
  auto* list = find<QListView>(QStringLiteral("alarmList"));
  list->setCurrentIndex(alarms->index(row));
  QTest::mouseClick(button("acknowledgeAlarm"), Qt::LeftButton);
  EXPECT_TRUE(alarms->data(alarms->index(row), SessionAlarmModel::AcknowledgedRole).toBool());
  EXPECT_EQ(alarms->unacknowledgedCount(), waiting - 1);
  QTest::mouseClick(button("acknowledgeAllAlarms"), Qt::LeftButton);
  EXPECT_EQ(alarms->unacknowledgedCount(), 0);
  EXPECT_TRUE(count_label->text().contains(QStringLiteral("No alarm")));
  EXPECT_FALSE(button("acknowledgeAlarm")->isEnabled());

  // The spasm is stored with the session too.
  const auto events = database::SessionRepository(station_->database()).events(page_->outcome()->session_id);
  EXPECT_TRUE(std::any_of(events.begin(), events.end(), [](const auto& e) { return e.code == "spasm.trip"; }));
}

}  // namespace
}  // namespace ulel::app::testing
