// `ulel clinic show|set` and `ulel session note`, the real executable: the clinic's name and
// contact line and the therapist's notes go into the database (audited) and come out in the PDF
// of `ulel report --pdf` (read back with poppler's pdftotext) and in `ulel report --json`; only
// an admin sets the clinic; bad input exits 2 and changes nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <QString>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace ulel::test {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

constexpr const char* kAdminPassword = "boss-password-1";
constexpr const char* kNursePassword = "nurse-password-1";

std::string pdfText(const std::string& pdf) {
  std::string out;
  FILE* p = ::popen(("pdftotext '" + pdf + "' - 2>/dev/null").c_str(), "r");
  if (p == nullptr) return out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  ::pclose(p);
  return QString::fromStdString(out).simplified().toStdString();
}

class CliClinicNotesTest : public CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    auto r = ulel({"patient", "add", "--id", "N-1", "--name", "Noémie Notes", "--height", "1.65", "--mass", "60"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = ulel({"protocol", "add", "--id", "short", "--name", "Short elbow", "--joint", "elbow:30:80:8", "--repetitions",
              "1"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = ulel({"session", "run", "--patient", "N-1", "--protocol", "short"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  json report() const {
    const auto r = ulel({"report", "--patient", "N-1", "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(r.out);
  }
  std::int64_t firstSession() const { return report()["sessions"][0]["id"].get<std::int64_t>(); }
  std::int64_t count(const std::string& sql) const {
    sqlite3* db = nullptr;
    EXPECT_EQ(sqlite3_open_v2(db_.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
    sqlite3_stmt* q = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &q, nullptr), SQLITE_OK) << sql;
    std::int64_t n = -1;
    if (sqlite3_step(q) == SQLITE_ROW) n = sqlite3_column_int64(q, 0);
    sqlite3_finalize(q);
    sqlite3_close(db);
    return n;
  }
  ProcessResult as(const std::string& user, const std::string& password, std::vector<std::string> args,
                   const std::string& stdin_text = "") const {
    args.insert(args.begin() + (args[0] == "report" ? 1 : 2), {"--db", db_, "--user", user});
    return runUlel(args, RunOptions{stdin_text, {{"ULEL_PASSWORD", password}}});
  }
  void createAccounts() const {
    auto r = runUlel({"therapist", "add", "--db", db_, "--username", "boss", "--role", "admin", "--password-stdin"},
                     RunOptions{std::string(kAdminPassword) + "\n", {}});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = runUlel({"therapist", "add", "--db", db_, "--user", "boss", "--username", "nurse", "--name", "Nora Nurse",
                 "--role", "therapist", "--password-stdin"},
                RunOptions{std::string(kAdminPassword) + "\n" + kNursePassword + "\n", {}});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
};

TEST_F(CliClinicNotesTest, TheClinicAndTheSessionNoteAreInThePdfOfTheCommandLine) {
  auto r = ulel({"clinic", "show"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("no clinic set"));
  r = ulel({"clinic", "set", "--name", "Centre de rééducation Saint-Jacques", "--contact",
            "12 rue des Lilas, 69003 Lyon, tel. 04 72 00 00 00"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("clinic: Centre de rééducation Saint-Jacques"));
  const std::int64_t id = firstSession();
  r = ulel({"session", "note", "--session", std::to_string(id), "--text",
            "Tolerated the exercise well.\\nMild fatigue after 20 minutes."});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count("SELECT count(*) FROM audit_log WHERE action = 'clinic.set'"), 1);
  EXPECT_EQ(count("SELECT count(*) FROM audit_log WHERE action = 'session.note' AND subject = 'session:" +
                  std::to_string(id) + "'"),
            1);

  const std::string pdf = path("report.pdf");
  r = ulel({"report", "--patient", "N-1", "--pdf", pdf});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = pdfText(pdf);
  ASSERT_FALSE(text.empty()) << "pdftotext failed";
  EXPECT_THAT(text, HasSubstr("Centre de rééducation Saint-Jacques"));
  EXPECT_THAT(text, HasSubstr("12 rue des Lilas, 69003 Lyon, tel. 04 72 00 00 00"));
  EXPECT_THAT(text, HasSubstr("Tolerated the exercise well. Mild fatigue after 20 minutes."));
  EXPECT_EQ(text.find("ULEL therapy station Progress report"), std::string::npos) << text;  // not the default head

  const json s = report()["sessions"][0];
  EXPECT_EQ(s["note"]["text"], "Tolerated the exercise well.\nMild fatigue after 20 minutes.");
  const auto t = ulel({"report", "--patient", "N-1"});
  EXPECT_THAT(t.out, HasSubstr("note by —: Tolerated the exercise well.\n    Mild fatigue after 20 minutes."));
}

TEST_F(CliClinicNotesTest, WithoutAClinicThePdfIsHeadedByTheStationAndANewNoteReplacesTheShownOne) {
  const std::int64_t id = firstSession();
  ASSERT_EQ(ulel({"session", "note", "--session", std::to_string(id), "--text", "First version."}).exit_code, 0);
  ASSERT_EQ(ulel({"session", "note", "--session", std::to_string(id), "--text", "Second version."}).exit_code, 0);
  const std::string pdf = path("report.pdf");
  ASSERT_EQ(ulel({"report", "--patient", "N-1", "--pdf", pdf}).exit_code, 0);
  const std::string text = pdfText(pdf);
  EXPECT_THAT(text, HasSubstr("ULEL therapy station"));
  EXPECT_THAT(text, HasSubstr("Second version."));
  EXPECT_EQ(text.find("First version."), std::string::npos);
  EXPECT_EQ(count("SELECT count(*) FROM session_notes"), 2);  // the first version is kept
}

TEST_F(CliClinicNotesTest, BadInputExitsTwoAndChangesNothing) {
  const std::int64_t id = firstSession();
  for (const std::vector<std::string>& args : {std::vector<std::string>{"clinic", "set"},
                                               {"clinic", "set", "--name", ""},
                                               {"clinic", "set", "--name", " Padded"},
                                               {"clinic", "set", "--name", std::string(121, 'x')},
                                               {"session", "note", "--session", std::to_string(id)},
                                               {"session", "note", "--session", std::to_string(id), "--text", "  "},
                                               {"session", "note", "--session", "999", "--text", "nobody"},
                                               {"session", "note", "--session", "abc", "--text", "x"}}) {
    const auto r = ulel(args);
    EXPECT_EQ(r.exit_code, 2) << args[0] << " " << args[1] << ": " << r.err;
    EXPECT_FALSE(r.err.empty());
    EXPECT_FALSE(looksRaw(r.err)) << r.err;
  }
  EXPECT_EQ(count("SELECT count(*) FROM clinic"), 0);
  EXPECT_EQ(count("SELECT count(*) FROM session_notes"), 0);
  const auto none = ulel({"session", "note", "--session", "999", "--text", "nobody"});
  EXPECT_THAT(none.err, HasSubstr("no session with id 999"));
  const auto blank = ulel({"session", "note", "--session", std::to_string(id), "--text", "  "});
  EXPECT_THAT(blank.err, HasSubstr("the session note is empty"));
}

TEST_F(CliClinicNotesTest, OnlyAnAdminSetsTheClinicAndATherapistWritesNotes) {
  const std::int64_t id = firstSession();
  createAccounts();
  auto r = as("nurse", kNursePassword, {"clinic", "set", "--name", "Nurse's Clinic"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("permission denied"));
  EXPECT_EQ(count("SELECT count(*) FROM clinic"), 0);
  EXPECT_EQ(count("SELECT count(*) FROM audit_log WHERE action = 'access.denied'"), 1);
  r = ulel({"clinic", "set", "--name", "No Login Clinic"});  // setup mode is over
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count("SELECT count(*) FROM clinic"), 0);

  r = as("boss", kAdminPassword, {"clinic", "set", "--name", "Clinique du Parc"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = as("boss", kAdminPassword, {"clinic", "set", "--contact", "Lyon"});  // keeps the name
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = as("nurse", kNursePassword, {"clinic", "show"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("clinic: Clinique du Parc\ncontact: Lyon\n"));
  EXPECT_EQ(count("SELECT count(*) FROM audit_log WHERE action = 'clinic.set' AND therapist_id = "
                  "(SELECT id FROM therapists WHERE username = 'boss')"),
            2);

  r = as("nurse", kNursePassword, {"session", "note", "--session", std::to_string(id), "--text", "Calm session."});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count("SELECT count(*) FROM session_notes WHERE written_by = (SELECT id FROM therapists WHERE username = "
                  "'nurse')"),
            1);
  const auto j = as("nurse", kNursePassword, {"report", "--patient", "N-1", "--json"});
  EXPECT_EQ(json::parse(j.out)["sessions"][0]["note"]["author"], "nurse");
}

}  // namespace
}  // namespace ulel::test
