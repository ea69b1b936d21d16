#pragma once
// What the session screen's tests share: a clinic on the scratch database (a therapist account
// logged in, a patient with a prescribed range, a short and a long elbow protocol, seeded through
// the repositories), the session page shown in lockstep, and readers of what the database stored.
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <algorithm>
#include <string>
#include <vector>

#include "access/access_control.hpp"
#include "gui/session/session_page.hpp"
#include "gui_fixture.hpp"
#include "ulel/angles.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/database/sessions.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/protocols/protocol_file.hpp"

namespace ulel::app::testing {

class SessionGuiTest : public GuiTest {
 protected:
  static constexpr const char* kPassword = "correct horse battery";

  void SetUp() override {
    GuiTest::SetUp();
    auto& db = station_->database();
    AccessControl access(db, database::PasswordCost::Minimum);
    (void)access.addAccount(Actor::setupMode(), {"admin", "Admin", kPassword, database::Role::Admin});
    const Actor admin = access.login("admin", kPassword);
    therapist_id_ = access.addAccount(admin, {"anna", "Anna Martin", kPassword, database::Role::Therapist});
    database::PatientData p;
    p.identifier = "P-1";
    p.name = "Jane Doe";
    p.height_m = 1.70;
    p.mass_kg = 68.0;
    p.prescribed_range[1] = database::JointRange{degToRad(20.0), degToRad(95.0)};
    patient_id_ = database::PatientRepository(db).add(p);
    p.identifier = "P-2";
    p.name = "John Narrow";
    p.prescribed_range[1] = database::JointRange{degToRad(40.0), degToRad(70.0)};
    narrow_patient_id_ = database::PatientRepository(db).add(p);
    addElbowProtocol("short", 1);  // ~14 s of session time
    addElbowProtocol("long", 20);  // ~170 s: time to press buttons mid-exercise
    station_->logIn(access.login("anna", kPassword));
    page_ = nullptr;
    for (StationPage* pg : window_->pages())
      if (auto* s = qobject_cast<SessionPage*>(pg)) page_ = s;
    ASSERT_NE(page_, nullptr);
    page_->setClockMode(session::ClockMode::Lockstep);
    ASSERT_TRUE(window_->showPage(page_));
    page_->activated();
  }

  void addElbowProtocol(const std::string& id, int repetitions) {
    protocols::Prescription pr;
    pr.id = id;
    pr.name = "Elbow " + id;
    protocols::JointMotion m;
    m.min_rad = degToRad(30.0);
    m.max_rad = degToRad(80.0);
    m.period_s = 8.0;
    pr.joints[1] = m;
    pr.repetitions = repetitions;
    pr.rest_pose_rad = Vec3(degToRad(10.0), degToRad(30.0), 0.0);  // the CLI's default
    database::ProtocolStore(station_->database()).add(id, pr.name, protocols::serializeProtocol(pr));
  }

  /// Chooses the patient and protocol in the page's combo boxes and waits for the pre-check.
  void choose(std::int64_t patient_id, const QString& protocol) {
    auto* patient = find<QComboBox>(QStringLiteral("sessionPatient"));
    auto* proto = find<QComboBox>(QStringLiteral("sessionProtocol"));
    ASSERT_NE(patient, nullptr);
    ASSERT_NE(proto, nullptr);
    const int pi = patient->findData(QVariant::fromValue<qlonglong>(patient_id));
    ASSERT_GE(pi, 0);
    patient->setCurrentIndex(pi);
    const int qi = proto->findData(protocol);
    ASSERT_GE(qi, 0);
    proto->setCurrentIndex(qi);
    ASSERT_TRUE(waitFor([this] { return !page_->databaseCheckRunning(); }));
  }
  QPushButton* button(const char* name) const { return find<QPushButton>(QString::fromLatin1(name)); }
  /// Starts through the Start button once the pre-check allows it.
  void startSession() {
    ASSERT_TRUE(waitFor([this] { return button("sessionStart")->isEnabled(); }))
        << "pre-check: " << page_->preCheck().range.text.toStdString();
    QTest::mouseClick(button("sessionStart"), Qt::LeftButton);
    // The station's robot starts up on a worker thread (SessionPage::robotStarting()); the simulated arm at once.
    ASSERT_TRUE(waitFor([this] { return !page_->robotStarting(); }));
    ASSERT_NE(page_->service(), nullptr) << find<QLabel>(QStringLiteral("sessionMessage"))->text().toStdString();
  }
  bool waitForPhase(session::Phase phase, int timeout_ms = 120000) {
    return waitFor([&] { return page_->service() == nullptr || page_->service()->phase() == phase; }, timeout_ms) &&
           page_->service() != nullptr;
  }
  bool waitForOutcome(int timeout_ms = 120000) {
    return waitFor([this] { return page_->outcome().has_value() && page_->service() == nullptr; }, timeout_ms);
  }

  long long count(const std::string& sql) const {
    database::Statement q(station_->database(), sql);
    return q.step() ? q.columnInt64(0) : -1;
  }
  std::vector<std::string> auditActions(std::int64_t session_id) const {
    std::vector<std::string> actions;
    for (const auto& e : database::AuditLog(station_->database()).list()) {
      if (e.subject != "session:" + std::to_string(session_id)) continue;
      EXPECT_EQ(e.therapist_id, therapist_id_) << e.action;
      actions.push_back(e.action);
    }
    return actions;
  }
  static bool contains(const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  }

  SessionPage* page_ = nullptr;
  std::int64_t therapist_id_ = 0, patient_id_ = 0, narrow_patient_id_ = 0;
};

}  // namespace ulel::app::testing
