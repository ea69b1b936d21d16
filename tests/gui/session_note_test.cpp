// The therapist's note on the session screen's outcome: written after a lockstep session ended,
// stored as the session's note (by the logged-in therapist, audited), kept as versions when saved
// again, and refused inline (nothing stored) when empty; the review then shows it.
#include <QLabel>
#include <QPlainTextEdit>
#include <QTest>

#include "session_gui_helpers.hpp"

namespace ulel::app::testing {
namespace {

using SessionNoteTest = SessionGuiTest;

TEST_F(SessionNoteTest, TheNoteWrittenAfterTheSessionIsStoredAsItsNoteByTheTherapist) {
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("short")));
  ASSERT_NO_FATAL_FAILURE(startSession());
  ASSERT_TRUE(waitForOutcome());
  const std::int64_t id = page_->outcome()->session_id;
  auto* note = find<QPlainTextEdit>(QStringLiteral("sessionNoteEdit"));
  auto* save = button("sessionNoteSave");
  auto* status = find<QLabel>(QStringLiteral("sessionNoteStatus"));
  ASSERT_NE(note, nullptr);
  ASSERT_NE(save, nullptr);
  ASSERT_NE(status, nullptr);
  EXPECT_TRUE(note->isVisible());
  EXPECT_GE(save->height(), 48);  // a gloved finger
  EXPECT_TRUE(note->toPlainText().isEmpty());

  // Nothing written: refused inline, nothing stored.
  QTest::mouseClick(save, Qt::LeftButton);
  EXPECT_TRUE(status->text().contains(QStringLiteral("empty"))) << status->text().toStdString();
  EXPECT_EQ(count("SELECT COUNT(*) FROM session_notes"), 0);

  note->setFocus();
  QTest::keyClicks(note, QStringLiteral("Tolerated well."));
  QTest::keyClick(note, Qt::Key_Return);
  QTest::keyClicks(note, QStringLiteral("Slight fatigue at the end."));
  QTest::mouseClick(save, Qt::LeftButton);
  EXPECT_TRUE(status->text().startsWith(QStringLiteral("Saved"))) << status->text().toStdString();
  const database::SessionRecord r = database::SessionRepository(station_->database()).get(id);
  ASSERT_TRUE(r.note);
  EXPECT_EQ(r.note->text, "Tolerated well.\nSlight fatigue at the end.");
  EXPECT_EQ(r.note->written_by, therapist_id_);
  EXPECT_TRUE(contains(auditActions(id), database::audit_action::kSessionNote));

  // Saved again after an edit: the new text is the note, the first version is kept.
  QTest::keyClicks(note, QStringLiteral(" Rest 2 min next time."));
  QTest::mouseClick(save, Qt::LeftButton);
  EXPECT_EQ(database::SessionRepository(station_->database()).get(id).note->text,
            "Tolerated well.\nSlight fatigue at the end. Rest 2 min next time.");
  EXPECT_EQ(count("SELECT COUNT(*) FROM session_notes WHERE session_id = " + std::to_string(id)), 2);
}

}  // namespace
}  // namespace ulel::app::testing
