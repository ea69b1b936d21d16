// The whole station flow through its real widgets, as a clinic's first day goes: the first
// administrator created on the log-in screen of a new database, a therapist account made on the
// Accounts page, the therapist's log-in, a patient typed into the Patients form, a protocol made
// from a template on the Protocols page (shortened in the editor), a lockstep session run to
// completion on the Session page, the report opened on the Review page and its PDF exported, and
// a second run ended by the header's emergency stop mid-exercise. Afterwards the database is read
// directly (sessions, therapist, events, audit rows) and the PDF through poppler's pdftotext.
#include <QCheckBox>
#include <QFile>
#include <QFileInfo>
#include <QGroupBox>
#include <QSpinBox>

#include "gui/review/review_page.hpp"
#include "gui/session/session_page.hpp"
#include "gui/shell/accounts_page.hpp"
#include "gui/shell/login_screen.hpp"
#include "patients_test_support.hpp"
#include "protocols_test_support.hpp"
#include "review_fixture.hpp"
#include "session_gui_helpers.hpp"
#include "ulel/angles.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/sessions.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/database/therapists.hpp"

namespace ulel::app::testing {
namespace {

using session::Phase;
using session::SessionStatus;

constexpr const char* kAdminPassword = "the clinic's first secret";
constexpr const char* kTherapistPassword = "a therapist's long secret";
const QString kPatientName = QStringLiteral("Jeanne Dupont");
const QString kProtocolId = QStringLiteral("elbow-short-jd");

/// ReviewTest's pdftotext reader (a static helper of that fixture).
struct ReviewHelpers : ReviewTest {
  using ReviewTest::pdfText;
};

QString localDate(const std::string& stored) {
  const QDateTime at = QDateTime::fromString(QString::fromStdString(stored), Qt::ISODate);
  return QLocale().toString(at.toLocalTime(), QLocale::ShortFormat);
}

/// The patients screen's helpers (typing, clicking, choosing, the audit trail) over the whole station.
class FullFlow : public PatientsTest {
 protected:
  template <class P>
  P* pageOf() const {
    for (StationPage* p : window_->pages())
      if (auto* page = qobject_cast<P*>(p)) return page;
    return nullptr;
  }
  /// Clicks the button named `name` inside `scope` (the page it belongs to).
  static void clickIn(QWidget* scope, const QString& name) {
    auto* b = scope->findChild<QPushButton*>(name);
    ASSERT_NE(b, nullptr) << name.toStdString();
    ASSERT_TRUE(b->isVisible() && b->isEnabled()) << name.toStdString();
    QTest::mouseClick(b, Qt::LeftButton);
  }
  LoginScreen* loginScreen() const { return find<LoginScreen>(QStringLiteral("loginScreen")); }
  [[nodiscard]] QString loginMessage() const { return message(QStringLiteral("loginMessage")); }

  /// Logs in through the log-in form and waits for the Argon2 check (off the GUI thread).
  void logInAs(const QString& user, const QString& password) {
    ASSERT_TRUE(loginScreen()->isVisible());
    ASSERT_FALSE(loginScreen()->showsFirstAdminForm());
    type(QStringLiteral("loginUser"), user);
    type(QStringLiteral("loginPassword"), password);
    click(QStringLiteral("loginButton"));
    ASSERT_TRUE(waitFor([&] { return station_->actor().has_value(); }, 120000)) << loginMessage().toStdString();
  }

  /// Chooses the patient and protocol in the session page's combo boxes and starts once the
  /// pre-check allows it.
  void startSession(SessionPage* page, std::int64_t patient_id) {
    auto* patient = find<QComboBox>(QStringLiteral("sessionPatient"));
    auto* protocol = find<QComboBox>(QStringLiteral("sessionProtocol"));
    ASSERT_NE(patient, nullptr);
    ASSERT_NE(protocol, nullptr);
    const int pi = patient->findData(QVariant::fromValue<qlonglong>(patient_id));
    ASSERT_GE(pi, 0) << "the new patient is not offered";
    patient->setCurrentIndex(pi);
    const int qi = protocol->findData(kProtocolId);
    ASSERT_GE(qi, 0) << "the new protocol is not offered";
    protocol->setCurrentIndex(qi);
    auto* start = find<QPushButton>(QStringLiteral("sessionStart"));
    ASSERT_TRUE(waitFor([&] { return !page->databaseCheckRunning() && start->isEnabled(); }))
        << "pre-check: " << page->preCheck().range.text.toStdString();
    QTest::mouseClick(start, Qt::LeftButton);
    ASSERT_TRUE(waitFor([page] { return !page->robotStarting(); }));  // the service is made on a worker
    ASSERT_NE(page->service(), nullptr) << find<QLabel>(QStringLiteral("sessionMessage"))->text().toStdString();
  }
  bool waitForOutcome(SessionPage* page) {
    return waitFor([page] { return page->outcome().has_value() && page->service() == nullptr; }, 180000);
  }

  long long count(const std::string& sql) const {
    database::Statement q(station_->database(), sql);
    return q.step() ? q.columnInt64(0) : -1;
  }
  /// The audit actions on `subject`, each checked to be the therapist's.
  std::vector<std::string> actionsOn(const std::string& subject, std::int64_t therapist_id) const {
    std::vector<std::string> actions;
    for (const auto& e : database::AuditLog(station_->database()).list()) {
      if (e.subject != subject) continue;
      EXPECT_EQ(e.therapist_id, therapist_id) << e.action;
      actions.push_back(e.action);
    }
    return actions;
  }
  static bool contains(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  }
};

TEST_F(FullFlow, FirstAdminPatientProtocolSessionReportAndAnEmergencyStop) {
  // 1. A new database: the log-in screen asks for the first administrator.
  ASSERT_NE(loginScreen(), nullptr);
  ASSERT_TRUE(loginScreen()->showsFirstAdminForm());
  type(QStringLiteral("firstAdminUser"), QStringLiteral("admin"));
  type(QStringLiteral("firstAdminName"), QStringLiteral("Helene Roux"));
  type(QStringLiteral("firstAdminPassword"), QString::fromLatin1(kAdminPassword));
  type(QStringLiteral("firstAdminRepeat"), QString::fromLatin1(kAdminPassword));
  click(QStringLiteral("firstAdminButton"));
  ASSERT_TRUE(waitFor([&] { return station_->actor().has_value(); }, 120000)) << loginMessage().toStdString();
  ASSERT_EQ(station_->actor()->account()->role, database::Role::Admin);

  // The administrator adds the therapist on the Accounts page, then logs off.
  auto* accounts = pageOf<AccountsPage>();
  ASSERT_NE(accounts, nullptr);
  ASSERT_TRUE(window_->showPage(accounts));
  type(QStringLiteral("newAccountUser"), QStringLiteral("anna"));
  type(QStringLiteral("newAccountName"), QStringLiteral("Anna Martin"));
  auto* role = find<QComboBox>(QStringLiteral("newAccountRole"));
  ASSERT_NE(role, nullptr);
  role->setCurrentIndex(role->findData(static_cast<int>(database::Role::Therapist)));
  ASSERT_EQ(role->currentData().toInt(), static_cast<int>(database::Role::Therapist));
  type(QStringLiteral("newAccountPassword"), QString::fromLatin1(kTherapistPassword));
  type(QStringLiteral("newAccountRepeat"), QString::fromLatin1(kTherapistPassword));
  click(QStringLiteral("createAccountButton"));
  ASSERT_TRUE(waitFor([&] { return !accounts->busy(); }, 120000));
  const auto listed = database::TherapistRepository(station_->database(), database::PasswordCost::Minimum).list();
  ASSERT_EQ(listed.size(), 2U) << message(QStringLiteral("accountsMessage")).toStdString();
  click(QStringLiteral("logOffButton"));
  ASSERT_TRUE(waitFor([&] { return !station_->actor().has_value(); }));

  // The therapist logs in on the log-in screen.
  ASSERT_NO_FATAL_FAILURE(logInAs(QStringLiteral("anna"), QString::fromLatin1(kTherapistPassword)));
  ASSERT_EQ(station_->actor()->account()->username, "anna");
  ASSERT_EQ(station_->actor()->account()->role, database::Role::Therapist);
  const std::int64_t therapist_id = *station_->actor()->therapistId();

  // 2. A patient through the Patients page's form, with an elbow range the template fits in.
  ASSERT_TRUE(window_->showPage(page()));
  click(QStringLiteral("newPatientButton"));
  type(QStringLiteral("identifierEdit"), QStringLiteral("P-100"));
  type(QStringLiteral("nameEdit"), kPatientName);
  type(QStringLiteral("heightEdit"), QStringLiteral("1.68"));
  type(QStringLiteral("massEdit"), QStringLiteral("64.5"));
  type(QStringLiteral("rangeMinEdit_elbow"), QStringLiteral("20"));
  type(QStringLiteral("rangeMaxEdit_elbow"), QStringLiteral("100"));
  clickIn(page(), QStringLiteral("patientSaveButton"));
  const auto patients = patientRepository(station_->database()).list();
  ASSERT_EQ(patients.size(), 1U) << message(QStringLiteral("patientStatus")).toStdString();
  const std::int64_t patient_id = patients[0].id;
  EXPECT_EQ(patients[0].data.name, kPatientName.toStdString());
  EXPECT_EQ(station_->currentPatient(), patient_id);

  // 3. A protocol from the gentle elbow template on the Protocols page, shortened in the editor:
  // two repetitions in one set, no progressive widening.
  auto* protocols = pageOf<ProtocolsPage>();
  ASSERT_NE(protocols, nullptr);
  ASSERT_TRUE(window_->showPage(protocols));
  int template_row = -1;
  for (int r = 0; r < protocols->model()->rowCount(); ++r)
    if (protocols->model()->entry(r).id == QStringLiteral("elbow-gentle-cpm") &&
        protocols->model()->entry(r).kind == ProtocolListModel::Kind::Template)
      template_row = r;
  ASSERT_GE(template_row, 0);
  auto* list = find<QTableView>(QStringLiteral("protocolList"));
  const QModelIndex index = protocols->model()->index(template_row, 0);
  list->scrollTo(index);
  QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualRect(index).center());
  click(QStringLiteral("useTemplateButton"));
  ASSERT_EQ(protocols->draft(), ProtocolsPage::Draft::New);
  auto* id = find<QLineEdit>(QStringLiteral("protocolId"));
  id->setFocus();
  id->selectAll();
  QTest::keyClicks(id, kProtocolId);
  ASSERT_EQ(id->text(), kProtocolId);
  for (const char* name : {"repetitions", "sets"}) {
    auto* spin = find<QSpinBox>(QString::fromLatin1(name));
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, name == std::string("repetitions") ? QStringLiteral("2") : QStringLiteral("1"));
  }
  find<QGroupBox>(QStringLiteral("progressive"))->setChecked(false);
  clickIn(protocols, QStringLiteral("protocolSaveButton"));
  const auto stored_protocols = database::ProtocolStore(station_->database()).list();
  ASSERT_EQ(stored_protocols.size(), 1U) << find<QLabel>(QStringLiteral("protocolStatus"))->text().toStdString();
  const protocols::Prescription prescription = protocols::parseProtocol(stored_protocols[0].document_json);
  EXPECT_EQ(prescription.id, kProtocolId.toStdString());
  EXPECT_EQ(prescription.repetitions, 2);
  EXPECT_EQ(prescription.sets, 1);
  const std::string protocol_name = prescription.name;

  // 4. A lockstep session on the Session page, run to completion.
  auto* session_page = pageOf<SessionPage>();
  ASSERT_NE(session_page, nullptr);
  session_page->setClockMode(session::ClockMode::Lockstep);
  ASSERT_TRUE(window_->showPage(session_page));
  ASSERT_NO_FATAL_FAILURE(startSession(session_page, patient_id));
  ASSERT_TRUE(waitForOutcome(session_page));
  const SessionOutcome completed = *session_page->outcome();
  EXPECT_EQ(completed.summary.status, SessionStatus::Completed);

  // 5. The report on the Review page, and its PDF exported through the page's file dialog.
  auto* review = find<ReviewPage>(QStringLiteral("review"));
  ASSERT_NE(review, nullptr);
  bool trends_shown = false;
  const auto trends = QObject::connect(review, &ReviewPage::trendsShown, review, [&] { trends_shown = true; });
  ASSERT_TRUE(window_->showPage(review));
  ASSERT_TRUE(waitFor([&] { return trends_shown; }));
  QObject::disconnect(trends);
  const QString pdf = dir_.filePath(QStringLiteral("report.pdf"));
  bool export_finished = false, export_ok = false;
  const auto exported = QObject::connect(review, &ReviewPage::exportFinished, review, [&](bool ok, const QString&) {
    export_finished = true;
    export_ok = ok;
  });
  click(QStringLiteral("reviewExportPdfButton"));
  auto* dialog = review->findChild<QFileDialog*>(QStringLiteral("reviewPdfFileDialog"));
  ASSERT_NE(dialog, nullptr);
  dialog->selectFile(pdf);
  QMetaObject::invokeMethod(dialog, "accept", Qt::DirectConnection);  // the Save button's slot
  ASSERT_TRUE(waitFor([&] { return export_finished; }, 120000));
  QObject::disconnect(exported);
  ASSERT_TRUE(export_ok);
  ASSERT_TRUE(QFileInfo(pdf).isFile());

  // 6. A second run, ended by the header's emergency stop mid-exercise.
  ASSERT_TRUE(window_->showPage(session_page));
  ASSERT_NO_FATAL_FAILURE(startSession(session_page, patient_id));
  ASSERT_TRUE(
      waitFor([&] { return session_page->service() == nullptr || session_page->service()->phase() == Phase::Exercise; },
              180000));
  ASSERT_NE(session_page->service(), nullptr) << "the session ended before its exercise";
  QPushButton* estop = window_->emergencyStopButton();
  ASSERT_EQ(estop->objectName(), QStringLiteral("emergencyStopButton"));
  ASSERT_TRUE(estop->isVisible());
  QTest::mouseClick(estop, Qt::LeftButton);
  ASSERT_TRUE(waitForOutcome(session_page));
  const SessionOutcome stopped = *session_page->outcome();
  EXPECT_EQ(stopped.summary.status, SessionStatus::Stopped);
  EXPECT_NE(stopped.session_id, completed.session_id);

  // The database: one completed and one stopped session of the patient, both by the therapist.
  const std::string by =
      " AND therapist_id = " + std::to_string(therapist_id) + " AND patient_id = " + std::to_string(patient_id);
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 2);
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions WHERE status = 'completed' AND id = " +
                  std::to_string(completed.session_id) + by),
            1);
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions WHERE status = 'stopped' AND id = " +
                  std::to_string(stopped.session_id) + by),
            1);
  const auto events = database::SessionRepository(station_->database()).events(stopped.session_id);
  EXPECT_TRUE(std::any_of(events.begin(), events.end(), [](const database::StoredEvent& e) {
    return e.code == "command.accepted" && e.command == "emergency-stop";
  }));
  const auto completed_events = database::SessionRepository(station_->database()).events(completed.session_id);
  EXPECT_FALSE(std::any_of(completed_events.begin(), completed_events.end(),
                           [](const database::StoredEvent& e) { return e.command == "emergency-stop"; }));

  // The audit rows, each written as the therapist.
  namespace action = database::audit_action;
  EXPECT_TRUE(contains(actionsOn("patient:P-100", therapist_id), action::kPatientCreate));
  EXPECT_TRUE(contains(actionsOn("patient:P-100", therapist_id), action::kReportExport));
  const auto protocol_actions = actionsOn("protocol:" + kProtocolId.toStdString(), therapist_id);
  EXPECT_TRUE(contains(protocol_actions, action::kProtocolCreate)) << protocol_actions.size();
  const auto first = actionsOn("session:" + std::to_string(completed.session_id), therapist_id);
  EXPECT_TRUE(contains(first, action::kSessionStart));
  EXPECT_TRUE(contains(first, action::kSessionCompleted));
  EXPECT_FALSE(contains(first, action::kSessionEmergencyStop));
  const auto second = actionsOn("session:" + std::to_string(stopped.session_id), therapist_id);
  EXPECT_TRUE(contains(second, action::kSessionStart));
  EXPECT_TRUE(contains(second, action::kSessionEmergencyStop));
  EXPECT_TRUE(contains(second, action::kSessionStopped));
  EXPECT_FALSE(contains(second, action::kSessionCompleted));
  const auto exports = audit(action::kReportExport);
  ASSERT_EQ(exports.size(), 1U);
  EXPECT_NE(exports[0].details.find("PDF, 1 session(s)"), std::string::npos) << exports[0].details;

  // The PDF (exported before the second run): the patient and the completed session's row.
  QFile f(pdf);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_TRUE(f.read(5) == "%PDF-");
  const QString text = ReviewHelpers::pdfText(pdf);
  ASSERT_FALSE(text.isEmpty()) << "pdftotext failed";
  EXPECT_TRUE(text.contains(kPatientName)) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("P-100")));
  const database::SessionRecord record = database::SessionRepository(station_->database()).get(completed.session_id);
  const QString simplified = text.simplified();
  const QString heading = localDate(record.started_at) + QStringLiteral(" · ") + QString::fromStdString(protocol_name);
  EXPECT_TRUE(simplified.contains(heading)) << heading.toStdString() << "\n" << text.toStdString();
  const auto& elbow = record.joints[1];
  ASSERT_TRUE(elbow.rte_percent && elbow.mcv_Nm && elbow.tau_h_rms_Nm && elbow.tau_h_peak_Nm);
  const QString row =
      QStringLiteral("elbow %1 %2 %3 %4")
          .arg(QLocale().toString(*elbow.rte_percent, 'f', 3), QLocale().toString(*elbow.mcv_Nm, 'f', 2),
               QLocale().toString(*elbow.tau_h_rms_Nm, 'f', 3), QLocale().toString(*elbow.tau_h_peak_Nm, 'f', 3));
  EXPECT_TRUE(simplified.contains(row)) << row.toStdString() << "\n" << text.toStdString();
}

}  // namespace
}  // namespace ulel::app::testing
