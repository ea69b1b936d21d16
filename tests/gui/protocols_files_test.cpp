// The protocols screen's files and assignments: JSON import (a malformed file is refused with a
// clear message and nothing changes), export (the file is the stored JSON), and protocols assigned
// to the current patient (stored, audited, refused outside the patient's range).
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>

#include "protocols/protocol_service.hpp"
#include "protocols_test_support.hpp"
#include "ulel/angles.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/protocol_assignments.hpp"
#include "ulel/database/protocols_store.hpp"

namespace ulel::app::testing {
namespace {

void writeFile(const QString& path, const std::string& text) {
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(text.data(), static_cast<qint64>(text.size()));
}

QByteArray readFile(const QString& path) {
  QFile f(path);
  EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
  return f.readAll();
}

std::int64_t addPatient(database::Database& db, double elbow_min_deg, double elbow_max_deg) {
  database::PatientData d;
  d.identifier = "P-1";
  d.name = "Ana Example";
  d.prescribed_range[1] = database::JointRange{degToRad(elbow_min_deg), degToRad(elbow_max_deg)};
  return database::PatientRepository(db).add(d);
}

TEST_F(ProtocolsPageTest, AMalformedFileIsRefusedClearlyAndNothingChanges) {
  const int rows = page_->model()->rowCount();
  const std::int64_t audit_rows = database::AuditLog(station_->database()).verify().entries;
  const QString bad = dir_.filePath(QStringLiteral("bad.json"));
  writeFile(bad, "{\"format\": \"ulel-protocol\", \"version\": 1, \"id\": ");
  click(QStringLiteral("importButton"));
  answerFileDialog(QStringLiteral("importDialog"), bad);
  EXPECT_TRUE(statusText().contains(QStringLiteral("Not imported"))) << statusText().toStdString();
  EXPECT_TRUE(statusText().contains(QStringLiteral("malformed JSON"))) << statusText().toStdString();
  EXPECT_TRUE(statusText().contains(bad)) << statusText().toStdString();  // which file

  // A well-formed file with a misspelt field: the field is named.
  std::string typo = exampleText("elbow-gentle-cpm.json");
  typo.insert(typo.find("\"repetitions\""), "\"repetitons\": 3, ");
  const QString typo_path = dir_.filePath(QStringLiteral("typo.json"));
  writeFile(typo_path, typo);
  click(QStringLiteral("importButton"));
  answerFileDialog(QStringLiteral("importDialog"), typo_path);
  EXPECT_TRUE(statusText().contains(QStringLiteral("unknown field 'repetitons'"))) << statusText().toStdString();

  EXPECT_TRUE(database::ProtocolStore(station_->database()).list().empty());
  EXPECT_EQ(page_->model()->rowCount(), rows);
  EXPECT_EQ(database::AuditLog(station_->database()).verify().entries, audit_rows);
}

TEST_F(ProtocolsPageTest, AnImportedFileIsStoredAndAnExportedOneEqualsTheStoredJson) {
  const QString path =
      QString::fromStdString(std::string(ULEL_SOURCE_DIR) + "/protocols/examples/sequential-shoulder-elbow-wrist.json");
  click(QStringLiteral("importButton"));
  answerFileDialog(QStringLiteral("importDialog"), path);
  const auto stored = database::ProtocolStore(station_->database()).list();
  ASSERT_EQ(stored.size(), 1U) << statusText().toStdString();
  EXPECT_EQ(protocols::parseProtocol(stored[0].document_json), example("sequential-shoulder-elbow-wrist.json"));
  EXPECT_EQ(database::AuditLog(station_->database()).recent(1).at(0).action, database::audit_action::kProtocolImport);
  // The imported protocol is the one shown.
  EXPECT_EQ(page_->draft(), ProtocolsPage::Draft::Stored);

  const QString out = dir_.filePath(QStringLiteral("exported.json"));
  click(QStringLiteral("exportButton"));
  answerFileDialog(QStringLiteral("exportDialog"), out);
  EXPECT_EQ(readFile(out).toStdString(), stored[0].document_json) << statusText().toStdString();
  const auto last = database::AuditLog(station_->database()).recent(1).at(0);
  EXPECT_EQ(last.action, database::audit_action::kProtocolExport);
  EXPECT_EQ(last.subject, "protocol:" + stored[0].id);
}

TEST_F(ProtocolsPageTest, ASelectedProtocolIsAssignedToTheCurrentPatientAndShownThere) {
  const std::int64_t patient = addPatient(station_->database(), 20.0, 100.0);
  ProtocolService(station_->database(), station_->access()).add(Actor::setupMode(), example("elbow-gentle-cpm.json"));
  page_->activated();
  EXPECT_FALSE(find<QPushButton>(QStringLiteral("assignButton"))->isEnabled());  // no patient chosen yet
  station_->setCurrentPatient(patient);
  EXPECT_TRUE(find<QLabel>(QStringLiteral("patientLabel"))->text().contains(QStringLiteral("P-1")));
  clickRow(row(QStringLiteral("elbow-gentle-cpm"), ProtocolListModel::Kind::Stored));
  click(QStringLiteral("assignButton"));

  const auto a = database::ProtocolAssignmentRepository(station_->database()).forPatient(patient);
  ASSERT_EQ(a.size(), 1U) << statusText().toStdString();
  EXPECT_EQ(a[0].protocol_id, "elbow-gentle-cpm");
  EXPECT_FALSE(a[0].assigned_by.has_value());  // setup mode
  auto* list = find<QListWidget>(QStringLiteral("assignedList"));
  ASSERT_EQ(list->count(), 1);
  EXPECT_TRUE(list->item(0)->text().contains(QStringLiteral("elbow-gentle-cpm")));
  EXPECT_EQ(database::AuditLog(station_->database()).recent(1).at(0).action, database::audit_action::kProtocolAssign);

  list->setCurrentRow(0);
  click(QStringLiteral("unassignButton"));
  EXPECT_TRUE(database::ProtocolAssignmentRepository(station_->database()).forPatient(patient).empty());
  EXPECT_EQ(list->count(), 0);
}

TEST_F(ProtocolsPageTest, AProtocolOutsideThePatientsRangeIsNotAssigned) {
  const std::int64_t patient = addPatient(station_->database(), 40.0, 80.0);  // the template: 30° to 90°
  ProtocolService(station_->database(), station_->access()).add(Actor::setupMode(), example("elbow-gentle-cpm.json"));
  page_->activated();
  station_->setCurrentPatient(patient);
  clickRow(row(QStringLiteral("elbow-gentle-cpm"), ProtocolListModel::Kind::Stored));
  click(QStringLiteral("assignButton"));
  EXPECT_TRUE(statusText().contains(QStringLiteral("below the patient's prescribed minimum 40.0°")))
      << statusText().toStdString();
  EXPECT_TRUE(database::ProtocolAssignmentRepository(station_->database()).forPatient(patient).empty());
}

TEST_F(ProtocolsPageTest, NobodyLoggedInSeesOnlyTheTemplatesAndCannotAct) {
  ProtocolService(station_->database(), station_->access()).add(Actor::setupMode(), example("elbow-gentle-cpm.json"));
  page_->activated();
  EXPECT_GE(row(QStringLiteral("elbow-gentle-cpm"), ProtocolListModel::Kind::Stored), 0);
  station_->logOff();
  EXPECT_LT(row(QStringLiteral("elbow-gentle-cpm"), ProtocolListModel::Kind::Stored), 0);
  EXPECT_FALSE(find<QPushButton>(QStringLiteral("importButton"))->isEnabled());
}

}  // namespace
}  // namespace ulel::app::testing
