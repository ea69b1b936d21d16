// The session screen's controls: the pre-check refuses a protocol outside the patient's range
// (Start stays disabled, nothing stored); Pause and Resume follow the engine's rule table, a
// command that does not apply says why; pause and resume reach the engine and its audit trail.
#include <QListWidget>
#include <QTest>

#include "session_gui_helpers.hpp"

namespace ulel::app::testing {
namespace {

using session::Phase;
using SessionControlsTest = SessionGuiTest;

TEST_F(SessionControlsTest, APrescriptionOutsideThePatientsRangeFailsThePreCheckAndStoresNothing) {
  ASSERT_NO_FATAL_FAILURE(choose(narrow_patient_id_, QStringLiteral("short")));  // elbow 40..70°, protocol 30..80°
  EXPECT_FALSE(page_->preCheck().range.passed());
  EXPECT_TRUE(page_->preCheck().range.text.contains(QStringLiteral("elbow")))
      << page_->preCheck().range.text.toStdString();
  EXPECT_TRUE(page_->preCheck().database.passed()) << page_->preCheck().database.text.toStdString();
  EXPECT_FALSE(button("sessionStart")->isEnabled());
  auto* list = find<QListWidget>(QStringLiteral("preCheckList"));
  ASSERT_NE(list, nullptr);
  ASSERT_EQ(list->count(), 5);
  EXPECT_EQ(list->item(1)->data(Qt::UserRole).toInt(), static_cast<int>(PreCheckItem::Status::Failed));
  EXPECT_FALSE(list->item(1)->icon().isNull());  // an icon with the words, not colour alone
  QTest::mouseClick(button("sessionStart"), Qt::LeftButton);
  EXPECT_EQ(page_->service(), nullptr);
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 0);

  // The same protocol for the patient whose range holds it passes.
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("short")));
  EXPECT_TRUE(page_->preCheck().ready());
  EXPECT_TRUE(button("sessionStart")->isEnabled());
}

TEST_F(SessionControlsTest, PauseAndResumeFollowThePhaseAndReachTheEngine) {
  for (const char* name : {"sessionStart", "sessionPause", "sessionResume", "sessionStop", "sessionEmergencyStop"}) {
    EXPECT_GE(button(name)->height(), 48) << name;  // touch targets
    EXPECT_FALSE(button(name)->icon().isNull()) << name;
    EXPECT_FALSE(button(name)->text().isEmpty()) << name;
  }
  EXPECT_FALSE(button("sessionPause")->isEnabled());  // nothing runs
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("long")));
  ASSERT_NO_FATAL_FAILURE(startSession());
  EXPECT_FALSE(button("sessionStart")->isEnabled());  // one session at a time
  ASSERT_TRUE(waitForPhase(Phase::Exercise));
  page_->frame();
  if (page_->service()->phase() == Phase::Exercise) {
    EXPECT_TRUE(button("sessionPause")->isEnabled());
    EXPECT_FALSE(button("sessionResume")->isEnabled());
    EXPECT_TRUE(button("sessionResume")->toolTip().contains(QStringLiteral("not paused")))
        << button("sessionResume")->toolTip().toStdString();
  }
  QTest::mouseClick(button("sessionPause"), Qt::LeftButton);
  ASSERT_TRUE(waitForPhase(Phase::Paused));
  page_->frame();
  EXPECT_FALSE(button("sessionPause")->isEnabled());
  EXPECT_TRUE(button("sessionPause")->toolTip().contains(QStringLiteral("already paused")));
  EXPECT_TRUE(button("sessionResume")->isEnabled());
  EXPECT_TRUE(find<QLabel>(QStringLiteral("sessionPhase"))->text().contains(QStringLiteral("paused")));
  // Paused holds the arm: the session time goes on, the reference does not (set and repetition stay).
  auto* where_label = find<QLabel>(QStringLiteral("sessionSetRepetition"));
  EXPECT_TRUE(waitFor([&] { return where_label->text().contains(QStringLiteral("Set 1 of 1")); }, 10000));
  const QString where = where_label->text();
  EXPECT_TRUE(where.contains(QStringLiteral("Set 1 of 1"))) << where.toStdString();
  QTest::mouseClick(button("sessionResume"), Qt::LeftButton);
  ASSERT_TRUE(waitForPhase(Phase::Exercise));
  QTest::mouseClick(button("sessionStop"), Qt::LeftButton);
  ASSERT_TRUE(waitForOutcome());
  const SessionOutcome& o = *page_->outcome();
  EXPECT_EQ(o.summary.status, session::SessionStatus::Stopped);
  const auto actions = auditActions(o.session_id);
  EXPECT_TRUE(contains(actions, database::audit_action::kSessionPause));
  EXPECT_TRUE(contains(actions, database::audit_action::kSessionResume));
  EXPECT_TRUE(contains(actions, database::audit_action::kSessionStop));
  EXPECT_FALSE(contains(actions, database::audit_action::kSessionEmergencyStop));
  // After the end nothing applies, and the form is free for the next session.
  EXPECT_FALSE(button("sessionPause")->isEnabled());
  EXPECT_FALSE(button("sessionStop")->isEnabled());
  EXPECT_TRUE(find<QComboBox>(QStringLiteral("sessionPatient"))->isEnabled());
  EXPECT_TRUE(waitFor([this] { return button("sessionStart")->isEnabled(); }));
}

}  // namespace
}  // namespace ulel::app::testing
