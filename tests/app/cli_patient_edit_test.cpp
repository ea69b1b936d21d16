// `ulel patient edit`: the given fields change and nothing else, in the words and by the rules of
// `patient add`; bad input changes nothing; an unknown patient is exit 2; one 'patient.edit' audit
// row names the changed fields; once accounts exist, editing needs a login.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli_fixture.hpp"

namespace ulel::test {
namespace {
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;

class CliPatientEdit : public CliFixture {
 protected:
  json shown(const std::string& id) const {
    const auto r = ulel({"patient", "show", "--id", id, "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? json::parse(r.out) : json();
  }
  /// The audit rows with this action (setup mode: anyone may read the trail).
  json auditRows(const std::string& action) const {
    const auto r = ulel({"audit", "list", "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    json out = json::array();
    for (const auto& row : json::parse(r.out))
      if (row["action"] == action) out.push_back(row);
    return out;
  }
};

TEST_F(CliPatientEdit, ChangesTheGivenFieldsOnlyAndAuditsTheirNames) {
  ASSERT_EQ(ulel({"patient", "add", "--id", "P-1", "--name", "Pat One", "--height", "1.71", "--mass", "74", "--side",
                  "left", "--range-elbow", "10,100", "--notes", "first visit"})
                .exit_code,
            0);
  const json before = shown("P-1");
  const auto r = ulel({"patient", "edit", "--patient", "p-1", "--name", "Pat Renamed", "--range-elbow", "20,90",
                       "--spasm-sensitivity", "high"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "edited patient P-1: name, elbow_range, spasm_sensitivity\n");

  json after = shown("P-1");
  EXPECT_EQ(after["name"], "Pat Renamed");
  EXPECT_NEAR(after["prescribed_range"]["elbow"]["min_rad"].get<double>(), 20.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(after["prescribed_range"]["elbow"]["max_rad"].get<double>(), 90.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(after["spasm_sensitivity"], "high");
  // Everything else as it was.
  for (const char* field : {"name", "prescribed_range", "spasm_sensitivity"}) after.erase(field);
  json unchanged = before;
  for (const char* field : {"name", "prescribed_range", "spasm_sensitivity"}) unchanged.erase(field);
  EXPECT_EQ(after, unchanged);

  const json edits = auditRows("patient.edit");
  ASSERT_EQ(edits.size(), 1u);
  EXPECT_EQ(edits[0]["subject"], "patient:P-1");
  EXPECT_EQ(edits[0]["details"], "changed: name, elbow_range, spasm_sensitivity");
  EXPECT_THAT(edits[0]["details"].get<std::string>(), Not(HasSubstr("Renamed")));

  // The same values again: nothing changes, no audit row.
  const auto again = ulel({"patient", "edit", "--patient", "P-1", "--name", "Pat Renamed"});
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, "patient P-1: nothing changed\n");
  EXPECT_EQ(auditRows("patient.edit").size(), 1u);
}

TEST_F(CliPatientEdit, BadInputIsRefusedInTheWordsOfAddAndChangesNothing) {
  addPatient("P-1");
  addPatient("P-2");
  ASSERT_EQ(ulel({"patient", "edit", "--patient", "P-1", "--range-elbow", "10,100"}).exit_code, 0);
  const json before = shown("P-1");
  struct Case {
    std::vector<std::string> options;
    const char* why;
  };
  const std::vector<Case> cases = {
      {{"--range-elbow", "10,400"}, "elbow prescribed range must be finite and within +-2 pi rad"},  // past any device
      {{"--range-elbow", "90,20"}, "elbow prescribed range min"},
      {{"--range-wrist", "10"}, "--range-wrist expects MIN,MAX in degrees"},
      {{"--height", "-1.7"}, "patient height must be a finite value"},
      {{"--mass", "heavy"}, "mass"},
      {{"--birth-date", "2999-01-01"}, "is in the future"},
      {{"--sex", "robot"}, "--sex expects one of female, male, other, unspecified"},
      {{"--spasm-sensitivity", "extreme"}, "--spasm-sensitivity must be low, medium or high"},
      {{"--name", ""}, "patient name must not be empty"},
      {{"--id", "p-2"}, "a patient with identifier 'P-2' already exists"},
      {{"--id", "P\u200b9"}, "U+200B"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.options[0] + " " + c.options[1]);
    // A valid change given beside the bad one is not written either.
    std::vector<std::string> edit{"patient", "edit", "--patient", "P-1", "--notes", "should not be stored"};
    edit.insert(edit.end(), c.options.begin(), c.options.end());
    const auto r = ulel(edit);
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.why));
    EXPECT_FALSE(looksRaw(r.err)) << r.err;
    EXPECT_EQ(shown("P-1"), before);
    // The same value given to `patient add` is refused with the same message.
    std::vector<std::string> add{"patient", "add"};
    if (c.options[0] != "--id") add.insert(add.end(), {"--id", "NEW-1"});
    if (c.options[0] != "--name") add.insert(add.end(), {"--name", "New"});
    add.insert(add.end(), c.options.begin(), c.options.end());
    const auto a = ulel(add);
    EXPECT_EQ(a.exit_code, 2);
    EXPECT_EQ(a.err, r.err);
  }
  EXPECT_EQ(auditRows("patient.edit").size(), 1u);  // the first, valid edit only
}

TEST_F(CliPatientEdit, AnUnknownOrMissingPatientOrNoChangeIsExitTwo) {
  addPatient("P-1");
  const json before = shown("P-1");
  auto r = ulel({"patient", "edit", "--patient", "P-404", "--name", "Nobody"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("no patient with identifier 'P-404'"));
  r = ulel({"patient", "edit", "--name", "Nobody"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--patient is required"));
  r = ulel({"patient", "edit", "--patient", "P-1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("nothing to change"));
  EXPECT_EQ(shown("P-1"), before);
  EXPECT_TRUE(auditRows("patient.edit").empty());
}

TEST_F(CliPatientEdit, ANewIdentifierIsFoundByItAndTheAuditRowNamesTheOldOne) {
  addPatient("P-1");
  const auto r = ulel({"patient", "edit", "--patient", "P-1", "--id", " Q-7 "});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "edited patient Q-7: identifier\n");
  EXPECT_EQ(shown("q-7")["id"], "Q-7");
  EXPECT_EQ(ulel({"patient", "show", "--id", "P-1"}).exit_code, 2);
  const json edits = auditRows("patient.edit");
  ASSERT_EQ(edits.size(), 1u);
  EXPECT_EQ(edits[0]["subject"], "patient:Q-7");
  EXPECT_EQ(edits[0]["details"], "changed: identifier; identifier was 'P-1'");
}

TEST_F(CliPatientEdit, HelpListsEveryFieldOfAddWithoutItsDefaults) {
  const auto edit = ulel({"patient", "edit", "--help"});
  const auto add = ulel({"patient", "add", "--help"});
  ASSERT_EQ(edit.exit_code, 0);
  ASSERT_EQ(add.exit_code, 0);
  for (const char* option :
       {"--patient <ID>", "--id <ID>", "--name <NAME>", "--height <M>", "--mass <KG>", "--birth-date <DATE>",
        "--sex <SEX>", "--side <SIDE>", "--range-shoulder <MIN,MAX>", "--range-elbow <MIN,MAX>",
        "--range-wrist <MIN,MAX>", "--notes <TEXT>", "--spasm-sensitivity <LEVEL>", "--user <NAME>"})
    EXPECT_THAT(edit.out, HasSubstr(option));
  // Help wraps lines: compare with white space runs made single spaces.
  const std::string add_text = std::regex_replace(add.out, std::regex("\\s+"), " ");
  for (const char* fallback : {"unspecified.", "none.", "medium."})
    EXPECT_THAT(add_text, HasSubstr(std::string("Default: ") + fallback));
  EXPECT_THAT(edit.out, Not(HasSubstr("Default:")));  // an option not given keeps the stored value
}

TEST_F(CliPatientEdit, OnceAccountsExistEditingNeedsALoginAndRecordsTheTherapist) {
  addPatient("P-1");
  auto r = runUlel({"therapist", "add", "--db", db_, "--username", "boss", "--role", "admin", "--password-stdin"},
                   RunOptions{"boss-password-1\n", {}});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json before = [&] {
    const auto s = runUlel({"patient", "show", "--db", db_, "--id", "P-1", "--json", "--user", "boss"},
                           RunOptions{"", {{"ULEL_PASSWORD", "boss-password-1"}}});
    EXPECT_EQ(s.exit_code, 0) << s.err;
    return json::parse(s.out);
  }();
  r = ulel({"patient", "edit", "--patient", "P-1", "--name", "No Login"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--user NAME is required"));
  r = runUlel({"patient", "edit", "--db", db_, "--patient", "P-1", "--name", "Wrong Password", "--user", "boss"},
              RunOptions{"", {{"ULEL_PASSWORD", "not-the-password"}}});
  EXPECT_EQ(r.exit_code, 2);
  r = runUlel({"patient", "edit", "--db", db_, "--patient", "P-1", "--name", "By Boss", "--user", "boss"},
              RunOptions{"", {{"ULEL_PASSWORD", "boss-password-1"}}});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = runUlel({"audit", "list", "--db", db_, "--json", "--user", "boss"},
              RunOptions{"", {{"ULEL_PASSWORD", "boss-password-1"}}});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int edits = 0;
  for (const auto& row : json::parse(r.out)) {
    if (row["action"] != "patient.edit") continue;
    ++edits;
    EXPECT_EQ(row["actor"], "boss");
    EXPECT_EQ(row["details"], "changed: name");
  }
  EXPECT_EQ(edits, 1);
  EXPECT_NE(before["name"], "By Boss");
}

}  // namespace
}  // namespace ulel::test
