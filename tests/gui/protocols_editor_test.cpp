// The protocols screen's editor: a protocol made from a template through the real widgets is
// stored as the CLI stores it; a field beyond the device's range is marked with the CLI's message
// and the save is refused; the preview plots the protocols library's own trajectory.
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QPushButton>
#include <QSpinBox>
#include <algorithm>

#include "protocols_test_support.hpp"
#include "ulel/angles.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/protocols/trajectory.hpp"
#include "ulel/protocols/validation.hpp"

namespace ulel::app::testing {
namespace {

int auditCount(database::Database& db, const std::string& action) {
  int n = 0;
  for (const auto& e : database::AuditLog(db).list())
    if (e.action == action) ++n;
  return n;
}

TEST_F(ProtocolsPageTest, ListsTheEmbeddedTemplatesAsShipped) {
  for (const char* file :
       {"elbow-gentle-cpm.json", "sequential-shoulder-elbow-wrist.json", "simultaneous-thesis-like.json"}) {
    const protocols::Prescription shipped = example(file);
    const int r = row(QString::fromStdString(shipped.id), ProtocolListModel::Kind::Template);
    ASSERT_GE(r, 0) << file;
    ASSERT_NE(page_->model()->templateAt(r), nullptr);
    EXPECT_EQ(page_->model()->templateAt(r)->prescription, shipped) << file;
  }
}

TEST_F(ProtocolsPageTest, AProtocolMadeFromATemplateThroughTheWidgetsIsStoredWithEveryField) {
  newFromTemplate(QStringLiteral("elbow-gentle-cpm"));
  auto* id = find<QLineEdit>(QStringLiteral("protocolId"));
  ASSERT_NE(id, nullptr);
  id->selectAll();
  QTest::keyClicks(id, QStringLiteral("elbow-for-ana"));
  auto* reps = find<QSpinBox>(QStringLiteral("repetitions"));
  reps->selectAll();
  QTest::keyClicks(reps, QStringLiteral("6"));
  find<SiSpinBox>(QStringLiteral("max_elbow"))->setValue(80.0);          // degrees in the UI
  find<SiSpinBox>(QStringLiteral("ramp_out_maxSpeed"))->setValue(12.0);  // °/s
  click(QStringLiteral("protocolSaveButton"));

  const auto stored = database::ProtocolStore(station_->database()).list();
  ASSERT_EQ(stored.size(), 1U) << statusText().toStdString();
  EXPECT_EQ(stored[0].id, "elbow-for-ana");
  const protocols::Prescription saved = protocols::parseProtocol(stored[0].document_json);
  // What was asked: the template, with the four changes, in SI.
  protocols::Prescription expected = example("elbow-gentle-cpm.json");
  expected.id = "elbow-for-ana";
  expected.repetitions = 6;
  ASSERT_TRUE(saved.joints[1].has_value());
  EXPECT_NEAR(saved.joints[1]->max_rad, 80.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(saved.ramp_out.max_speed_radps, 12.0 * M_PI / 180.0, 1e-12);
  expected.joints[1]->max_rad = saved.joints[1]->max_rad;
  expected.ramp_out.max_speed_radps = saved.ramp_out.max_speed_radps;
  EXPECT_EQ(saved, expected);  // every other field unchanged by the editor (exact template values)
  // Stored as `ulel protocol add` stores it: the serialised prescription, audited.
  EXPECT_EQ(stored[0].document_json, protocols::serializeProtocol(saved));
  EXPECT_EQ(auditCount(station_->database(), database::audit_action::kProtocolCreate), 1);
  // The list shows it, selected, read-only.
  EXPECT_GE(row(QStringLiteral("elbow-for-ana"), ProtocolListModel::Kind::Stored), 0);
  EXPECT_EQ(page_->draft(), ProtocolsPage::Draft::Stored);
  EXPECT_FALSE(find<QLineEdit>(QStringLiteral("protocolId"))->isEnabled());
}

TEST_F(ProtocolsPageTest, ARangeBeyondTheDeviceIsMarkedWithTheCliMessageAndTheSaveIsRefused) {
  newFromTemplate(QStringLiteral("elbow-gentle-cpm"));
  auto* max = find<SiSpinBox>(QStringLiteral("max_elbow"));
  max->setValue(120.0);  // the elbow's switch is at 110°, less the 5° margin: 105°
  const QString shown = page_->editor()->issueText("joints.elbow.max_rad");
  // The CLI's own sentence (the validation's English message, which the CLI prints in English).
  std::string cli;
  for (const auto& i : protocols::validate(page_->editor()->prescription(), model::defaultDeviceConfig()))
    if (i.field == "joints.elbow.max_rad") cli = i.message;
  ASSERT_FALSE(cli.empty());
  EXPECT_TRUE(shown.contains(QString::fromStdString(cli))) << shown.toStdString() << " / " << cli;
  EXPECT_TRUE(shown.contains(QStringLiteral("above the device limit 105.0°"))) << shown.toStdString();
  auto* message = find<QLabel>(QStringLiteral("issue:joints.elbow.max_rad"));
  ASSERT_NE(message, nullptr);
  EXPECT_TRUE(message->isVisible());
  EXPECT_FALSE(max->styleSheet().isEmpty());  // the input itself is marked
  // Only that field: the minimum is fine.
  EXPECT_TRUE(page_->editor()->issueText("joints.elbow.min_rad").isEmpty());
  EXPECT_FALSE(find<QLabel>(QStringLiteral("issue:joints.elbow.min_rad"))->isVisible());

  click(QStringLiteral("protocolSaveButton"));
  EXPECT_TRUE(statusText().contains(QString::fromStdString(cli))) << statusText().toStdString();
  EXPECT_TRUE(database::ProtocolStore(station_->database()).list().empty());
  EXPECT_EQ(auditCount(station_->database(), database::audit_action::kProtocolCreate), 0);
  EXPECT_EQ(page_->draft(), ProtocolsPage::Draft::New);  // the draft stays, to be corrected

  max->setValue(100.0);  // back inside: the mark goes, the save works
  EXPECT_TRUE(page_->editor()->issueText("joints.elbow.max_rad").isEmpty());
  EXPECT_FALSE(message->isVisible());
  click(QStringLiteral("protocolSaveButton"));
  EXPECT_EQ(database::ProtocolStore(station_->database()).list().size(), 1U);
}

TEST_F(ProtocolsPageTest, ASpeedBeyondTheClinicalCapIsMarkedOnThePace) {
  newFromTemplate(QStringLiteral("elbow-gentle-cpm"));
  find<SiSpinBox>(QStringLiteral("period_elbow"))->setValue(3.0);  // 3.75 x 60° / 3 s = 75°/s > 45°/s
  const QString shown = page_->editor()->issueText("joints.elbow.period_s");
  EXPECT_TRUE(shown.contains(QStringLiteral("exceeds the clinical cap 45.0°/s"))) << shown.toStdString();
}

TEST_F(ProtocolsPageTest, APatientsPrescribedRangeIsMarkedAsAWarningAndTheSaveStillWorks) {
  database::PatientData d;
  d.identifier = "P-7";
  d.name = "Ana Example";
  d.prescribed_range[1] = database::JointRange{degToRad(40.0), degToRad(80.0)};
  const std::int64_t patient = database::PatientRepository(station_->database()).add(d);
  station_->setCurrentPatient(patient);
  newFromTemplate(QStringLiteral("elbow-gentle-cpm"));  // elbow 30° to 90°
  EXPECT_TRUE(page_->editor()
                  ->issueText("joints.elbow.min_rad")
                  .contains(QStringLiteral("below the patient's prescribed minimum 40.0°")))
      << page_->editor()->issueText("joints.elbow.min_rad").toStdString();
  EXPECT_TRUE(page_->editor()
                  ->issueText("joints.elbow.max_rad")
                  .contains(QStringLiteral("above the patient's prescribed maximum 80.0°")));
  // Protocols are not per patient: the device accepts it, so it is stored (the patient's range is
  // enforced when it is assigned to that patient or run for them).
  click(QStringLiteral("protocolSaveButton"));
  EXPECT_EQ(database::ProtocolStore(station_->database()).list().size(), 1U) << statusText().toStdString();
}

TEST_F(ProtocolsPageTest, ThePreviewPlotsTheLibrarysTrajectoryOverTheWholeSession) {
  const protocols::Prescription p = example("simultaneous-thesis-like.json");
  clickRow(row(QString::fromStdString(p.id), ProtocolListModel::Kind::Template));
  // The reference: the library's trajectory from the rest pose, on the default device.
  const protocols::ProtocolTrajectory traj(p, p.rest_pose_rad, model::defaultDeviceConfig());
  ProtocolPreview* preview = page_->preview();
  EXPECT_DOUBLE_EQ(preview->duration_s(), traj.duration());
  for (int j = 0; j < kJoints; ++j) {
    const QLineSeries* q = preview->positionSeries(j);
    const QLineSeries* v = preview->speedSeries(j);
    ASSERT_GE(q->count(), ProtocolPreview::kMinPoints);
    ASSERT_EQ(q->count(), v->count());
    EXPECT_DOUBLE_EQ(q->at(0).x(), 0.0);
    EXPECT_DOUBLE_EQ(q->at(q->count() - 1).x(), traj.duration());
    for (int k : {0, q->count() / 7, q->count() / 3, q->count() / 2, (4 * q->count()) / 5, q->count() - 1}) {
      const auto s = traj.sample(q->at(k).x());
      EXPECT_NEAR(q->at(k).y(), s.q_rad[j] * 180.0 / M_PI, 1e-9) << "joint " << j << " point " << k;
      EXPECT_NEAR(v->at(k).y(), s.dq_radps[j] * 180.0 / M_PI, 1e-9) << "joint " << j << " point " << k;
    }
    // Independent of the generator: the session starts and ends at rest at the rest pose, and the
    // exercise spans the prescribed range (centre ± amplitude), never beyond it.
    const double rest_deg = p.rest_pose_rad[j] * 180.0 / M_PI;
    EXPECT_NEAR(q->at(0).y(), rest_deg, 1e-9);
    EXPECT_NEAR(q->at(q->count() - 1).y(), rest_deg, 1e-9);
    EXPECT_NEAR(v->at(0).y(), 0.0, 1e-9);
    double lo = 1e9, hi = -1e9;
    for (int k = 0; k < q->count(); ++k) {
      const double t = q->at(k).x();
      if (t < traj.rampInEnd_s() || t > traj.exerciseEnd_s()) continue;
      lo = std::min(lo, q->at(k).y());
      hi = std::max(hi, q->at(k).y());
    }
    const double min_deg = p.joints[static_cast<size_t>(j)]->min_rad * 180.0 / M_PI;
    const double max_deg = p.joints[static_cast<size_t>(j)]->max_rad * 180.0 / M_PI;
    EXPECT_GE(lo, min_deg - 1e-9);
    EXPECT_LE(hi, max_deg + 1e-9);
    EXPECT_NEAR(lo, min_deg, 0.05) << "joint " << j;  // sampled near the turning points, where q is flat
    EXPECT_NEAR(hi, max_deg, 0.05) << "joint " << j;
  }
}

TEST_F(ProtocolsPageTest, ThePreviewFollowsTheFieldsAsTheyChange) {
  newFromTemplate(QStringLiteral("elbow-gentle-cpm"));
  const auto peak = [this] {
    const QLineSeries* q = page_->preview()->positionSeries(1);
    double hi = -1e9;
    for (int k = 0; k < q->count(); ++k) hi = std::max(hi, q->at(k).y());
    return hi;
  };
  EXPECT_NEAR(peak(), 90.0, 0.05);
  find<SiSpinBox>(QStringLiteral("max_elbow"))->setValue(75.0);
  EXPECT_NEAR(peak(), 75.0, 0.05);
  const double before = page_->preview()->duration_s();
  auto* sets = find<QSpinBox>(QStringLiteral("sets"));
  sets->setValue(3);  // one more set of 10 x 12 s and one more 30 s rest
  EXPECT_NEAR(page_->preview()->duration_s() - before, 10 * 12.0 + 30.0, 1e-6);
  // Refused by the device: no curve of it (the last accepted one stays, faded), and the preview says why.
  EXPECT_FALSE(page_->preview()->stale());
  find<SiSpinBox>(QStringLiteral("max_elbow"))->setValue(150.0);
  EXPECT_TRUE(page_->preview()->stale());
  EXPECT_NEAR(peak(), 75.0, 0.05);
  EXPECT_TRUE(
      find<QLabel>(QStringLiteral("previewSummary"))->text().contains(QStringLiteral("above the device limit")));
  find<SiSpinBox>(QStringLiteral("max_elbow"))->setValue(85.0);
  EXPECT_FALSE(page_->preview()->stale());
  EXPECT_NEAR(peak(), 85.0, 0.05);
}

}  // namespace
}  // namespace ulel::app::testing
