// Spasm protection through the real `ulel` binary: --spasm injection, the patient's
// --spasm-sensitivity, the stored events, the device's default observer for a
// protocol without one, and refusals of bad specifications (exit 2, nothing stored).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "run_ulel.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/sessions.hpp"

namespace {
using nlohmann::json;
using ulel::test::runUlel;

class CliSpasm : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/ulel_spasm_XXXXXX";
    dir_ = mkdtemp(tmpl);
    db_ = dir_ + "/clinic.db";
    ASSERT_EQ(
        ulel({"patient", "add", "--id", "A", "--name", "Subject A", "--height", "1.71", "--mass", "74"}).exit_code, 0);
    for (const char* p : {"elbow-gentle-cpm", "sequential-shoulder-elbow-wrist"})
      ASSERT_EQ(
          ulel({"protocol", "import", std::string(ULEL_SOURCE_DIR) + "/protocols/examples/" + p + ".json"}).exit_code,
          0);
  }
  void TearDown() override { std::system(("rm -rf " + dir_).c_str()); }
  ulel::test::ProcessResult ulel(std::vector<std::string> args) {
    args.insert(args.begin() + 2, {"--db", db_});
    return runUlel(args);
  }
  std::string dir_, db_;
};

TEST_F(CliSpasm, AnElbowSpasmIsDetectedWithin150msAndTheSessionCompletes) {
  const auto r =
      ulel({"session", "run", "--patient", "A", "--protocol", "elbow-gentle-cpm", "--spasm", "40:elbow:4:1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto out = json::parse(r.out);
  EXPECT_EQ(out["status"], "completed");
  ASSERT_EQ(out["spasm_trips"].size(), 1u) << r.out;
  const auto& trip = out["spasm_trips"][0];
  EXPECT_EQ(trip["joint"], "elbow");
  EXPECT_GE(trip["t_s"].get<double>(), 40.0);
  EXPECT_LE(trip["t_s"].get<double>(), 40.150);
  EXPECT_GT(std::abs(trip["value"].get<double>()), trip["limit"].get<double>());
  // Stored with the session: the trip, the pause, the return and the end of the spasm.
  ulel::database::Database db(db_);
  const auto events = ulel::database::SessionRepository(db).events(out["id"].get<std::int64_t>());
  int trips = 0, resumed = 0, subsided = 0;
  for (const auto& e : events) {
    if (e.kind == ulel::session::EventKind::SafetyTrip && e.message.rfind("spasm 1 of 3 on elbow", 0) == 0) ++trips;
    if (e.message.rfind("paused -> exercise: calm again", 0) == 0) ++resumed;
    if (e.message.rfind("spasm on elbow subsided: peak", 0) == 0) {
      ++subsided;
      EXPECT_EQ(e.joint, 1);
      EXPECT_GT(std::abs(e.value), 2.5);
    }
  }
  EXPECT_EQ(trips, 1);
  EXPECT_EQ(resumed, 1);
  EXPECT_EQ(subsided, 1);
}

// The report lists each session's stored safety events from their codes and parameters, in the
// reader's language (not the stored English sentence).
TEST_F(CliSpasm, TheReportListsTheStoredSpasmTripInTheReadersLanguage) {
  const auto r =
      ulel({"session", "run", "--patient", "A", "--protocol", "elbow-gentle-cpm", "--spasm", "40:elbow:4:1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = runUlel({"report", "--db", db_, "--patient", "A", "--json"});
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const auto out = json::parse(report.out);
  ASSERT_EQ(out["sessions"].size(), 1u);
  const auto& events = out["sessions"][0]["safety_events"];
  int trips = 0;
  for (const auto& e : events) {
    if (e["code"] != "spasm.trip") continue;
    ++trips;
    EXPECT_EQ(e["joint"], "elbow");
    EXPECT_GE(e["t_s"].get<double>(), 40.0);
    EXPECT_NE(e["text"].get<std::string>().find("Spasm on the elbow"), std::string::npos) << e.dump();
  }
  EXPECT_EQ(trips, 1) << events.dump(2);

  const auto fr = runUlel({"report", "--db", db_, "--patient", "A"},
                          {.stdin_text = "", .environment = {{"LC_ALL", "fr_FR.UTF-8"}, {"LANG", "fr_FR.UTF-8"}}});
  ASSERT_EQ(fr.exit_code, 0) << fr.err;
  EXPECT_NE(fr.out.find("Spasme (coude)"), std::string::npos) << fr.out;
  EXPECT_EQ(fr.out.find("spasm 1 of 3 on elbow"), std::string::npos) << "the stored English text leaked:\n" << fr.out;
}

TEST_F(CliSpasm, ThreeSpasmsStopTheSession) {
  const auto r = ulel({"session", "run", "--patient", "A", "--protocol", "elbow-gentle-cpm", "--spasm", "30:elbow:4",
                       "--spasm", "60:elbow:4", "--spasm", "90:elbow:4", "--json"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const auto out = json::parse(r.out);
  EXPECT_EQ(out["status"], "stopped");
  ASSERT_EQ(out["spasm_trips"].size(), 3u);
  EXPECT_NE(out["spasm_trips"][2]["message"].get<std::string>().find("3 of 3"), std::string::npos);
  EXPECT_NE(r.err.find("spasm limit reached"), std::string::npos) << r.err;
}

TEST_F(CliSpasm, ASensitivePatientTripsOnASpasmAnInsensitiveOneRidesThrough) {
  ASSERT_EQ(ulel({"patient", "add", "--id", "LOW", "--name", "Low", "--height", "1.71", "--mass", "74",
                  "--spasm-sensitivity", "low"})
                .exit_code,
            0);
  ASSERT_EQ(ulel({"patient", "add", "--id", "HIGH", "--name", "High", "--height", "1.71", "--mass", "74",
                  "--spasm-sensitivity", "high"})
                .exit_code,
            0);
  auto show = ulel({"patient", "show", "--id", "HIGH", "--json"});
  ASSERT_EQ(show.exit_code, 0);
  EXPECT_EQ(json::parse(show.out)["spasm_sensitivity"], "high");
  EXPECT_EQ(json::parse(ulel({"patient", "show", "--id", "A", "--json"}).out)["spasm_sensitivity"], "medium");
  show = ulel({"patient", "show", "--id", "LOW"});
  EXPECT_NE(show.out.find("spasm sensitivity low"), std::string::npos) << show.out;
  // 3.5 N·m on the elbow at 40 s. The expected torque is the arm's weight only; the
  // relaxed arm's passive stiffness at that pose leaves about 1.2 N·m on the residual
  // against the spasm (measured), so the residual reaches about 2.3 N·m: above the high
  // threshold (1.8), below the low one (4.0).
  for (const auto& [id, trips] : {std::pair<std::string, size_t>{"HIGH", 1}, {"LOW", 0}}) {
    const auto r = ulel(
        {"session", "run", "--patient", id, "--protocol", "elbow-gentle-cpm", "--spasm", "40:elbow:3.5:1", "--json"});
    ASSERT_EQ(r.exit_code, 0) << id << ": " << r.err;
    EXPECT_EQ(json::parse(r.out)["spasm_trips"].size(), trips) << id;
  }
}

TEST_F(CliSpasm, AProtocolWithoutObserverRunsTheDeviceDefaultAndSeesASpasm) {
  const auto r = ulel({"session", "run", "--patient", "A", "--protocol", "sequential-shoulder-elbow-wrist", "--spasm",
                       "50:elbow:4:1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto out = json::parse(r.out);
  EXPECT_EQ(out["observer"], "smo");
  EXPECT_NE(r.err.find("device default 'smo'"), std::string::npos) << r.err;
  EXPECT_GT(out["tau_h_rms_Nm"][1].get<double>(), 0.0);
  ASSERT_EQ(out["spasm_trips"].size(), 1u) << r.out;
  EXPECT_LE(out["spasm_trips"][0]["t_s"].get<double>(), 50.150);
  // Never a physically meaningless passive resistance: a number is non-negative, else null with a reason.
  for (int j = 0; j < 3; ++j) {
    const auto& k = out["stiffness_Nm_per_rad"][j];
    const auto& b = out["viscosity_Nms_per_rad"][j];
    if (k.is_null()) {
      EXPECT_TRUE(out["passive_fit_note"][j].is_string()) << j;
    } else {
      EXPECT_GE(k.get<double>(), 0.0) << j;
      EXPECT_GE(b.get<double>(), 0.0) << j;
    }
  }
}

TEST_F(CliSpasm, BadSpasmSpecificationsAndSensitivitiesAreRefusedWithExit2AndStoreNothing) {
  for (const char* bad : {"40:knee:4", "40:elbow:-4", "40:elbow", "abc:elbow:4", "40:elbow:4:0", "40:elbow:4:1:9"}) {
    const auto r = ulel({"session", "run", "--patient", "A", "--protocol", "elbow-gentle-cpm", "--spasm", bad});
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--spasm"), std::string::npos) << r.err;
  }
  const auto r = ulel({"patient", "add", "--id", "X", "--name", "X", "--spasm-sensitivity", "extreme"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("low, medium or high"), std::string::npos) << r.err;
  ulel::database::Database db(db_);
  EXPECT_TRUE(ulel::database::SessionRepository(db).listByPatient(1).empty());
  EXPECT_EQ(json::parse(ulel({"patient", "list", "--json"}).out).size(), 1u);
}

}  // namespace
