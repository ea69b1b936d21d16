// `ulel patient archive|restore` and `patient list --archived|--all`: an archived patient is
// hidden from the list, keeps its history in the report, cannot start a session (exit 2, and no
// session row), and is listed and treated again once restored; audit rows for both.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace ulel::test {
namespace {
using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;

class CliPatientArchive : public CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    addPatient("P-1");
    addPatient("P-2");
    const auto r = ulel({"protocol", "add", "--id", "short-elbow", "--name", "Short elbow", "--joint", "elbow:30:80:6",
                         "--repetitions", "1"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  std::vector<std::string> listed(std::vector<std::string> options = {}) const {
    std::vector<std::string> args{"patient", "list", "--json"};
    args.insert(args.end(), options.begin(), options.end());
    const auto r = ulel(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::vector<std::string> ids;
    if (r.exit_code == 0)
      for (const auto& p : json::parse(r.out)) ids.push_back(p["id"].get<std::string>());
    return ids;
  }
  std::size_t reportedSessions(const std::string& id) const {
    const auto r = ulel({"report", "--patient", id, "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? json::parse(r.out)["sessions"].size() : 0;
  }
  int auditCount(const std::string& action, const std::string& subject) const {
    const auto r = ulel({"audit", "list", "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    int n = 0;
    for (const auto& row : json::parse(r.out)) n += row["action"] == action && row["subject"] == subject;
    return n;
  }
  ProcessResult runSession(const std::string& id, std::vector<std::string> options = {}) const {
    std::vector<std::string> args{"session", "run", "--patient", id, "--protocol", "short-elbow"};
    args.insert(args.end(), options.begin(), options.end());
    return ulel(args);
  }
};

TEST_F(CliPatientArchive, HiddenFromTheListKeptInTheReportAndRefusedASession) {
  ASSERT_EQ(runSession("P-1").exit_code, 0);
  auto r = ulel({"patient", "archive", "--patient", "p-1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("archived patient P-1"));

  EXPECT_EQ(listed(), std::vector<std::string>{"P-2"});
  EXPECT_EQ(listed({"--archived"}), std::vector<std::string>{"P-1"});
  EXPECT_EQ(listed({"--all"}), (std::vector<std::string>{"P-1", "P-2"}));
  r = ulel({"patient", "list", "--archived", "--all"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--archived and --all exclude each other"));
  const auto text = ulel({"patient", "list", "--all"});
  EXPECT_THAT(text.out, HasSubstr("(archived)"));
  EXPECT_THAT(ulel({"patient", "list"}).out, Not(HasSubstr("P-1")));

  // Shown, and its history reported, as before.
  const auto show = ulel({"patient", "show", "--id", "P-1", "--json"});
  ASSERT_EQ(show.exit_code, 0) << show.err;
  EXPECT_EQ(json::parse(show.out)["archived"], true);
  EXPECT_THAT(ulel({"patient", "show", "--id", "P-1"}).out, HasSubstr("archived      since"));
  EXPECT_EQ(reportedSessions("P-1"), 1u);

  // No new session: a clear error, exit 2, and nothing recorded.
  r = runSession("P-1");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_THAT(r.err, HasSubstr("--patient: patient P-1 is archived"));  // the CLI names its option
  EXPECT_THAT(r.err, HasSubstr("until the patient is restored"));
  EXPECT_FALSE(looksRaw(r.err)) << r.err;
  EXPECT_EQ(reportedSessions("P-1"), 1u);
  EXPECT_EQ(runSession("P-2").exit_code, 0);  // the others are unaffected

  // Twice is refused and changes nothing.
  r = ulel({"patient", "archive", "--patient", "P-1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("is already archived"));

  r = ulel({"patient", "restore", "--patient", "P-1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "restored patient P-1\n");
  EXPECT_EQ(listed(), (std::vector<std::string>{"P-1", "P-2"}));
  EXPECT_TRUE(listed({"--archived"}).empty());
  EXPECT_EQ(runSession("P-1").exit_code, 0);
  EXPECT_EQ(reportedSessions("P-1"), 2u);
  r = ulel({"patient", "restore", "--patient", "P-1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("is not archived"));

  EXPECT_EQ(auditCount("patient.archive", "patient:P-1"), 1);
  EXPECT_EQ(auditCount("patient.restore", "patient:P-1"), 1);
}

TEST_F(CliPatientArchive, AnUnknownOrMissingPatientIsExitTwo) {
  for (const char* verb : {"archive", "restore"}) {
    auto r = ulel({"patient", verb, "--patient", "P-404"});
    EXPECT_EQ(r.exit_code, 2) << verb;
    EXPECT_THAT(r.err, HasSubstr("no patient with identifier 'P-404'")) << verb;
    r = ulel({"patient", verb});
    EXPECT_EQ(r.exit_code, 2) << verb;
    EXPECT_THAT(r.err, HasSubstr("--patient is required")) << verb;
  }
  EXPECT_EQ(listed(), (std::vector<std::string>{"P-1", "P-2"}));
  EXPECT_EQ(auditCount("patient.archive", "patient:P-404"), 0);
}

TEST_F(CliPatientArchive, TheListShowsLastSessionSessionsDoneAndTheRteTrend) {
  ASSERT_EQ(runSession("P-1").exit_code, 0);
  ASSERT_EQ(runSession("P-1", {"--spasticity", "1.5"}).exit_code, 0);  // a stiffer arm the second time
  // The report's per-session RTE is the independent reference for the figures and the trend.
  const auto rep = ulel({"report", "--patient", "P-1", "--json"});
  ASSERT_EQ(rep.exit_code, 0) << rep.err;
  const json sessions = json::parse(rep.out)["sessions"];
  ASSERT_EQ(sessions.size(), 2u);

  const auto r = ulel({"patient", "list", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json list = json::parse(r.out);
  ASSERT_EQ(list.size(), 2u);
  const json& p1 = list[0];
  EXPECT_EQ(p1["id"], "P-1");
  for (const char* kept : {"name", "birth_date", "sex", "height_m", "mass_kg", "affected_side", "prescribed_range",
                           "notes", "spasm_sensitivity", "created_at"})
    EXPECT_TRUE(p1.contains(kept)) << kept;  // the record's fields stay
  for (const char* added : {"archived", "archived_at", "sessions_completed", "last_session_at", "rte_trend"})
    ASSERT_TRUE(p1.contains(added)) << added;
  EXPECT_EQ(p1["archived"], false);
  EXPECT_EQ(p1["sessions_completed"], 2);
  EXPECT_EQ(p1["last_session_at"], sessions[1]["date"]);
  const json& elbow = p1["rte_trend"]["elbow"];
  ASSERT_TRUE(elbow["last_percent"].is_number()) << elbow.dump();
  EXPECT_DOUBLE_EQ(elbow["last_percent"].get<double>(), sessions[1]["rte_percent"][1].get<double>());
  EXPECT_DOUBLE_EQ(elbow["previous_percent"].get<double>(), sessions[0]["rte_percent"][1].get<double>());
  const double last = elbow["last_percent"], previous = elbow["previous_percent"];
  const char* expected = last < previous * 0.95 ? "down" : last > previous * 1.05 ? "up" : "steady";
  EXPECT_EQ(elbow["trend"], expected);
  EXPECT_EQ(p1["rte_trend"]["wrist"]["trend"], "unknown");  // the wrist does not move: no RTE

  const json& p2 = list[1];
  EXPECT_EQ(p2["sessions_completed"], 0);
  EXPECT_TRUE(p2["last_session_at"].is_null());
  EXPECT_EQ(p2["rte_trend"]["elbow"]["trend"], "unknown");

  const auto text = ulel({"patient", "list"});
  EXPECT_THAT(text.out, HasSubstr("2 completed"));
  EXPECT_THAT(text.out, HasSubstr("last session never, 0 completed"));
}

}  // namespace
}  // namespace ulel::test
