// Unsaved edits are never dropped silently. A patient's or a new protocol's edits, then another
// screen, another record, or log off: the page asks inline (Save / Discard / Keep editing, no
// dialog), the edits stay until the therapist answers, and what they asked for happens after a
// save or a discard. An automatic log-off discards them and says so in the audit trail.
#include <QApplication>
#include <QListWidget>
#include <QPlainTextEdit>

#include "gui/patients/patient_editor.hpp"
#include "gui/patients/patients_page.hpp"
#include "gui/protocols/protocol_editor.hpp"
#include "gui/protocols/protocol_list_model.hpp"
#include "gui/protocols/protocols_page.hpp"
#include "gui/shell/inactivity_monitor.hpp"
#include "gui/unsaved_banner.hpp"
#include "patients_test_support.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/patient_overview.hpp"
#include "ulel/database/protocols_store.hpp"

namespace ulel::app::testing {
namespace {

class UnsavedEditsTest : public PatientsTest {
 protected:
  [[nodiscard]] UnsavedBanner* banner(StationPage* on) const {
    auto* b = on->findChild<UnsavedBanner*>(QStringLiteral("unsavedBanner"));
    EXPECT_NE(b, nullptr);
    return b;
  }
  [[nodiscard]] ProtocolsPage* protocols() const {
    for (StationPage* p : window_->pages())
      if (auto* pp = qobject_cast<ProtocolsPage*>(p)) return pp;
    return nullptr;
  }
  /// Clicks the navigation entry of `page`, as the therapist does.
  void navigateTo(StationPage* page) const {
    auto* nav = find<QListWidget>(QStringLiteral("navigation"));
    for (int r = 0; r < nav->count(); ++r) {
      if (nav->item(r)->text() != page->title()) continue;
      QTest::mouseClick(nav->viewport(), Qt::LeftButton, {}, nav->visualItemRect(nav->item(r)).center());
      return;
    }
    ADD_FAILURE() << "no navigation entry " << page->title().toStdString();
  }
  void clickIn(StationPage* on, const QString& name) const {
    auto* b = on->findChild<QPushButton*>(name);
    ASSERT_NE(b, nullptr) << name.toStdString();
    ASSERT_TRUE(b->isVisible() && b->isEnabled()) << name.toStdString();
    QTest::mouseClick(b, Qt::LeftButton);
  }
  [[nodiscard]] std::string storedName(std::int64_t id) const {
    return patientRepository(station_->database()).get(id).data.name;
  }
  [[nodiscard]] QString typedName() const { return find<QLineEdit>(QStringLiteral("nameEdit"))->text(); }
  /// Nothing modal is open (no dialog covers the window, nor the e-stop while a session runs).
  static void expectNoModal() {
    EXPECT_EQ(QApplication::activeModalWidget(), nullptr);
    for (QWidget* w : QApplication::topLevelWidgets())
      if (w->isVisible()) {
        EXPECT_EQ(w->windowModality(), Qt::NonModal) << w->metaObject()->className();
      }
  }
};

TEST_F(UnsavedEditsTest, AnotherScreenAsksAndKeepsThePatientsEditsUntilDiscarded) {
  const std::int64_t id = addPatient("P-1", "Ana Silva");
  enter();
  page()->refresh();
  clickRow(QStringLiteral("P-1"));
  ASSERT_EQ(page()->editor()->patientId(), id);
  type(QStringLiteral("nameEdit"), QStringLiteral("Ana Souza"));
  ASSERT_TRUE(page()->hasUnsavedChanges());

  navigateTo(protocols());
  EXPECT_EQ(window_->currentPage(), page()) << "left the page with unsaved edits";
  EXPECT_EQ(find<QListWidget>(QStringLiteral("navigation"))->currentItem()->text(), page()->title());
  ASSERT_TRUE(banner(page())->isVisible());
  EXPECT_TRUE(
      banner(page())->findChild<QLabel*>(QStringLiteral("unsavedText"))->text().contains(QStringLiteral("P-1")));
  expectNoModal();
  EXPECT_EQ(typedName(), QStringLiteral("Ana Souza"));

  // Keep editing: nothing happens, the edits stay.
  clickIn(page(), QStringLiteral("unsavedCancelButton"));
  EXPECT_FALSE(banner(page())->isVisible());
  EXPECT_EQ(window_->currentPage(), page());
  EXPECT_EQ(typedName(), QStringLiteral("Ana Souza"));

  // Discard: the screen changes, nothing was written.
  navigateTo(protocols());
  ASSERT_TRUE(banner(page())->isVisible());
  clickIn(page(), QStringLiteral("unsavedDiscardButton"));
  EXPECT_EQ(window_->currentPage(), protocols());
  EXPECT_EQ(storedName(id), "Ana Silva");
  EXPECT_FALSE(page()->hasUnsavedChanges());
}

TEST_F(UnsavedEditsTest, AnotherPatientAsksAndSaveStoresTheEditsThenShowsTheChosenOne) {
  const std::int64_t first = addPatient("P-1", "Ana Silva");
  const std::int64_t second = addPatient("P-2", "Bruno Costa");
  enter();
  page()->refresh();
  clickRow(QStringLiteral("P-1"));
  type(QStringLiteral("nameEdit"), QStringLiteral("Ana Souza"));

  clickRow(QStringLiteral("P-2"));
  EXPECT_EQ(page()->editor()->patientId(), first) << "the edited patient was replaced";
  EXPECT_EQ(typedName(), QStringLiteral("Ana Souza"));
  EXPECT_EQ(station_->currentPatient(), first);
  ASSERT_TRUE(banner(page())->isVisible());
  expectNoModal();

  clickIn(page(), QStringLiteral("unsavedSaveButton"));
  EXPECT_EQ(storedName(first), "Ana Souza");
  EXPECT_EQ(page()->editor()->patientId(), second);
  EXPECT_EQ(typedName(), QStringLiteral("Bruno Costa"));
  EXPECT_EQ(station_->currentPatient(), second);
  EXPECT_FALSE(banner(page())->isVisible());
}

TEST_F(UnsavedEditsTest, ARefusedSaveKeepsTheQuestionAndTheEdits) {
  const std::int64_t id = addPatient("P-1", "Ana Silva");
  enter();
  page()->refresh();
  clickRow(QStringLiteral("P-1"));
  type(QStringLiteral("nameEdit"), QString());  // a name is required: the save is refused
  navigateTo(protocols());
  ASSERT_TRUE(banner(page())->isVisible());
  clickIn(page(), QStringLiteral("unsavedSaveButton"));
  EXPECT_TRUE(banner(page())->isVisible());
  EXPECT_EQ(window_->currentPage(), page());
  EXPECT_EQ(storedName(id), "Ana Silva");
  EXPECT_FALSE(message(QStringLiteral("nameError")).isEmpty());
}

TEST_F(UnsavedEditsTest, ANewPatientIsNotDroppedByNewPatientAgain) {
  enter();
  click(QStringLiteral("newPatientButton"));
  type(QStringLiteral("identifierEdit"), QStringLiteral("P-9"));
  type(QStringLiteral("nameEdit"), QStringLiteral("Carla Dias"));
  click(QStringLiteral("newPatientButton"));
  EXPECT_EQ(find<QLineEdit>(QStringLiteral("identifierEdit"))->text(), QStringLiteral("P-9"));
  ASSERT_TRUE(banner(page())->isVisible());
  clickIn(page(), QStringLiteral("unsavedSaveButton"));
  const auto listed = database::patientOverview(station_->database(), database::PatientFilter::All);
  ASSERT_EQ(listed.size(), 1U);
  EXPECT_EQ(listed[0].patient.data.identifier, "P-9");
  EXPECT_TRUE(page()->editor()->isNew()) << "the asked-for new form follows the save";
  EXPECT_TRUE(find<QLineEdit>(QStringLiteral("identifierEdit"))->text().isEmpty());
}

TEST_F(UnsavedEditsTest, LogOffAsksAndDiscardLogsOff) {
  addPatient("P-1", "Ana Silva");
  enter();
  page()->refresh();
  clickRow(QStringLiteral("P-1"));
  type(QStringLiteral("nameEdit"), QStringLiteral("Ana Souza"));
  click(QStringLiteral("logOffButton"));
  EXPECT_TRUE(station_->actor().has_value()) << "logged off over unsaved edits";
  ASSERT_TRUE(banner(page())->isVisible());
  clickIn(page(), QStringLiteral("unsavedDiscardButton"));
  EXPECT_FALSE(station_->actor().has_value());
  EXPECT_TRUE(audit(kDraftDiscardAction).empty()) << "an answered question is no silent loss";
}

TEST_F(UnsavedEditsTest, ANewProtocolAsksBeforeAnotherRowAndBeforeLogOff) {
  station_->logIn(Actor::setupMode());
  ProtocolsPage* p = protocols();
  ASSERT_TRUE(window_->showPage(p));
  const auto& m = *p->model();
  int elbow = -1, other = -1;
  for (int r = 0; r < m.rowCount(); ++r) {
    if (m.entry(r).id == QLatin1String("elbow-gentle-cpm"))
      elbow = r;
    else if (other < 0)
      other = r;
  }
  ASSERT_GE(elbow, 0);
  ASSERT_GE(other, 0);
  p->selectRow(elbow);
  clickIn(p, QStringLiteral("useTemplateButton"));
  ASSERT_EQ(p->draft(), ProtocolsPage::Draft::New);
  EXPECT_FALSE(p->hasUnsavedChanges()) << "an untouched template copy loses nothing";
  auto* id = p->findChild<QLineEdit*>(QStringLiteral("protocolId"));
  id->selectAll();
  QTest::keyClicks(id, QStringLiteral("elbow-for-ana"));
  ASSERT_TRUE(p->hasUnsavedChanges());

  // Another row: the draft stays, the page asks.
  auto* list = p->findChild<QTableView*>(QStringLiteral("protocolList"));
  QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualRect(m.index(other, 0)).center());
  EXPECT_EQ(p->draft(), ProtocolsPage::Draft::New);
  EXPECT_EQ(p->editor()->prescription().id, "elbow-for-ana");
  ASSERT_TRUE(banner(p)->isVisible());
  expectNoModal();
  clickIn(p, QStringLiteral("unsavedCancelButton"));
  EXPECT_EQ(p->editor()->prescription().id, "elbow-for-ana");

  // Log off: asks; Save stores the protocol, then the station logs off.
  click(QStringLiteral("logOffButton"));
  EXPECT_TRUE(station_->actor().has_value());
  ASSERT_TRUE(banner(p)->isVisible());
  clickIn(p, QStringLiteral("unsavedSaveButton"));
  const auto stored = database::ProtocolStore(station_->database()).list();
  ASSERT_EQ(stored.size(), 1U);
  EXPECT_EQ(stored[0].id, "elbow-for-ana");
  EXPECT_FALSE(station_->actor().has_value());
}

TEST_F(UnsavedEditsTest, AutomaticLogOffDiscardsTheEditsAndSaysSoInTheAuditTrail) {
  const std::int64_t id = addPatient("P-1", "Ana Silva");
  enter();
  page()->refresh();
  clickRow(QStringLiteral("P-1"));
  type(QStringLiteral("nameEdit"), QStringLiteral("Ana Souza"));
  auto* monitor = window_->findChild<InactivityMonitor*>();
  ASSERT_NE(monitor, nullptr);
  monitor->setTimeoutMs(50);
  ASSERT_TRUE(waitFor([&] { return !station_->actor().has_value(); }));
  EXPECT_EQ(storedName(id), "Ana Silva");
  const auto rows = audit(kDraftDiscardAction);
  ASSERT_EQ(rows.size(), 1U);
  EXPECT_EQ(rows[0].subject, "patient:P-1");
  EXPECT_NE(rows[0].details.find("automatic log-off"), std::string::npos) << rows[0].details;
  // The next therapist finds no one's draft.
  station_->logIn(Actor::setupMode());
  EXPECT_FALSE(page()->hasUnsavedChanges());
  EXPECT_NE(typedName(), QStringLiteral("Ana Souza"));
}

TEST_F(UnsavedEditsTest, ALanguageSwitchIsNoEdit) {
  addPatient("P-1", "Ana Silva");
  enter();
  page()->refresh();
  clickRow(QStringLiteral("P-1"));
  ASSERT_FALSE(page()->hasUnsavedChanges());
  StationSettings s = station_->settings();
  s.language = QStringLiteral("fr");
  station_->setSettings(s);
  station_->applyLanguage();
  EXPECT_FALSE(page()->hasUnsavedChanges()) << "the combos' texts changed, not the form";
  s.language = QStringLiteral("en");
  station_->setSettings(s);
  station_->applyLanguage();
}

}  // namespace
}  // namespace ulel::app::testing
