#pragma once
// What the review page's tests share: a patient with a few short lockstep sessions run through
// app::SessionService (as the session screen runs them), spread over different days, and the
// review page opened on that patient.
#include <QDateTime>
#include <QFileDialog>
#include <QProcess>
#include <QPushButton>
#include <QTest>
#include <chrono>
#include <string>
#include <vector>

#include "gui/review/review_page.hpp"
#include "gui/review/sessions_table_model.hpp"
#include "gui_fixture.hpp"
#include "session/session_service.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/database/sessions.hpp"

namespace ulel::app::testing {

class ReviewTest : public GuiTest {
 protected:
  static constexpr const char* kName = "Élodie Marchand-Test";

  void SetUp() override {
    GuiTest::SetUp();
    station_->logIn(Actor::setupMode());
  }

  /// The patient (notes included) and a short elbow protocol.
  std::int64_t seedPatient() {
    database::PatientData p;
    p.identifier = "R-1";
    p.name = kName;
    p.height_m = 1.65;
    p.mass_kg = 62.0;
    p.notes = "Left hemiparesis since March.\nTolerates the full elbow range.";
    patient_id_ = database::PatientRepository(station_->database()).add(p);
    database::ProtocolStore(station_->database())
        .add("short-elbow", "Short elbow",
             R"({"format": "ulel-protocol", "version": 1, "id": "short-elbow", "name": "Short elbow",
                 "mode": "sequential", "joints": {"elbow": {"min_deg": 30, "max_deg": 80, "period_s": 8}},
                 "repetitions": 1, "sets": 1, "controller": "aitsmc", "observer": "smo",
                 "rest_pose_deg": [10, 30, 0]})");
    return patient_id_;
  }

  /// n lockstep sessions; session i gets a stiffer simulated arm (so the numbers differ) and is
  /// dated n - i days ago (09:30 UTC).
  void runSessions(int n) {
    for (int i = 0; i < n; ++i) {
      SessionRequest r;
      r.patient_identifier = "R-1";
      r.protocol_id = "short-elbow";
      r.clock = session::ClockMode::Lockstep;
      SimulatedArmBackend arm;
      arm.spasticity_gain_Nmsprad = 0.4 * i;
      arm.seed = static_cast<std::uint64_t>(i + 1);
      r.backend = arm;
      SessionService service(station_->database(), *station_->actor(), r);
      ASSERT_EQ(service.start(), session::CommandRefusal::None);
      ASSERT_TRUE(service.waitUntilEnded(std::chrono::seconds(120)));
      const auto outcome = service.finish();
      const QDateTime day = QDateTime(QDate::currentDate().addDays(i - n), QTime(9, 30), Qt::UTC);
      station_->database().execute("UPDATE sessions SET started_at = '" + day.toString(Qt::ISODate).toStdString() +
                                   "' WHERE id = " + std::to_string(outcome.session_id));
      session_ids_.push_back(outcome.session_id);
    }
  }

  /// The review page, shown on the patient, once its trends are on screen.
  ReviewPage* openReview() {
    auto* page = find<ReviewPage>(QStringLiteral("review"));
    if (page == nullptr) return nullptr;
    bool shown = false;
    QObject::connect(page, &ReviewPage::trendsShown, page, [&shown] { shown = true; });
    station_->setCurrentPatient(patient_id_);
    EXPECT_TRUE(window_->showPage(page));
    EXPECT_TRUE(waitFor([&] { return shown; }));
    QObject::disconnect(page, &ReviewPage::trendsShown, page, nullptr);
    return page;
  }

  [[nodiscard]] std::vector<database::SessionRecord> stored() const {
    return database::SessionRepository(station_->database()).listByPatient(patient_id_);
  }

  /// Presses `button`, fills the file dialog it opens with `path` and accepts it; waits for the export.
  bool exportThroughDialog(ReviewPage* page, const QString& button, const QString& dialog_name, const QString& path,
                           bool* ok = nullptr) {
    bool finished = false;
    bool result = false;
    const auto c = QObject::connect(page, &ReviewPage::exportFinished, page, [&](bool success, const QString&) {
      finished = true;
      result = success;
    });
    auto* b = find<QPushButton>(button);
    if (b == nullptr) return false;
    EXPECT_TRUE(b->isEnabled());
    QTest::mouseClick(b, Qt::LeftButton);
    auto* dialog = page->findChild<QFileDialog*>(dialog_name);
    EXPECT_NE(dialog, nullptr) << "no file dialog " << dialog_name.toStdString();
    if (dialog == nullptr) return false;
    dialog->selectFile(path);
    // The "Save" button's slot (QFileDialog::accept() is protected; the button calls it).
    QMetaObject::invokeMethod(dialog, "accept", Qt::DirectConnection);
    const bool waited = waitFor([&] { return finished; });
    QObject::disconnect(c);
    if (ok != nullptr) *ok = result;
    return waited && result;
  }

  /// pdftotext (poppler) of the file, layout kept.
  static QString pdfText(const QString& pdf) {
    QProcess p;
    p.start(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
    if (!p.waitForFinished(60000) || p.exitCode() != 0) return {};
    return QString::fromUtf8(p.readAllStandardOutput());
  }

  std::int64_t patient_id_ = 0;
  std::vector<std::int64_t> session_ids_;
};

}  // namespace ulel::app::testing
