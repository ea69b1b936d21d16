// The patient form of the patients screen, driven through its real widgets: a patient created
// by typing into every field is stored with the range in rad and an audit row by the therapist;
// a value the repository refuses shows the CLI's own message under its field and writes
// nothing; an edit changes only what was changed; archive and restore.
#include <QCheckBox>
#include <QDate>
#include <QPlainTextEdit>
#include <cmath>
#include <numbers>

#include "gui/patients/patient_editor.hpp"
#include "patients/patient_identifier.hpp"
#include "patients_test_support.hpp"
#include "ulel/database/therapists.hpp"

namespace ulel::app::testing {
namespace {

constexpr double kPi = std::numbers::pi;

/// An account made directly in the database (the cheap hash: tests need no Argon2 cost).
Actor account(database::Database& db, const std::string& username, database::Role role) {
  database::TherapistRepository accounts(db, database::PasswordCost::Minimum);
  const std::int64_t id = accounts.create(username, "Camille Martin", "a-long-enough-password", role);
  return Actor::of(accounts.get(id));
}

using PatientsFormTest = PatientsTest;

TEST_F(PatientsFormTest, ANewPatientTypedIntoEveryFieldIsStoredInSiWithAnAuditRow) {
  const Actor therapist = account(station_->database(), "cmartin", database::Role::Therapist);
  enter(therapist);
  click(QStringLiteral("newPatientButton"));
  type(QStringLiteral("identifierEdit"), QStringLiteral("  P-100 "));  // trimmed as the CLI trims
  type(QStringLiteral("nameEdit"), QStringLiteral("Jeanne Dupont"));
  type(QStringLiteral("birthDateEdit"), QStringLiteral("1961-04-23"));
  choose(QStringLiteral("sexCombo"), QStringLiteral("female"));
  type(QStringLiteral("heightEdit"), QStringLiteral("1.68"));
  type(QStringLiteral("massEdit"), QStringLiteral("64.5"));
  choose(QStringLiteral("sideCombo"), QStringLiteral("right"));
  type(QStringLiteral("rangeMinEdit_shoulder"), QStringLiteral("-20"));
  type(QStringLiteral("rangeMaxEdit_shoulder"), QStringLiteral("95"));
  type(QStringLiteral("rangeMinEdit_elbow"), QStringLiteral("5"));
  type(QStringLiteral("rangeMaxEdit_elbow"), QStringLiteral("120.5"));
  choose(QStringLiteral("spasmCombo"), QStringLiteral("high"));
  auto* notes = find<QPlainTextEdit>(QStringLiteral("notesEdit"));
  ASSERT_NE(notes, nullptr);
  notes->setFocus();
  QTest::keyClicks(notes, QStringLiteral("post-stroke, 6 months"));
  EXPECT_TRUE(page()->editor()->hasUnsavedChanges());
  click(QStringLiteral("patientSaveButton"));

  const auto stored = patientRepository(station_->database()).list();
  ASSERT_EQ(stored.size(), 1U);
  const database::PatientData& d = stored[0].data;
  EXPECT_EQ(d.identifier, "P-100");
  EXPECT_EQ(d.name, "Jeanne Dupont");
  EXPECT_EQ(d.birth_date, "1961-04-23");
  EXPECT_EQ(d.sex, database::Sex::Female);
  ASSERT_TRUE(d.height_m && d.mass_kg);
  EXPECT_DOUBLE_EQ(*d.height_m, 1.68);
  EXPECT_DOUBLE_EQ(*d.mass_kg, 64.5);
  EXPECT_EQ(d.affected_side, database::AffectedSide::Right);
  ASSERT_TRUE(d.prescribed_range[0] && d.prescribed_range[1]);
  EXPECT_FALSE(d.prescribed_range[2]);  // left empty: no prescription
  EXPECT_NEAR(d.prescribed_range[0]->min_rad, -20.0 * kPi / 180.0, 1e-12);
  EXPECT_NEAR(d.prescribed_range[0]->max_rad, 95.0 * kPi / 180.0, 1e-12);
  EXPECT_NEAR(d.prescribed_range[1]->min_rad, 5.0 * kPi / 180.0, 1e-12);
  EXPECT_NEAR(d.prescribed_range[1]->max_rad, 120.5 * kPi / 180.0, 1e-12);
  EXPECT_EQ(d.spasm_sensitivity, session::SpasmSensitivity::High);
  EXPECT_EQ(d.notes, "post-stroke, 6 months");

  const auto created = audit("patient.create");
  ASSERT_EQ(created.size(), 1U);
  EXPECT_EQ(created[0].therapist_id, therapist.therapistId());
  EXPECT_EQ(created[0].subject, "patient:P-100");
  // The new patient is listed, selected, and the station's current patient.
  EXPECT_EQ(shownColumn(0), QStringList{QStringLiteral("P-100")});
  EXPECT_EQ(station_->currentPatient(), stored[0].id);
  EXPECT_FALSE(page()->editor()->hasUnsavedChanges());
  EXPECT_TRUE(message(QStringLiteral("patientStatus")).contains(QStringLiteral("created")));
}

TEST_F(PatientsFormTest, ABirthDateInTheFutureShowsTheClisMessageUnderTheFieldAndWritesNothing) {
  enter();
  const std::int64_t audit_rows = static_cast<std::int64_t>(database::AuditLog(station_->database()).list().size());
  click(QStringLiteral("newPatientButton"));
  const QString future = QDate::currentDate().addYears(2).toString(Qt::ISODate);
  type(QStringLiteral("identifierEdit"), QStringLiteral("P-7"));
  type(QStringLiteral("nameEdit"), QStringLiteral("Luc Bernard"));
  type(QStringLiteral("birthDateEdit"), future);
  click(QStringLiteral("patientSaveButton"));

  const QString shown = message(QStringLiteral("birthDateError"));
  ASSERT_FALSE(shown.isEmpty()) << "no inline message under the birth date";
  EXPECT_TRUE(shown.contains(future));
  const QString cli = cliError({"--id", "P-7", "--name", "Luc Bernard", "--birth-date", future});
  EXPECT_TRUE(cli.contains(shown)) << "form: " << shown.toStdString() << "\nCLI: " << cli.toStdString();
  // Only that field complains; nothing was written, and the form keeps what was typed.
  EXPECT_TRUE(message(QStringLiteral("nameError")).isEmpty());
  EXPECT_TRUE(message(QStringLiteral("identifierError")).isEmpty());
  EXPECT_TRUE(patientRepository(station_->database()).list(database::PatientFilter::All).empty());
  EXPECT_EQ(database::AuditLog(station_->database()).list().size(), static_cast<std::size_t>(audit_rows));
  EXPECT_EQ(find<QLineEdit>(QStringLiteral("birthDateEdit"))->text(), future);

  // Corrected, it saves, and the message goes.
  type(QStringLiteral("birthDateEdit"), QStringLiteral("1950-01-31"));
  click(QStringLiteral("patientSaveButton"));
  EXPECT_TRUE(message(QStringLiteral("birthDateError")).isEmpty());
  EXPECT_EQ(patientRepository(station_->database()).list().size(), 1U);
}

TEST_F(PatientsFormTest, ARangeBeyondTheBoundsAndOtherRefusalsShowUnderTheirFields) {
  enter();
  click(QStringLiteral("newPatientButton"));
  type(QStringLiteral("identifierEdit"), QStringLiteral("P-8"));
  type(QStringLiteral("nameEdit"), QStringLiteral("Nina Roy"));
  type(QStringLiteral("rangeMinEdit_wrist"), QStringLiteral("-30"));
  type(QStringLiteral("rangeMaxEdit_wrist"), QStringLiteral("400"));
  click(QStringLiteral("patientSaveButton"));
  const QString range = message(QStringLiteral("rangeError_wrist"));
  ASSERT_FALSE(range.isEmpty());
  EXPECT_TRUE(message(QStringLiteral("rangeError_shoulder")).isEmpty());
  const QString cli = cliError({"--id", "P-8", "--name", "Nina Roy", "--range-wrist", "-30,400"});
  EXPECT_TRUE(cli.contains(range)) << "form: " << range.toStdString() << "\nCLI: " << cli.toStdString();

  // Minimum above maximum: the repository's other range rule, in the CLI's words too.
  type(QStringLiteral("rangeMinEdit_wrist"), QStringLiteral("50"));
  type(QStringLiteral("rangeMaxEdit_wrist"), QStringLiteral("10"));
  click(QStringLiteral("patientSaveButton"));
  const QString order = message(QStringLiteral("rangeError_wrist"));
  ASSERT_FALSE(order.isEmpty());
  EXPECT_NE(order, range);
  EXPECT_TRUE(cliError({"--id", "P-8", "--name", "Nina Roy", "--range-wrist", "50,10"}).contains(order));

  // Not a number at all, and only one bound: the form says so before the repository is asked.
  type(QStringLiteral("rangeMaxEdit_wrist"), QString());
  click(QStringLiteral("patientSaveButton"));
  EXPECT_FALSE(message(QStringLiteral("rangeError_wrist")).isEmpty());
  type(QStringLiteral("rangeMinEdit_wrist"), QString());
  type(QStringLiteral("heightEdit"), QStringLiteral("tall"));
  click(QStringLiteral("patientSaveButton"));
  EXPECT_TRUE(message(QStringLiteral("heightError")).contains(QStringLiteral("tall")));
  EXPECT_TRUE(message(QStringLiteral("rangeError_wrist")).isEmpty());

  // A height out of the record's bounds, and an empty name.
  type(QStringLiteral("heightEdit"), QStringLiteral("3.5"));
  click(QStringLiteral("patientSaveButton"));
  const QString height = message(QStringLiteral("heightError"));
  ASSERT_FALSE(height.isEmpty());
  EXPECT_TRUE(cliError({"--id", "P-8", "--name", "Nina Roy", "--height", "3.5"}).contains(height));
  type(QStringLiteral("heightEdit"), QString());
  type(QStringLiteral("nameEdit"), QString());
  click(QStringLiteral("patientSaveButton"));
  EXPECT_FALSE(message(QStringLiteral("nameError")).isEmpty());
  EXPECT_TRUE(message(QStringLiteral("heightError")).isEmpty());
  EXPECT_TRUE(patientRepository(station_->database()).list(database::PatientFilter::All).empty());
  EXPECT_TRUE(audit("patient.create").empty());
}

TEST_F(PatientsFormTest, ADuplicateIdentifierIsRefusedUnderTheIdField) {
  addPatient("P-1", "Ana Example");
  enter();
  click(QStringLiteral("newPatientButton"));
  type(QStringLiteral("identifierEdit"), QStringLiteral("p-1"));  // the same patient without regard to case
  type(QStringLiteral("nameEdit"), QStringLiteral("Someone Else"));
  click(QStringLiteral("patientSaveButton"));
  const QString shown = message(QStringLiteral("identifierError"));
  ASSERT_FALSE(shown.isEmpty());
  EXPECT_TRUE(shown.contains(QStringLiteral("P-1")));
  EXPECT_EQ(patientRepository(station_->database()).list().size(), 1U);
}

TEST_F(PatientsFormTest, AnEditChangesOnlyWhatWasChangedAndKeepsAnotherStationsEdit) {
  database::PatientData d;
  d.identifier = "P-1";
  d.name = "Ana Example";
  d.prescribed_range[1] = database::JointRange{0.2, 2.0};  // 114.59...°: not a round number of degrees
  const std::int64_t id = patientRepository(station_->database()).add(d);
  const Actor therapist = account(station_->database(), "cmartin", database::Role::Therapist);
  enter(therapist);
  clickRow(QStringLiteral("P-1"));
  ASSERT_EQ(station_->currentPatient(), id);
  ASSERT_EQ(find<QLineEdit>(QStringLiteral("nameEdit"))->text(), QStringLiteral("Ana Example"));
  EXPECT_NEAR(find<QLineEdit>(QStringLiteral("rangeMinEdit_elbow"))->text().toDouble(), 0.2 * 180.0 / kPi, 1e-5);

  // Meanwhile another station changes the notes.
  patientRepository(station_->database()).modify(id, [](database::PatientData& p) { p.notes = "from elsewhere"; });
  type(QStringLiteral("nameEdit"), QStringLiteral("Ana Exemple-Martin"));
  type(QStringLiteral("massEdit"), QStringLiteral("70"));
  click(QStringLiteral("patientSaveButton"));

  const database::Patient p = patientRepository(station_->database()).get(id);
  EXPECT_EQ(p.data.name, "Ana Exemple-Martin");
  ASSERT_TRUE(p.data.mass_kg);
  EXPECT_DOUBLE_EQ(*p.data.mass_kg, 70.0);
  ASSERT_TRUE(p.data.prescribed_range[1]);
  EXPECT_EQ(p.data.prescribed_range[1]->max_rad, 2.0);  // untouched: exactly as stored, no degree round trip
  EXPECT_EQ(p.data.prescribed_range[1]->min_rad, 0.2);
  EXPECT_EQ(p.data.notes, "from elsewhere");
  const auto edits = audit("patient.edit");
  ASSERT_EQ(edits.size(), 2U);  // the other station's, then the form's
  EXPECT_EQ(edits[1].therapist_id, therapist.therapistId());
  EXPECT_EQ(edits[1].details, "changed: name, mass_kg");
  EXPECT_EQ(shownColumn(1), QStringList{QStringLiteral("Ana Exemple-Martin")});
  // The form now shows the stored record, the other station's notes included.
  EXPECT_EQ(find<QPlainTextEdit>(QStringLiteral("notesEdit"))->toPlainText(), QStringLiteral("from elsewhere"));

  // Saving again without a change writes nothing.
  click(QStringLiteral("patientSaveButton"));
  EXPECT_EQ(audit("patient.edit").size(), 2U);
  EXPECT_TRUE(message(QStringLiteral("patientStatus")).contains(QStringLiteral("Nothing changed")));
}

TEST_F(PatientsFormTest, AnInvalidEditShowsTheMessageAndChangesNothing) {
  const std::int64_t id = addPatient("P-1", "Ana Example");
  enter();
  clickRow(QStringLiteral("P-1"));
  type(QStringLiteral("massEdit"), QStringLiteral("-5"));
  click(QStringLiteral("patientSaveButton"));
  EXPECT_FALSE(message(QStringLiteral("massError")).isEmpty());
  EXPECT_FALSE(patientRepository(station_->database()).get(id).data.mass_kg);
  EXPECT_TRUE(audit("patient.edit").empty());
  // Discard puts the stored values back.
  click(QStringLiteral("discardButton"));
  EXPECT_TRUE(find<QLineEdit>(QStringLiteral("massEdit"))->text().isEmpty());
  EXPECT_TRUE(message(QStringLiteral("massError")).isEmpty());
}

TEST_F(PatientsFormTest, ArchiveHidesThePatientShowArchivedListsItAndRestoreBringsItBack) {
  addPatient("P-1", "Ana Example");
  const std::int64_t gone = addPatient("P-2", "Marc Lefèvre");
  const Actor therapist = account(station_->database(), "cmartin", database::Role::Therapist);
  enter(therapist);
  ASSERT_EQ(shownColumn(0), (QStringList{QStringLiteral("P-1"), QStringLiteral("P-2")}));
  clickRow(QStringLiteral("P-2"));
  click(QStringLiteral("archiveButton"));

  EXPECT_TRUE(patientRepository(station_->database()).get(gone).archived());
  const auto archived = audit("patient.archive");
  ASSERT_EQ(archived.size(), 1U);
  EXPECT_EQ(archived[0].therapist_id, therapist.therapistId());
  EXPECT_EQ(archived[0].subject, "patient:P-2");
  EXPECT_EQ(shownColumn(0), QStringList{QStringLiteral("P-1")});
  EXPECT_NE(station_->currentPatient(), gone);

  auto* show_archived = find<QCheckBox>(QStringLiteral("showArchived"));
  ASSERT_NE(show_archived, nullptr);
  QTest::mouseClick(show_archived, Qt::LeftButton);
  ASSERT_TRUE(show_archived->isChecked());
  const QStringList ids = shownColumn(0);
  ASSERT_EQ(ids.size(), 2);
  EXPECT_TRUE(ids[1].startsWith(QStringLiteral("P-2")) && ids[1].contains(QStringLiteral("archived")));
  clickRow(QStringLiteral("P-2"));
  EXPECT_FALSE(find<QPushButton>(QStringLiteral("archiveButton"))->isVisible());
  click(QStringLiteral("restoreButton"));
  EXPECT_FALSE(patientRepository(station_->database()).get(gone).archived());
  EXPECT_EQ(audit("patient.restore").size(), 1U);

  QTest::mouseClick(show_archived, Qt::LeftButton);
  EXPECT_EQ(shownColumn(0), (QStringList{QStringLiteral("P-1"), QStringLiteral("P-2")}));
  EXPECT_TRUE(patientRepository(station_->database()).list(database::PatientFilter::Archived).empty());
}

}  // namespace
}  // namespace ulel::app::testing
