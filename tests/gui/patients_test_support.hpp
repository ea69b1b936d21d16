#pragma once
// Helpers of the patients screen's tests: the page, its widgets, typing into them as a
// therapist does, seeding patients and sessions, and reading the audit trail.
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableView>
#include <QTest>
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "gui/patients/patients_page.hpp"
#include "gui_fixture.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/patients.hpp"

#include <QProcess>
#include <QProcessEnvironment>
#include "patients/patient_identifier.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/database/sessions.hpp"

namespace ulel::app::testing {

class PatientsTest : public GuiTest {
 protected:
  /// Logs in (setup mode unless an actor is given) and shows the patients page.
  void enter(std::optional<Actor> actor = std::nullopt);
  [[nodiscard]] PatientsPage* page() const;
  [[nodiscard]] QTableView* table() const { return find<QTableView>(QStringLiteral("patientTable")); }
  /// Replaces the field's text by typing (QTest::keyClicks), as a therapist would.
  void type(const QString& edit_name, const QString& text) const;
  void click(const QString& button_name) const;
  /// Picks the combo box entry whose text is `text`.
  void choose(const QString& combo_name, const QString& text) const;
  /// Clicks the row of the table (as shown) whose first column starts with `identifier`.
  void clickRow(const QString& identifier) const;
  /// The identifiers as the table shows them, top to bottom.
  [[nodiscard]] QStringList shownColumn(int column) const;
  /// A field's inline message ("" while hidden).
  [[nodiscard]] QString message(const QString& label_name) const;

  std::int64_t addPatient(const std::string& identifier, const std::string& name) const;
  /// A session of `patient` with status `status` started at `started_at`, with the RTE per joint.
  void addSession(std::int64_t patient, const std::string& started_at, const std::string& status,
                  const std::array<std::optional<double>, kJoints>& rte,
                  const std::array<std::optional<double>, kJoints>& mcv_Nm = {}) const;
  [[nodiscard]] std::vector<database::AuditEntry> audit(const std::string& action) const;
  /// Runs the `ulel` CLI on a scratch database in this test's directory; returns its stderr.
  [[nodiscard]] QString cliError(const QStringList& args) const;
};

inline void PatientsTest::enter(std::optional<Actor> actor) {
  station_->logIn(actor ? *actor : Actor::setupMode());
  ASSERT_TRUE(window_->showPage(0));
  ASSERT_EQ(window_->currentPage(), page());
}

inline PatientsPage* PatientsTest::page() const {
  for (StationPage* p : window_->pages())
    if (auto* patients = qobject_cast<PatientsPage*>(p)) return patients;
  throw std::runtime_error("the station window has no patients page");
}

inline void PatientsTest::type(const QString& edit_name, const QString& text) const {
  auto* e = find<QLineEdit>(edit_name);
  ASSERT_NE(e, nullptr);
  ASSERT_TRUE(e->isVisible()) << edit_name.toStdString();
  e->setFocus();
  e->selectAll();
  QTest::keyClick(e, Qt::Key_Backspace);
  QTest::keyClicks(e, text);
  ASSERT_EQ(e->text(), text);
}

inline void PatientsTest::click(const QString& button_name) const {
  auto* b = find<QPushButton>(button_name);
  ASSERT_NE(b, nullptr);
  ASSERT_TRUE(b->isVisible() && b->isEnabled()) << button_name.toStdString();
  QTest::mouseClick(b, Qt::LeftButton);
}

inline void PatientsTest::choose(const QString& combo_name, const QString& text) const {
  auto* c = find<QComboBox>(combo_name);
  ASSERT_NE(c, nullptr);
  const int i = c->findText(text);
  ASSERT_GE(i, 0) << text.toStdString();
  c->setCurrentIndex(i);
}

inline void PatientsTest::clickRow(const QString& identifier) const {
  QTableView* t = table();
  for (int row = 0; row < t->model()->rowCount(); ++row) {
    const QModelIndex index = t->model()->index(row, 0);
    if (!index.data().toString().startsWith(identifier)) continue;
    t->scrollTo(index);
    QTest::mouseClick(t->viewport(), Qt::LeftButton, {}, t->visualRect(index).center());
    return;
  }
  ADD_FAILURE() << "no row " << identifier.toStdString();
}

inline QStringList PatientsTest::shownColumn(int column) const {
  QStringList out;
  QTableView* t = table();
  for (int row = 0; row < t->model()->rowCount(); ++row) out << t->model()->index(row, column).data().toString();
  return out;
}

inline QString PatientsTest::message(const QString& label_name) const {
  auto* l = find<QLabel>(label_name);
  if (l == nullptr || !l->isVisible()) return {};
  return l->text();
}

inline std::int64_t PatientsTest::addPatient(const std::string& identifier, const std::string& name) const {
  database::PatientData d;
  d.identifier = identifier;
  d.name = name;
  return patientRepository(station_->database()).add(d);
}

inline void PatientsTest::addSession(std::int64_t patient, const std::string& started_at, const std::string& status,
                                     const std::array<std::optional<double>, kJoints>& rte,
                                     const std::array<std::optional<double>, kJoints>& mcv_Nm) const {
  database::Database& db = station_->database();
  database::ProtocolStore protocols(db);
  if (protocols.list().empty())
    protocols.add("elbow-v1", "Elbow flexion", R"({"id":"elbow-v1","phases":[{"kind":"exercise","duration_s":60}]})");
  database::NewSession s;
  s.patient_id = patient;
  s.protocol_id = "elbow-v1";
  s.controller = "computed-torque";
  s.observer = "momentum";
  s.started_at = started_at;
  database::SessionRepository sessions(db);
  const std::int64_t id = sessions.create(s);
  for (int j = 0; j < kJoints; ++j) {
    if (!rte[static_cast<std::size_t>(j)] && !mcv_Nm[static_cast<std::size_t>(j)]) continue;
    database::JointResult r;
    r.rte_percent = rte[static_cast<std::size_t>(j)];
    r.mcv_Nm = mcv_Nm[static_cast<std::size_t>(j)];
    sessions.saveJointResult(id, j, r);
  }
  db.execute("UPDATE sessions SET status = '" + status + "' WHERE id = " + std::to_string(id));
}

inline std::vector<database::AuditEntry> PatientsTest::audit(const std::string& action) const {
  std::vector<database::AuditEntry> out;
  for (auto& e : database::AuditLog(station_->database()).list())
    if (e.action == action) out.push_back(std::move(e));
  return out;
}

inline QString PatientsTest::cliError(const QStringList& args) const {
  QProcess cli;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert(QStringLiteral("LANG"), QStringLiteral("C"));
  env.insert(QStringLiteral("LC_ALL"), QStringLiteral("C"));
  cli.setProcessEnvironment(env);
  cli.start(QStringLiteral(ULEL_EXECUTABLE),
            QStringList{QStringLiteral("patient"), QStringLiteral("add"), QStringLiteral("--db"),
                        dir_.filePath(QStringLiteral("cli.db"))} +
                args);
  EXPECT_TRUE(cli.waitForFinished(60000));
  EXPECT_EQ(cli.exitCode(), 2) << "the CLI accepted what the form refused";
  return QString::fromUtf8(cli.readAllStandardError());
}

}  // namespace ulel::app::testing
