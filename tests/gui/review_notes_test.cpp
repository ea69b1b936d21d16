// The clinic's identity and the therapists' notes in the review: an admin sets the clinic on the
// settings page (stored in the database, audited; a therapist cannot), the review's notes panel
// shows the patient record's and the sessions' notes, and the exported PDF (pdftotext) has the
// clinic's header and each session's note.
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>

#include "gui/shell/settings_page.hpp"
#include "review_fixture.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/clinic.hpp"

namespace ulel::app::testing {
namespace {

class ReviewNotesTest : public ReviewTest {
 protected:
  void setClinicThroughSettings(const QString& name, const QString& contact) {
    auto* page = find<SettingsPage>(QStringLiteral("settings"));
    ASSERT_NE(page, nullptr);
    ASSERT_TRUE(window_->showPage(page));
    auto* name_edit = find<QLineEdit>(QStringLiteral("clinicNameEdit"));
    auto* contact_edit = find<QLineEdit>(QStringLiteral("clinicContactEdit"));
    ASSERT_NE(name_edit, nullptr);
    ASSERT_NE(contact_edit, nullptr);
    ASSERT_FALSE(name_edit->isReadOnly());
    name_edit->setText(name);
    contact_edit->setText(contact);
    QTest::mouseClick(find<QPushButton>(QStringLiteral("clinicSaveButton")), Qt::LeftButton);
  }
};

TEST_F(ReviewNotesTest, TheClinicSetInSettingsAndTheSessionNotesAreInTheReviewAndThePdf) {
  seedPatient();
  ASSERT_NO_FATAL_FAILURE(runSessions(2));
  database::SessionRepository sessions(station_->database());
  (void)sessions.addNote(session_ids_[0], "First session: guarded, short of range at 75°.", std::nullopt);
  (void)sessions.addNote(session_ids_[1], "Second session: relaxed, full range.", std::nullopt);

  // Setup mode may set it (as the first admin would).
  ASSERT_NO_FATAL_FAILURE(setClinicThroughSettings(QStringLiteral("Centre Hospitalier du Lac"),
                                                   QStringLiteral("1 quai du Lac, Annecy · 04 50 00 00 00")));
  const auto stored = database::ClinicRepository(station_->database()).get();
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->identity.name, "Centre Hospitalier du Lac");
  EXPECT_EQ(stored->identity.contact, "1 quai du Lac, Annecy · 04 50 00 00 00");
  EXPECT_TRUE(find<QLabel>(QStringLiteral("clinicStatus"))->text().contains(QStringLiteral("Saved")));

  ReviewPage* page = openReview();
  ASSERT_NE(page, nullptr);
  const QString notes = find<QPlainTextEdit>(QStringLiteral("reviewPatientNotes"))->toPlainText();
  EXPECT_TRUE(notes.contains(QStringLiteral("Left hemiparesis since March.")));
  EXPECT_TRUE(notes.contains(QStringLiteral("Second session: relaxed, full range.")));
  // Newest first.
  EXPECT_LT(notes.indexOf(QStringLiteral("Second session")), notes.indexOf(QStringLiteral("First session")));

  const QString pdf = dir_.filePath(QStringLiteral("notes.pdf"));
  ASSERT_TRUE(
      exportThroughDialog(page, QStringLiteral("reviewExportPdfButton"), QStringLiteral("reviewPdfFileDialog"), pdf));
  const QString text = pdfText(pdf).simplified();
  ASSERT_FALSE(text.isEmpty());
  EXPECT_TRUE(text.startsWith(QStringLiteral("Centre Hospitalier du Lac"))) << text.left(200).toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("1 quai du Lac, Annecy · 04 50 00 00 00")));
  EXPECT_TRUE(text.contains(QStringLiteral("First session: guarded, short of range at 75°.")));
  EXPECT_TRUE(text.contains(QStringLiteral("Second session: relaxed, full range.")));
  EXPECT_TRUE(text.contains(QStringLiteral("Tolerates the full elbow range.")));
}

TEST_F(ReviewNotesTest, ABadClinicNameIsRefusedInlineAndATherapistCannotEditIt) {
  ASSERT_NO_FATAL_FAILURE(setClinicThroughSettings(QStringLiteral("   "), QString()));
  EXPECT_FALSE(database::ClinicRepository(station_->database()).get());
  const QString why = find<QLabel>(QStringLiteral("clinicStatus"))->text();
  EXPECT_TRUE(why.contains(QStringLiteral("white space"))) << why.toStdString();

  AccessControl access(station_->database(), database::PasswordCost::Minimum);
  (void)access.addAccount(Actor::setupMode(), {"boss", "Boss", "correct horse battery", database::Role::Admin});
  const Actor admin = access.login("boss", "correct horse battery");
  (void)access.addAccount(admin, {"tess", "Tess", "correct horse battery", database::Role::Therapist});
  station_->logIn(access.login("tess", "correct horse battery"));
  auto* page = find<SettingsPage>(QStringLiteral("settings"));
  ASSERT_TRUE(window_->showPage(page));
  EXPECT_TRUE(find<QLineEdit>(QStringLiteral("clinicNameEdit"))->isReadOnly());
  EXPECT_FALSE(find<QPushButton>(QStringLiteral("clinicSaveButton"))->isEnabled());
  EXPECT_TRUE(find<QLabel>(QStringLiteral("clinicStatus"))->text().contains(QStringLiteral("administrator")));

  station_->logIn(admin);
  ASSERT_TRUE(window_->showPage(page));
  ASSERT_NO_FATAL_FAILURE(setClinicThroughSettings(QStringLiteral("Clinique des Alpes"), QString()));
  EXPECT_EQ(database::ClinicRepository(station_->database()).get()->updated_by, admin.therapistId());
  const auto audit = database::AuditLog(station_->database()).recent(1);
  EXPECT_EQ(audit.front().action, database::audit_action::kClinicSet);
}

}  // namespace
}  // namespace ulel::app::testing
