// `ulel patient`, `ulel protocol`, `ulel session run` and `ulel report` end to end on a
// fresh database file: what a therapist does, and every bad input refused with nothing changed.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_ulel.hpp"

namespace {
using nlohmann::json;
using ulel::test::runUlel;

class CliStorage : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/ulel_cli_XXXXXX";
    dir_ = mkdtemp(tmpl);
    db_ = dir_ + "/clinic.db";
  }
  void TearDown() override { std::system(("rm -rf " + dir_).c_str()); }

  ulel::test::ProcessResult ulel(std::vector<std::string> args) {
    args.insert(args.begin() + (args.size() > 1 && args[0] != "report" ? 2 : 1), {"--db", db_});
    return runUlel(args);
  }
  std::string example(const char* name) const { return std::string(ULEL_SOURCE_DIR) + "/protocols/examples/" + name; }

  std::string dir_, db_;
};

TEST_F(CliStorage, PatientAddShowListRoundTrip) {
  auto r = ulel({"patient", "add", "--id", "P-001", "--name", "Ada L.", "--height", "1.71", "--mass", "74",
                 "--range-elbow", "20,100", "--sex", "female", "--side", "right"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = ulel({"patient", "show", "--id", "P-001", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto p = json::parse(r.out);
  EXPECT_EQ(p["id"], "P-001");
  EXPECT_DOUBLE_EQ(p["height_m"].get<double>(), 1.71);
  EXPECT_NEAR(p["prescribed_range"]["elbow"]["min_rad"].get<double>(), 20.0 * M_PI / 180.0, 1e-12);
  EXPECT_TRUE(p["prescribed_range"]["shoulder"].is_null());
  r = ulel({"patient", "list", "--json"});
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(json::parse(r.out).size(), 1u);
}

TEST_F(CliStorage, BadPatientInputIsRefusedAndChangesNothing) {
  ASSERT_EQ(ulel({"patient", "add", "--id", "P-001", "--name", "A"}).exit_code, 0);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"patient", "add", "--id", "P-001", "--name", "Again"}, "already exists"},
      {{"patient", "add", "--id", "P-002", "--name", "B", "--height", "-1"}, "height"},
      {{"patient", "add", "--id", "P-003", "--name", "C", "--mass", "abc"}, "--mass"},
      {{"patient", "add", "--id", "P-004", "--name", "D", "--range-elbow", "100,20"}, "range"},
      {{"patient", "add", "--name", "E"}, "--id is required"},
      {{"patient", "show", "--id", "nobody"}, "nobody"},
  };
  for (const auto& [args, needle] : cases) {
    const auto r = ulel(args);
    EXPECT_EQ(r.exit_code, 2) << needle;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  }
  EXPECT_EQ(json::parse(ulel({"patient", "list", "--json"}).out).size(), 1u);
}

TEST_F(CliStorage, ProtocolImportListExportAndRefusals) {
  auto r = ulel({"protocol", "import", example("elbow-gentle-cpm.json")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = ulel({"protocol", "list", "--json"});
  ASSERT_EQ(r.exit_code, 0);
  const auto list = json::parse(r.out);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0]["id"], "elbow-gentle-cpm");
  r = ulel({"protocol", "export", "--id", "elbow-gentle-cpm"});
  ASSERT_EQ(r.exit_code, 0);
  const auto exported = json::parse(r.out);
  EXPECT_EQ(exported["format"], "ulel-protocol");
  EXPECT_EQ(exported["id"], "elbow-gentle-cpm");

  // Outside the device range (erratum 7's 12° elbow is below 10° + 5° margin), malformed, unknown version.
  const std::string bad_range = dir_ + "/bad_range.json";
  std::ofstream(bad_range) << R"({"format": "ulel-protocol", "version": 1, "id": "low", "name": "low",
    "mode": "sequential", "joints": {"elbow": {"min_deg": 12, "max_deg": 48, "period_s": 9}},
    "repetitions": 2, "sets": 1, "rest_between_sets_s": 0, "controller": "aitsmc", "observer": "smo",
    "rest_pose_deg": [10, 30, 0]})";
  const std::string malformed = dir_ + "/malformed.json";
  std::ofstream(malformed) << "{\"format\": \"ulel-protocol\", ";
  const std::string future = dir_ + "/future.json";
  std::ofstream(future) << R"({"format": "ulel-protocol", "version": 99})";
  for (const auto& [file, needle] : std::vector<std::pair<std::string, std::string>>{
           {bad_range, "elbow"}, {malformed, "JSON"}, {future, "version"}}) {
    r = ulel({"protocol", "import", file});
    EXPECT_EQ(r.exit_code, 2) << file;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  }
  r = ulel({"protocol", "add", "--id", "x", "--name", "x", "--joint", "elbow:20:200:10"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("elbow"), std::string::npos) << r.err;
  EXPECT_EQ(json::parse(ulel({"protocol", "list", "--json"}).out).size(), 1u);  // nothing else stored
}

TEST_F(CliStorage, SessionRunStoresResultsThatTheReportReadsBack) {
  ASSERT_EQ(ulel({"patient", "add", "--id", "P-9", "--name", "Sim", "--height", "1.71", "--mass", "74"}).exit_code, 0);
  ASSERT_EQ(ulel({"protocol", "add", "--id", "short-elbow", "--name", "Short elbow", "--joint", "elbow:30:80:6",
                  "--repetitions", "2", "--controller", "aitsmc", "--observer", "smo"})
                .exit_code,
            0);
  auto r = ulel({"session", "run", "--patient", "P-9", "--protocol", "short-elbow", "--backend", "sim", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = json::parse(r.out);
  EXPECT_EQ(s["status"], "completed");
  EXPECT_LT(s["rte_percent"][1].get<double>(), 2.0);  // the elbow tracks its protocol
  r = ulel({"report", "--patient", "P-9", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rep = json::parse(r.out);
  EXPECT_EQ(rep["patient"]["id"], "P-9");
  ASSERT_EQ(rep["sessions"].size(), 1u);
  const auto& row = rep["sessions"][0];
  EXPECT_EQ(row["status"], "completed");
  EXPECT_GT(row["samples"].get<long>(), 100);
  for (const char* key : {"rte_percent", "mcv_Nm", "tau_h_rms_Nm"}) ASSERT_EQ(row[key].size(), 3u) << key;
  EXPECT_NEAR(row["rte_percent"][1].get<double>(), s["rte_percent"][1].get<double>(), 1e-9);
  // The simulated relaxed elbow has about 1 N·m/rad of stiffness (experiments.md).
  ASSERT_FALSE(row["stiffness_Nm_per_rad"][1].is_null());
  EXPECT_NEAR(row["stiffness_Nm_per_rad"][1].get<double>(), 1.0, 0.3);
}

TEST_F(CliStorage, SessionRefusesProtocolOutsideThePatientsRangeAndStoresNothing) {
  ASSERT_EQ(ulel({"patient", "add", "--id", "P-1", "--name", "Stiff", "--range-elbow", "40,70"}).exit_code, 0);
  ASSERT_EQ(ulel({"protocol", "add", "--id", "wide", "--name", "Wide", "--joint", "elbow:30:80:6"}).exit_code, 0);
  auto r = ulel({"session", "run", "--patient", "P-1", "--protocol", "wide", "--backend", "sim"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("elbow"), std::string::npos) << r.err;
  r = ulel({"session", "run", "--patient", "nobody", "--protocol", "wide", "--backend", "sim"});
  EXPECT_EQ(r.exit_code, 2);
  r = ulel({"session", "run", "--patient", "P-1", "--protocol", "missing", "--backend", "sim"});
  EXPECT_EQ(r.exit_code, 2);
  r = ulel({"session", "run", "--patient", "P-1", "--protocol", "wide", "--backend", "canopen"});
  EXPECT_EQ(r.exit_code, 2);
  // The backend names are the table's (backend_kind.hpp): the old "can" is no alias.
  r = ulel({"session", "run", "--patient", "P-1", "--protocol", "wide", "--backend", "can"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown backend 'can' (valid: sim, canopen)"), std::string::npos) << r.err;
  r = ulel({"report", "--patient", "P-1", "--json"});
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_TRUE(json::parse(r.out)["sessions"].empty());
}

}  // namespace
