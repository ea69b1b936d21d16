// Editing, archiving and restoring patients: the same validation as add(), nothing written on
// bad input, the identifier kept unique, audit rows naming the changed fields (not their values),
// archived patients hidden from listings, kept in reports, and refused a new session.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "database_fixtures.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/progress_report.hpp"
#include "ulel/database/statement.hpp"

namespace ulel::database {
namespace {
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

template <typename E>
std::string messageOf(const auto& fn) {
  try {
    fn();
  } catch (const E& e) {
    return e.what();
  }
  return "<no exception>";
}

/// The audit rows with this action, oldest first.
std::vector<AuditEntry> auditRows(Database& db, const std::string& action) {
  std::vector<AuditEntry> out;
  for (auto& e : AuditLog(db).list())
    if (e.action == action) out.push_back(std::move(e));
  return out;
}

/// Every stored column of patient id, as text (to show that nothing at all changed).
std::string rowText(Database& db, std::int64_t id) {
  Statement q(db,
              "SELECT quote(identifier) || quote(name) || quote(birth_date) || quote(sex) || quote(height_m) || "
              "quote(mass_kg) || quote(affected_side) || quote(shoulder_min_rad) || quote(shoulder_max_rad) || "
              "quote(elbow_min_rad) || quote(elbow_max_rad) || quote(wrist_min_rad) || quote(wrist_max_rad) || "
              "quote(notes) || quote(identifier_key) || quote(spasm_sensitivity) || quote(archived_at) "
              "FROM patients WHERE id = ?1");
  return q.bindInt64(1, id).step() ? q.columnText(0) : "<no row>";
}

TEST(PatientEdit, ChangesTheGivenFieldsAndAuditsTheirNamesWithoutTheirValues) {
  Database db(":memory:");
  PatientRepository repo(db);
  const std::int64_t id = repo.add(testing::examplePatient());
  PatientData d = repo.get(id).data;
  d.name = "Ana Renamed";
  d.prescribed_range[1] = JointRange{0.3, 1.7};
  d.spasm_sensitivity = session::SpasmSensitivity::High;
  EXPECT_THAT(repo.update(id, d, std::nullopt), ElementsAre("name", "elbow_range", "spasm_sensitivity"));

  const Patient after = repo.get(id);
  EXPECT_EQ(after.data.name, "Ana Renamed");
  ASSERT_TRUE(after.data.prescribed_range[1]);
  EXPECT_EQ(after.data.prescribed_range[1]->min_rad, 0.3);
  EXPECT_EQ(after.data.prescribed_range[1]->max_rad, 1.7);
  EXPECT_EQ(after.data.spasm_sensitivity, session::SpasmSensitivity::High);
  EXPECT_EQ(after.data.notes, "post-stroke, 6 months");  // untouched
  EXPECT_EQ(after.data.mass_kg, 64.5);

  const auto edits = auditRows(db, audit_action::kPatientEdit);
  ASSERT_EQ(edits.size(), 1U);
  EXPECT_EQ(edits[0].subject, "patient:P-001");
  EXPECT_EQ(edits[0].details, "changed: name, elbow_range, spasm_sensitivity");
  EXPECT_THAT(edits[0].details, Not(HasSubstr("Renamed")));
  EXPECT_TRUE(AuditLog(db).verify().intact());
}

TEST(PatientEdit, EveryFieldIsReportedByItsName) {
  PatientData a = testing::examplePatient();
  PatientData b;
  b.identifier = "Q-9";
  b.name = "Other";
  b.birth_date = std::nullopt;
  b.sex = Sex::Male;
  b.height_m = 1.80;
  b.mass_kg = 80.0;
  b.affected_side = AffectedSide::Left;
  b.prescribed_range[0] = JointRange{0.0, 1.0};
  b.prescribed_range[1] = std::nullopt;
  b.prescribed_range[2] = JointRange{-0.5, 0.5};
  b.notes = "";
  b.spasm_sensitivity = session::SpasmSensitivity::Low;
  EXPECT_THAT(changedPatientFields(a, b),
              ElementsAre("identifier", "name", "birth_date", "sex", "height_m", "mass_kg", "affected_side",
                          "shoulder_range", "elbow_range", "wrist_range", "notes", "spasm_sensitivity"));
  EXPECT_TRUE(changedPatientFields(a, a).empty());
  PatientData c = a;
  c.prescribed_range[1]->max_rad += 1e-9;  // any difference counts
  EXPECT_THAT(changedPatientFields(a, c), ElementsAre("elbow_range"));
}

TEST(PatientEdit, BadInputGivesTheErrorsOfAddAndChangesNothing) {
  Database db(":memory:");
  PatientRepository repo(db);
  const std::int64_t id = repo.add(testing::examplePatient());
  const std::string before = rowText(db, id);
  const auto mutations = std::vector<void (*)(PatientData&)>{
      [](PatientData& p) { p.height_m = -1.70; },
      [](PatientData& p) { p.height_m = std::numeric_limits<double>::infinity(); },
      [](PatientData& p) { p.mass_kg = std::numeric_limits<double>::quiet_NaN(); },
      [](PatientData& p) { p.mass_kg = 501.0; },
      [](PatientData& p) { p.identifier.clear(); },
      [](PatientData& p) { p.identifier = "P\u200b1"; },
      [](PatientData& p) { p.name.clear(); },
      [](PatientData& p) { p.name = "\xff\xfe"; },
      [](PatientData& p) { p.birth_date = "1961-02-30"; },
      [](PatientData& p) { p.birth_date = "2999-01-01"; },
      [](PatientData& p) {
        p.prescribed_range[1] = JointRange{1.5, 0.5};
      },
      [](PatientData& p) {
        p.prescribed_range[2] = JointRange{-0.5, 20.0};
      },
  };
  for (std::size_t i = 0; i < mutations.size(); ++i) {
    SCOPED_TRACE(i);
    PatientData edited = testing::examplePatient();
    edited.name = "Changed Too";  // a valid change beside the bad one must not be written either
    mutations[i](edited);
    PatientData added = edited;
    added.identifier = edited.identifier == "P-001" ? "NEW-1" : edited.identifier;
    const std::string add_error = messageOf<ValidationError>([&] { repo.add(added); });
    const std::string edit_error = messageOf<ValidationError>([&] { repo.update(id, edited); });
    EXPECT_NE(edit_error, "<no exception>");
    EXPECT_EQ(edit_error, add_error);
    // modify() validates what the change made of the stored record the same way.
    EXPECT_EQ(messageOf<ValidationError>([&] { repo.modify(id, [&](PatientData& d) { d = edited; }); }), add_error);
    EXPECT_EQ(rowText(db, id), before);
  }
  EXPECT_EQ(repo.list().size(), 1U);
  EXPECT_TRUE(auditRows(db, audit_action::kPatientEdit).empty());
}

TEST(PatientEdit, TheIdentifierStaysUniqueWithoutRegardToCaseButMayChangeItsOwnCase) {
  Database db(":memory:");
  PatientRepository repo(db);
  const std::int64_t first = repo.add(testing::examplePatient("P-001"));
  const std::int64_t second = repo.add(testing::examplePatient("P-002"));
  const std::string before = rowText(db, second);
  for (const char* taken : {"P-001", "p-001"}) {
    PatientData d = repo.get(second).data;
    d.identifier = taken;
    PatientData dup = d;
    EXPECT_EQ(messageOf<ConstraintError>([&] { repo.update(second, d); }),
              messageOf<ConstraintError>([&] { repo.add(dup); }));
    EXPECT_EQ(rowText(db, second), before) << taken;
  }
  // Its own identifier in another case, then a new one: the key follows, look-ups find it.
  PatientData d = repo.get(first).data;
  d.identifier = "p-001";
  EXPECT_THAT(repo.update(first, d), ElementsAre("identifier"));
  EXPECT_EQ(repo.getByIdentifier("P-001").id, first);
  d.identifier = "R-7";
  EXPECT_THAT(repo.update(first, d), ElementsAre("identifier"));
  EXPECT_EQ(repo.getByIdentifier("r-7").id, first);
  EXPECT_THROW((void)repo.getByIdentifier("P-001"), NotFoundError);
  // The old identifier is free again, and the audit row links the new one to the old.
  PatientData reuse = testing::examplePatient("P-001");
  EXPECT_NO_THROW(repo.add(reuse));
  const auto edits = auditRows(db, audit_action::kPatientEdit);
  ASSERT_EQ(edits.size(), 2U);
  EXPECT_EQ(edits[1].subject, "patient:R-7");
  EXPECT_EQ(edits[1].details, "changed: identifier; identifier was 'p-001'");
}

TEST(PatientEdit, AnEditThatChangesNothingWritesNothing) {
  Database db(":memory:");
  PatientRepository repo(db);
  const std::int64_t id = repo.add(testing::examplePatient());
  const auto entries = AuditLog(db).verify().entries;
  EXPECT_TRUE(repo.update(id, repo.get(id).data).empty());
  EXPECT_TRUE(repo.modify(id, [](PatientData&) {}).empty());
  EXPECT_EQ(AuditLog(db).verify().entries, entries);
}

TEST(PatientEdit, AnUnknownIdIsNotFoundAndNothingIsWritten) {
  Database db(":memory:");
  PatientRepository repo(db);
  repo.add(testing::examplePatient());
  const auto entries = AuditLog(db).verify().entries;
  EXPECT_EQ(messageOf<NotFoundError>([&] { repo.update(99, testing::examplePatient("X-1")); }),
            "no patient with id 99");
  EXPECT_THROW(repo.archive(99), NotFoundError);
  EXPECT_THROW(repo.restore(99), NotFoundError);
  EXPECT_EQ(AuditLog(db).verify().entries, entries);
}

TEST(PatientEdit, ModifyDoesNotUndoAnotherConnectionsEditOfOtherFields) {
  testing::TempDir dir;
  Database a(dir.file("clinic.db"));
  Database b(dir.file("clinic.db"));
  const std::int64_t id = PatientRepository(a).add(testing::examplePatient());
  const Patient seen_by_a = PatientRepository(a).get(id);  // a's form shows this
  PatientRepository(b).modify(id, [](PatientData& d) { d.name = "Edited By B"; });
  PatientRepository(a).modify(id, [](PatientData& d) { d.notes = "edited by a"; });
  const Patient now = PatientRepository(a).get(id);
  EXPECT_EQ(now.data.name, "Edited By B");
  EXPECT_EQ(now.data.notes, "edited by a");
  EXPECT_NE(seen_by_a.data.name, now.data.name);
  // A change that throws writes nothing.
  EXPECT_THROW(PatientRepository(a).modify(id,
                                           [](PatientData& d) {
                                             d.name = "Half";
                                             throw std::runtime_error("form closed");
                                           }),
               std::runtime_error);
  EXPECT_EQ(PatientRepository(b).get(id).data.name, "Edited By B");
}

TEST(PatientArchive, HidesFromListingsKeepsTheHistoryAndRefusesNewSessions) {
  Database db(":memory:");
  const std::int64_t id = testing::populate(db);
  PatientRepository repo(db);
  const std::int64_t other = repo.add(testing::examplePatient("P-002"));
  SessionRepository sessions(db);
  const std::int64_t earlier = sessions.create(testing::exampleSession(id));

  repo.archive(id);
  const Patient archived = repo.get(id);
  ASSERT_TRUE(archived.archived());
  EXPECT_EQ(archived.archived_at->size(), 24U);  // 2026-12-13T12:20:53.123Z
  ASSERT_EQ(repo.list().size(), 1U);
  EXPECT_EQ(repo.list()[0].id, other);
  ASSERT_EQ(repo.list(PatientFilter::Archived).size(), 1U);
  EXPECT_EQ(repo.list(PatientFilter::Archived)[0].id, id);
  EXPECT_EQ(repo.list(PatientFilter::All).size(), 2U);
  EXPECT_EQ(repo.getByIdentifier("P-001").id, id);  // still found by its identifier

  // The history stays: the report shows the session recorded before archiving.
  const ProgressReport report = buildProgressReport(db, id);
  ASSERT_EQ(report.sessions.size(), 1U);
  EXPECT_EQ(report.sessions[0].session_id, earlier);

  // No new session, whoever tries: the repository, or SQL behind its back.
  EXPECT_THAT(messageOf<ConstraintError>([&] { sessions.create(testing::exampleSession(id)); }),
              HasSubstr("the patient is archived"));
  EXPECT_THROW(db.execute("INSERT INTO sessions (patient_id, protocol_id, backend, started_at, sample_rate_hz, "
                          "stored_rate_hz, sample_encoding) VALUES (" +
                          std::to_string(id) + ", 'elbow-v1', 'simulation', '2026-01-01', 1000, 100, 1)"),
               ConstraintError);
  EXPECT_EQ(sessions.listByPatient(id).size(), 1U);
  EXPECT_NO_THROW(sessions.create(testing::exampleSession(other)));

  // Archiving twice is refused and changes nothing; an archived patient can still be corrected.
  EXPECT_THAT(messageOf<ConstraintError>([&] { repo.archive(id); }), HasSubstr("is already archived"));
  EXPECT_EQ(repo.get(id).archived_at, archived.archived_at);
  EXPECT_THAT(repo.modify(id, [](PatientData& d) { d.notes = "moved away"; }), ElementsAre("notes"));
  EXPECT_TRUE(repo.get(id).archived());

  repo.restore(id);
  EXPECT_FALSE(repo.get(id).archived());
  EXPECT_EQ(repo.list().size(), 2U);
  EXPECT_TRUE(repo.list(PatientFilter::Archived).empty());
  EXPECT_NO_THROW(sessions.create(testing::exampleSession(id)));
  EXPECT_THAT(messageOf<ConstraintError>([&] { repo.restore(id); }), HasSubstr("is not archived"));

  const auto archives = auditRows(db, audit_action::kPatientArchive);
  const auto restores = auditRows(db, audit_action::kPatientRestore);
  ASSERT_EQ(archives.size(), 1U);
  ASSERT_EQ(restores.size(), 1U);
  EXPECT_EQ(archives[0].subject, "patient:P-001");
  EXPECT_EQ(restores[0].subject, "patient:P-001");
  EXPECT_LT(archives[0].id, restores[0].id);
}

}  // namespace
}  // namespace ulel::database
