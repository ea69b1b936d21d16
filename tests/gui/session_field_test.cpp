// A session request the service refuses names its field (SessionRequestError::field()), and the
// Run-session page's pre-check marks that field's widget, not the others; Start stays disabled and
// nothing is stored. A valid value clears the mark.
#include <QComboBox>
#include <QLineEdit>
#include <QTest>

#include "session_gui_helpers.hpp"

namespace ulel::app::testing {
namespace {

using SessionFieldTest = SessionGuiTest;

bool marked(const QWidget* w) { return w->property("invalid").toBool(); }

TEST_F(SessionFieldTest, ASimulatedArmTheServiceRefusesMarksTheArmsFieldOnly) {
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("short")));
  auto* subject = find<QComboBox>(QStringLiteral("sessionSubject"));
  ASSERT_NE(subject, nullptr);
  // "H,M": a height of 9 m is outside the arm model's range; the service refuses it when it builds the session.
  subject->setEditText(QStringLiteral("9,80"));
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("short")));
  EXPECT_FALSE(page_->preCheck().ready());
  EXPECT_EQ(page_->preCheck().field, SessionField::Subject);
  EXPECT_FALSE(button("sessionStart")->isEnabled());
  EXPECT_TRUE(marked(subject));
  for (const char* other : {"sessionPatient", "sessionProtocol", "sessionBackend", "sessionSpasticity"}) {
    const auto* w = find<QWidget>(QString::fromLatin1(other));
    ASSERT_NE(w, nullptr) << other;
    EXPECT_FALSE(marked(w)) << other;
  }
  subject->setEditText(QStringLiteral("A"));
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("short")));
  EXPECT_TRUE(page_->preCheck().ready());
  EXPECT_FALSE(marked(subject));
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 0);
}

}  // namespace
}  // namespace ulel::app::testing
