// The patient list's overview against hand-worked sessions: last session of any status,
// completed sessions counted, per joint the last two completed RTEs and their trend.
#include <gtest/gtest.h>

#include "database_fixtures.hpp"
#include "ulel/database/patient_overview.hpp"

namespace ulel::database {
namespace {

struct Visit {
  const char* started_at;
  const char* status;
  std::array<std::optional<double>, kJoints> rte;
};

std::int64_t record(Database& db, std::int64_t patient, const Visit& v) {
  SessionRepository sessions(db);
  NewSession s = testing::exampleSession(patient);
  s.started_at = v.started_at;
  const std::int64_t id = sessions.create(s);
  for (int j = 0; j < kJoints; ++j) {
    if (!v.rte[static_cast<std::size_t>(j)]) continue;
    JointResult r;
    r.rte_percent = v.rte[static_cast<std::size_t>(j)];
    sessions.saveJointResult(id, j, r);
  }
  db.execute("UPDATE sessions SET status = '" + std::string(v.status) + "' WHERE id = " + std::to_string(id));
  return id;
}

TEST(PatientOverview, FiguresMatchTheSessionsWorkedByHand) {
  Database db(":memory:");
  const std::int64_t ana = testing::populate(db);  // P-001
  PatientRepository repo(db);
  const std::int64_t idle = repo.add(testing::examplePatient("P-000"));
  const std::int64_t gone = repo.add(testing::examplePatient("P-002"));
  // Recorded out of date order. Completed: Jan 3, Jan 10, Jan 17 (3 sessions).
  record(db, ana, {"2026-01-10T09:00:00.000Z", "completed", {15.0, 10.2, std::nullopt}});
  record(db, ana, {"2026-01-03T09:00:00.000Z", "completed", {20.0, 10.0, std::nullopt}});
  record(db, ana, {"2026-01-12T09:00:00.000Z", "stopped", {99.0, 99.0, 99.0}});  // not completed: ignored
  record(db, ana, {"2026-01-17T09:00:00.000Z", "completed", {16.0, std::nullopt, std::nullopt}});
  record(db, ana, {"2026-01-20T09:00:00.000Z", "faulted", {}});  // the last session, of any status
  record(db, gone, {"2026-02-01T09:00:00.000Z", "completed", {30.0, 30.0, 30.0}});
  record(db, gone, {"2026-02-08T09:00:00.000Z", "completed", {20.0, 29.0, 31.0}});
  repo.archive(gone);

  const auto active = patientOverview(db);
  ASSERT_EQ(active.size(), 2U);
  EXPECT_EQ(active[0].patient.id, idle);  // by identifier: P-000, P-001
  EXPECT_EQ(active[1].patient.id, ana);

  const PatientOverview& none = active[0];
  EXPECT_FALSE(none.last_session_at);
  EXPECT_EQ(none.sessions_completed, 0);
  for (const auto& r : none.rte) EXPECT_EQ(r.trend(), RteTrend::Unknown);

  const PatientOverview& a = active[1];
  EXPECT_EQ(a.patient.data.name, "Ana Example");
  EXPECT_FALSE(a.patient.archived());
  EXPECT_EQ(a.last_session_at, "2026-01-20T09:00:00.000Z");
  EXPECT_EQ(a.sessions_completed, 3);
  // Shoulder: Jan 17 (16) after Jan 10 (15): +6.7 %, more than 5 % -> up.
  EXPECT_EQ(a.rte[0].last_percent, 16.0);
  EXPECT_EQ(a.rte[0].previous_percent, 15.0);
  EXPECT_EQ(a.rte[0].trend(), RteTrend::Up);
  // Elbow: none on Jan 17, so Jan 10 (10.2) after Jan 3 (10.0): +2 % -> steady.
  EXPECT_EQ(a.rte[1].last_percent, 10.2);
  EXPECT_EQ(a.rte[1].previous_percent, 10.0);
  EXPECT_EQ(a.rte[1].trend(), RteTrend::Steady);
  // Wrist: only the stopped session had one.
  EXPECT_FALSE(a.rte[2].last_percent);
  EXPECT_EQ(a.rte[2].trend(), RteTrend::Unknown);

  const auto archived = patientOverview(db, PatientFilter::Archived);
  ASSERT_EQ(archived.size(), 1U);
  const PatientOverview& g = archived[0];
  EXPECT_TRUE(g.patient.archived());
  EXPECT_EQ(g.sessions_completed, 2);
  EXPECT_EQ(g.last_session_at, "2026-02-08T09:00:00.000Z");
  EXPECT_EQ(g.rte[0].trend(), RteTrend::Down);    // 30 -> 20
  EXPECT_EQ(g.rte[1].trend(), RteTrend::Steady);  // 30 -> 29: -3.3 %
  EXPECT_EQ(g.rte[2].trend(), RteTrend::Steady);  // 30 -> 31: +3.3 %

  EXPECT_EQ(patientOverview(db, PatientFilter::All).size(), 3U);
}

TEST(PatientOverview, TheMcvTrendUsesTheLastTwoCompletedSessionsWithAnMcv) {
  Database db(":memory:");
  const std::int64_t ana = testing::populate(db);
  SessionRepository sessions(db);
  // (started_at, status, shoulder MCV, elbow MCV), recorded out of date order.
  struct Row {
    const char* at;
    const char* status;
    std::optional<double> shoulder, elbow;
  };
  for (const Row& v :
       {Row{"2026-03-10T09:00:00.000Z", "completed", 4.0, 2.0}, Row{"2026-03-03T09:00:00.000Z", "completed", 5.0, 2.2},
        Row{"2026-03-12T09:00:00.000Z", "stopped", 0.1, 0.1},  // not completed: ignored
        Row{"2026-03-17T09:00:00.000Z", "completed", 4.1, std::nullopt}}) {
    NewSession s = testing::exampleSession(ana);
    s.started_at = v.at;
    const std::int64_t id = sessions.create(s);
    JointResult r;
    r.rte_percent = 10.0;  // the same RTE every time: steady, whatever the MCV does
    r.mcv_Nm = v.shoulder;
    sessions.saveJointResult(id, 0, r);
    r.mcv_Nm = v.elbow;
    sessions.saveJointResult(id, 1, r);
    db.execute("UPDATE sessions SET status = '" + std::string(v.status) + "' WHERE id = " + std::to_string(id));
  }
  const auto rows = patientOverview(db);
  ASSERT_EQ(rows.size(), 1U);
  const PatientOverview& a = rows[0];
  // Shoulder: Mar 17 (4.1) after Mar 10 (4.0): +2.5 %, within 5 % -> steady.
  EXPECT_EQ(a.mcv[0].last_Nm, 4.1);
  EXPECT_EQ(a.mcv[0].previous_Nm, 4.0);
  EXPECT_EQ(a.mcv[0].trend(), RteTrend::Steady);
  // Elbow: none on Mar 17, so Mar 10 (2.0) after Mar 3 (2.2): -9 % -> down.
  EXPECT_EQ(a.mcv[1].last_Nm, 2.0);
  EXPECT_EQ(a.mcv[1].previous_Nm, 2.2);
  EXPECT_EQ(a.mcv[1].trend(), RteTrend::Down);
  EXPECT_FALSE(a.mcv[2].last_Nm);
  EXPECT_EQ(a.mcv[2].trend(), RteTrend::Unknown);
  for (const auto& r : a.rte) EXPECT_NE(r.trend(), RteTrend::Down);  // the RTE columns are the RTE's
  EXPECT_EQ((RecentMcv{1.95, 2.0}).trend(), RteTrend::Steady);       // -0.05 within 0.1
  EXPECT_EQ((RecentMcv{2.2, 2.0}).trend(), RteTrend::Up);
}

TEST(PatientOverview, TheTrendBandIsFivePercentOfThePreviousValue) {
  EXPECT_EQ((RecentRte{10.0, 10.5}).trend(), RteTrend::Steady);  // -0.5 within 0.525
  EXPECT_EQ((RecentRte{9.9, 10.5}).trend(), RteTrend::Down);     // -0.6
  EXPECT_EQ((RecentRte{11.1, 10.5}).trend(), RteTrend::Up);      // +0.6
  EXPECT_EQ((RecentRte{10.5, 10.5}).trend(), RteTrend::Steady);
  EXPECT_EQ((RecentRte{10.0, std::nullopt}).trend(), RteTrend::Unknown);
  EXPECT_EQ((RecentRte{std::nullopt, 10.0}).trend(), RteTrend::Unknown);
  EXPECT_STREQ(toText(RteTrend::Down), "down");
  EXPECT_STREQ(toText(RteTrend::Up), "up");
  EXPECT_STREQ(toText(RteTrend::Steady), "steady");
  EXPECT_STREQ(toText(RteTrend::Unknown), "unknown");
}

}  // namespace
}  // namespace ulel::database
