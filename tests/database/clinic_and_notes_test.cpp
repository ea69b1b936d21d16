// Schema version 10: the clinic's identity (the reports' header) and the therapists' session
// notes: validation that changes nothing, audit rows, notes kept as versions (never changed or
// deleted, by the schema's own triggers), and a version-9 file migrated with its data kept.
#include <gtest/gtest.h>

#include "database_fixtures.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/clinic.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/progress_report.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/database/therapists.hpp"

namespace ulel::database {
namespace {

std::int64_t auditCount(Database& db, const std::string& action) {
  Statement q(db, "SELECT count(*) FROM audit_log WHERE action = ?1");
  q.bindText(1, action).step();
  return q.columnInt64(0);
}

std::int64_t endedSession(Database& db, std::int64_t patient, const char* started_at = "2026-11-02T09:00:00.000Z") {
  NewSession s = testing::exampleSession(patient);
  s.started_at = started_at;
  const std::int64_t id = SessionRepository(db).create(s);
  db.execute("UPDATE sessions SET status = 'completed', duration_s = 60 WHERE id = " + std::to_string(id));
  return id;
}

std::string errorCode(const std::function<void()>& f) {
  try {
    f();
  } catch (const ValidationError& e) {
    return e.code();
  }
  return "(no error)";
}

TEST(Clinic, UnsetUntilAnAdminSetsItThenStoredAndAudited) {
  Database db(":memory:");
  ClinicRepository clinic(db);
  EXPECT_FALSE(clinic.get());
  const std::int64_t admin = TherapistRepository(db, PasswordCost::Minimum)
                                 .create("boss", "The Boss", "correct horse battery", Role::Admin, std::nullopt);
  clinic.set({"Centre de rééducation Saint-Jacques", "12 rue des Lilas, 69003 Lyon · 04 72 00 00 00"}, admin);
  auto stored = clinic.get();
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->identity.name, "Centre de rééducation Saint-Jacques");
  EXPECT_EQ(stored->identity.contact, "12 rue des Lilas, 69003 Lyon · 04 72 00 00 00");
  EXPECT_EQ(stored->updated_by, admin);
  EXPECT_EQ(stored->updated_at.size(), std::string("2026-12-15T10:00:00.000Z").size());
  EXPECT_EQ(auditCount(db, audit_action::kClinicSet), 1);
  const auto last = AuditLog(db).recent(1).front();
  EXPECT_EQ(last.therapist_id, admin);
  EXPECT_NE(last.details.find("Saint-Jacques"), std::string::npos);

  clinic.set({"Clinique du Parc", ""}, admin);  // replaces; one row
  EXPECT_EQ(clinic.get()->identity.name, "Clinique du Parc");
  EXPECT_EQ(clinic.get()->identity.contact, "");
  Statement rows(db, "SELECT count(*) FROM clinic");
  rows.step();
  EXPECT_EQ(rows.columnInt64(0), 1);
  EXPECT_EQ(auditCount(db, audit_action::kClinicSet), 2);
}

TEST(Clinic, BadNamesAndContactsAreRefusedAndChangeNothing) {
  Database db(":memory:");
  ClinicRepository clinic(db);
  clinic.set({"Clinique du Parc", "Lyon"}, std::nullopt);
  const std::string long_name(kMaxClinicNameCharacters + 1, 'x');
  const std::string long_contact(kMaxClinicContactCharacters + 1, 'x');
  EXPECT_EQ(errorCode([&] { clinic.set({"", ""}, std::nullopt); }), "clinic.name.invalid");
  EXPECT_EQ(errorCode([&] { clinic.set({"Two\nlines", ""}, std::nullopt); }), "clinic.name.invalid");
  EXPECT_EQ(errorCode([&] { clinic.set({" Padded", ""}, std::nullopt); }), "clinic.name.invalid");
  EXPECT_EQ(errorCode([&] { clinic.set({long_name, ""}, std::nullopt); }), "clinic.name.invalid");
  EXPECT_EQ(errorCode([&] { clinic.set({"\xff\xfe", ""}, std::nullopt); }), "clinic.name.invalid");
  EXPECT_EQ(errorCode([&] { clinic.set({"Fine", "tab\there"}, std::nullopt); }), "clinic.contact.invalid");
  EXPECT_EQ(errorCode([&] { clinic.set({"Fine", long_contact}, std::nullopt); }), "clinic.contact.invalid");
  // 120 characters of two bytes each is still a valid name (characters, not bytes).
  std::string accented;
  for (std::size_t i = 0; i < kMaxClinicNameCharacters; ++i) accented += "é";
  EXPECT_NO_THROW(clinic.set({accented, ""}, std::nullopt));
  clinic.set({"Clinique du Parc", "Lyon"}, std::nullopt);
  EXPECT_EQ(clinic.get()->identity.name, "Clinique du Parc");
  EXPECT_EQ(auditCount(db, audit_action::kClinicSet), 3);  // only the three that passed
}

TEST(SessionNotes, ANoteIsWrittenOnAnEndedSessionAuditedAndShownWithTheSession) {
  Database db(":memory:");
  const std::int64_t patient = testing::populate(db);
  const std::int64_t therapist = TherapistRepository(db, PasswordCost::Minimum)
                                     .create("ana", "Ana T.", "correct horse battery", Role::Therapist, std::nullopt);
  SessionRepository sessions(db);
  const std::int64_t running = sessions.create(testing::exampleSession(patient));
  EXPECT_EQ(errorCode([&] { (void)sessions.addNote(running, "too early", therapist); }), "session.note.running");
  EXPECT_THROW((void)sessions.addNote(running + 100, "nobody", therapist), NotFoundError);

  const std::int64_t ended = endedSession(db, patient);
  EXPECT_FALSE(sessions.get(ended).note);
  const std::int64_t first = sessions.addNote(ended, "Tolerated well.\nSlight fatigue at the end.", therapist);
  const std::int64_t second = sessions.addNote(ended, "Tolerated well; elbow spasm at 40 s, resolved.", therapist);
  EXPECT_LT(first, second);
  const SessionRecord r = sessions.get(ended);
  ASSERT_TRUE(r.note);
  EXPECT_EQ(r.note->id, second);  // the newest version is the note
  EXPECT_EQ(r.note->text, "Tolerated well; elbow spasm at 40 s, resolved.");
  EXPECT_EQ(r.note->written_by, therapist);
  EXPECT_EQ(r.note->author, "ana");
  const auto history = sessions.noteHistory(ended);
  ASSERT_EQ(history.size(), 2U);  // the first version is kept
  EXPECT_EQ(history[0].text, "Tolerated well.\nSlight fatigue at the end.");
  EXPECT_EQ(auditCount(db, audit_action::kSessionNote), 2);
  EXPECT_EQ(AuditLog(db).recent(1).front().subject, "session:" + std::to_string(ended));

  const ProgressReport report = buildProgressReport(db, patient);
  ASSERT_EQ(report.sessions.size(), 2U);
  for (const auto& row : report.sessions) EXPECT_EQ(row.note.has_value(), row.session_id == ended) << row.session_id;
  EXPECT_FALSE(sessions.get(running).note);
}

TEST(SessionNotes, BadTextIsRefusedAndChangesNothing) {
  Database db(":memory:");
  const std::int64_t ended = endedSession(db, testing::populate(db));
  SessionRepository sessions(db);
  EXPECT_EQ(errorCode([&] { (void)sessions.addNote(ended, "", std::nullopt); }), "session.note.invalid");
  EXPECT_EQ(errorCode([&] { (void)sessions.addNote(ended, "  \n\t ", std::nullopt); }), "session.note.invalid");
  EXPECT_EQ(errorCode([&] { (void)sessions.addNote(ended, "bell\a", std::nullopt); }), "session.note.invalid");
  EXPECT_EQ(errorCode([&] { (void)sessions.addNote(ended, "\xc3", std::nullopt); }), "session.note.invalid");
  EXPECT_EQ(
      errorCode([&] { (void)sessions.addNote(ended, std::string(kMaxSessionNoteCharacters + 1, 'n'), std::nullopt); }),
      "session.note.invalid");
  EXPECT_TRUE(sessions.noteHistory(ended).empty());
  EXPECT_EQ(auditCount(db, audit_action::kSessionNote), 0);
  EXPECT_NO_THROW((void)sessions.addNote(ended, std::string(kMaxSessionNoteCharacters, 'n'), std::nullopt));
}

TEST(SessionNotes, TheSchemaKeepsEveryVersion) {
  Database db(":memory:");
  const std::int64_t ended = endedSession(db, testing::populate(db));
  (void)SessionRepository(db).addNote(ended, "first", std::nullopt);
  EXPECT_THROW(db.execute("UPDATE session_notes SET text = 'rewritten'"), DatabaseError);
  EXPECT_THROW(db.execute("DELETE FROM session_notes"), DatabaseError);
  EXPECT_THROW(db.execute("DELETE FROM sessions"), DatabaseError);  // a noted session stays (foreign key)
  EXPECT_EQ(SessionRepository(db).get(ended).note->text, "first");
}

TEST(SchemaVersion10, AVersion9DatabaseIsMigratedWithItsDataKept) {
  testing::TempDir dir;
  const std::string path = dir.file("v9.db");
  std::int64_t patient = 0, session = 0;
  {
    Database db(path);  // today's schema, taken back to version 9 by hand
    patient = testing::populate(db);
    session = endedSession(db, patient);
    db.execute("DROP TABLE session_notes; DROP TABLE clinic; PRAGMA user_version = 9");
  }
  Database db(path);
  EXPECT_EQ(db.schemaVersion(), Database::kSchemaVersion);
  EXPECT_EQ(PatientRepository(db).get(patient).data.identifier, "P-001");
  EXPECT_FALSE(ClinicRepository(db).get());
  EXPECT_FALSE(SessionRepository(db).get(session).note);
  (void)SessionRepository(db).addNote(session, "after the upgrade", std::nullopt);
  ClinicRepository(db).set({"Clinique du Parc", ""}, std::nullopt);
  EXPECT_EQ(SessionRepository(db).get(session).note->text, "after the upgrade");
}

}  // namespace
}  // namespace ulel::database
