// Protocols assigned to patients (migration 9): stored with who and when, listed per patient,
// refused for unknown rows, twice, or an archived patient (nothing written then), and audited.
#include <gtest/gtest.h>

#include "database_fixtures.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/protocol_assignments.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/database/therapists.hpp"

namespace ulel::database {
namespace {

std::int64_t rows(Database& db, const char* sql) {
  Statement q(db, sql);
  EXPECT_TRUE(q.step());
  return q.columnInt64(0);
}

TEST(ProtocolAssignments, AssignedProtocolsAreStoredWithTheTherapistAndListedPerPatient) {
  Database db(":memory:");
  const std::int64_t therapist =
      TherapistRepository(db, PasswordCost::Minimum).create("ther", "The Rapist", "therapist-password");
  const std::int64_t p1 = testing::populate(db);
  const std::int64_t p2 = PatientRepository(db).add(testing::examplePatient("P-002"));
  ProtocolStore(db).add("wrist-v1", "Wrist flexion", "{}");
  ProtocolAssignmentRepository repo(db);
  repo.assign(p1, "wrist-v1", therapist);
  repo.assign(p1, "elbow-v1");
  repo.assign(p2, "elbow-v1", therapist);

  const auto a = repo.forPatient(p1);
  ASSERT_EQ(a.size(), 2U);
  EXPECT_EQ(a[0].protocol_id, "wrist-v1");  // oldest first
  EXPECT_EQ(a[0].protocol_name, "Wrist flexion");
  EXPECT_EQ(a[0].assigned_by, therapist);
  EXPECT_EQ(a[0].patient_id, p1);
  EXPECT_FALSE(a[0].assigned_at.empty());
  EXPECT_EQ(a[1].protocol_id, "elbow-v1");
  EXPECT_FALSE(a[1].assigned_by.has_value());  // setup mode
  EXPECT_EQ(repo.forPatient(p2).size(), 1U);
  EXPECT_EQ(repo.patientsOf("elbow-v1"), (std::vector<std::int64_t>{p1, p2}));
  EXPECT_TRUE(repo.patientsOf("wrist-v2").empty());

  // The rows themselves, as the migration defines them.
  EXPECT_EQ(rows(db, "SELECT count(*) FROM patient_protocols WHERE protocol_name = 'elbow-v1'"), 2);

  const auto audit = AuditLog(db).list();
  int assigns = 0;
  for (const auto& e : audit)
    if (e.action == audit_action::kProtocolAssign) {
      ++assigns;
      EXPECT_TRUE(e.subject == "patient:P-001" || e.subject == "patient:P-002") << e.subject;
      EXPECT_EQ(e.details.rfind("protocol:", 0), 0U) << e.details;
    }
  EXPECT_EQ(assigns, 3);
  EXPECT_TRUE(AuditLog(db).verify().intact());
}

TEST(ProtocolAssignments, BadAssignmentsAreRefusedAndNothingIsWritten) {
  Database db(":memory:");
  const std::int64_t p1 = testing::populate(db);
  ProtocolAssignmentRepository repo(db);
  repo.assign(p1, "elbow-v1");
  const std::int64_t audit_rows = AuditLog(db).verify().entries;

  EXPECT_THROW(repo.assign(p1, "elbow-v1"), ConstraintError);        // twice
  EXPECT_THROW(repo.assign(p1, "missing"), NotFoundError);           // unknown protocol
  EXPECT_THROW(repo.assign(p1 + 100, "elbow-v1"), NotFoundError);    // unknown patient
  EXPECT_THROW(repo.assign(p1, "elbow-v1", 9999), ConstraintError);  // twice wins over the therapist
  ProtocolStore(db).add("wrist-v1", "Wrist", "{}");
  EXPECT_THROW(repo.assign(p1, "wrist-v1", 9999), ConstraintError);  // unknown therapist
  EXPECT_THROW(repo.unassign(p1, "wrist-v1"), NotFoundError);        // not assigned
  EXPECT_THROW((void)repo.forPatient(p1 + 100), NotFoundError);

  PatientRepository(db).archive(p1);
  EXPECT_THROW(repo.assign(p1, "wrist-v1"), ConstraintError);  // archived
  EXPECT_EQ(repo.forPatient(p1).size(), 1U);                   // kept while archived

  EXPECT_EQ(rows(db, "SELECT count(*) FROM patient_protocols"), 1);
  // One row for the wrist protocol's creation, one for the archive: nothing for the refusals.
  EXPECT_EQ(AuditLog(db).verify().entries, audit_rows + 2);
}

TEST(ProtocolAssignments, UnassignRemovesTheRowAndIsAudited) {
  Database db(":memory:");
  const std::int64_t p1 = testing::populate(db);
  ProtocolAssignmentRepository repo(db);
  repo.assign(p1, "elbow-v1");
  repo.unassign(p1, "elbow-v1");
  EXPECT_TRUE(repo.forPatient(p1).empty());
  const auto recent = AuditLog(db).recent(1);
  ASSERT_EQ(recent.size(), 1U);
  EXPECT_EQ(recent[0].action, audit_action::kProtocolUnassign);
  EXPECT_EQ(recent[0].subject, "patient:P-001");
  EXPECT_EQ(recent[0].details, "protocol:elbow-v1");
  repo.assign(p1, "elbow-v1");  // may be assigned again
  EXPECT_EQ(repo.forPatient(p1).size(), 1U);
}

TEST(ProtocolAssignments, TheSchemaRefusesRowsForUnknownPatientsOrProtocols) {
  Database db(":memory:");
  const std::int64_t p1 = testing::populate(db);
  EXPECT_THROW(Statement(db, "INSERT INTO patient_protocols (patient_id, protocol_name) VALUES (?1, 'nope')")
                   .bindInt64(1, p1)
                   .run(),
               ConstraintError);
  EXPECT_THROW(Statement(db, "INSERT INTO patient_protocols (patient_id, protocol_name) VALUES (?1, 'elbow-v1')")
                   .bindInt64(1, p1 + 1)
                   .run(),
               ConstraintError);
}

TEST(ProtocolAssignments, AVersion8DatabaseIsMigratedWithItsDataKept) {
  testing::TempDir dir;
  const std::string path = dir.file("v8.db");
  std::int64_t patient = 0;
  {
    Database db(path);
    patient = testing::populate(db);
    Statement(db, "DROP TABLE patient_protocols").run();
    Statement(db, "PRAGMA user_version = 8").run();
  }
  Database db(path);
  EXPECT_EQ(db.schemaVersion(), Database::kSchemaVersion);
  EXPECT_EQ(PatientRepository(db).get(patient).data.identifier, "P-001");
  ProtocolAssignmentRepository(db).assign(patient, "elbow-v1");
  EXPECT_EQ(ProtocolAssignmentRepository(db).forPatient(patient).size(), 1U);
}

}  // namespace
}  // namespace ulel::database
