// Progress report rows and trends against hand-computed values.
#include <gtest/gtest.h>

#include "database_fixtures.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/progress_report.hpp"
#include "ulel/database/sqlite_session_sink.hpp"

namespace ulel::database {
namespace {

TEST(ProgressReport, RowsInDateOrderAndTrendsMatchHandComputation) {
  Database db(":memory:");
  const auto patient = testing::populate(db);
  const auto other = PatientRepository(db).add(testing::examplePatient("P-002"));
  SessionRepository sessions(db);
  // Inserted out of date order: the report must sort by date.
  const char* dates[] = {"2026-01-10T09:00:00.000Z", "2026-01-03T09:00:00.000Z", "2026-01-17T09:00:00.000Z"};
  std::int64_t ids[3];
  for (int i = 0; i < 3; ++i) {
    NewSession s = testing::exampleSession(patient);
    s.started_at = dates[i];
    ids[i] = sessions.create(s);
  }
  sessions.create(testing::exampleSession(other));  // must not appear
  // Chronological order: ids[1] (Jan 3, x=0), ids[0] (Jan 10, x=1), ids[2] (Jan 17, x=2).
  const double rte0[3] = {24.0, 30.0, 21.0};  // by insertion index
  for (int i = 0; i < 3; ++i) {
    JointResult r;
    r.rte_percent = rte0[i];
    r.mcv_Nm = 0.1 * (i + 1);
    r.tau_h_peak_Nm = 2.0 + i;
    r.tau_h_rms_Nm = 1.0 + i;
    sessions.saveJointResult(ids[i], 0, r);
  }
  // Stiffness joint 1 only on Jan 3 (2.0) and Jan 17 (1.4): points (0, 2.0), (2, 1.4) -> slope -0.3.
  sessions.setPassiveProperties(ids[1], 1, 2.0, 0.10);
  sessions.setPassiveProperties(ids[2], 1, 1.4, 0.04);
  // Viscosity joint 2 only on Jan 10: one value -> no slope, change 0.
  sessions.setPassiveProperties(ids[0], 2, 0.9, 0.05);
  // Samples and a summary on the Jan 10 session: 1000 cycles at 100 Hz -> 100 stored.
  {
    SqliteSessionSink sink(db, ids[0]);
    std::vector<session::TelemetrySample> buf;
    for (std::uint64_t k = 0; k < 1000; ++k) buf.push_back(testing::signalSample(k));
    sink.writeSamples(buf.data(), buf.size());
    session::SessionSummary summary;
    summary.status = session::SessionStatus::Stopped;
    summary.duration_s = 62.5;
    summary.rte_percent = Vec3(30.0, 5.0, 6.0);
    summary.tau_h_peak_Nm = Vec3(3.5, 1.0, 0.5);
    summary.tau_h_rms_Nm = Vec3(1.5, 0.4, 0.2);
    sink.finish(summary);
  }

  const ProgressReport report = buildProgressReport(db, patient);
  EXPECT_EQ(report.patient.data.identifier, "P-001");
  ASSERT_EQ(report.sessions.size(), 3U);
  EXPECT_EQ(report.sessions[0].session_id, ids[1]);
  EXPECT_EQ(report.sessions[1].session_id, ids[0]);
  EXPECT_EQ(report.sessions[2].session_id, ids[2]);
  EXPECT_EQ(report.sessions[0].date, dates[1]);
  EXPECT_EQ(report.sessions[0].protocol_id, "elbow-v1");
  EXPECT_EQ(report.sessions[0].protocol_name, "Elbow flexion");
  EXPECT_EQ(report.sessions[0].status, session::SessionStatus::Running);
  EXPECT_FALSE(report.sessions[0].duration_s.has_value());
  EXPECT_EQ(report.sessions[1].status, session::SessionStatus::Stopped);
  EXPECT_EQ(report.sessions[1].duration_s, 62.5);
  EXPECT_EQ(report.sessions[1].samples, 100);
  EXPECT_EQ(report.sessions[0].samples, 0);
  EXPECT_EQ(report.sessions[1].joints[0].rte_percent, 30.0);  // summary overwrote 24
  EXPECT_EQ(report.sessions[1].joints[0].tau_h_peak_Nm, 3.5);
  EXPECT_EQ(report.sessions[1].joints[2].viscosity_Nms_per_rad, 0.05);  // kept through finish()
  EXPECT_EQ(report.sessions[2].joints[0].mcv_Nm, 0.1 * 3);
  EXPECT_EQ(report.sessions[2].joints[0].tau_h_rms_Nm, 3.0);

  // RTE joint 0 by date: Jan 3 = 30 (ids[1]), Jan 10 = 30 (summary), Jan 17 = 21.
  // mean y = 27, slope = ((-1)(3) + 0 + (1)(-6)) / 2 = -4.5, change = 21 - 30 = -9.
  const MetricTrend& rte = report.trend[0].rte_percent;
  EXPECT_EQ(rte.count, 3);
  ASSERT_TRUE(rte.slope_per_session.has_value());
  EXPECT_NEAR(*rte.slope_per_session, -4.5, 1e-12);
  EXPECT_EQ(rte.first, 30.0);
  EXPECT_EQ(rte.last, 21.0);
  EXPECT_NEAR(*rte.change, -9.0, 1e-12);
  // RTE joint 1: only the summary (5.0).
  EXPECT_EQ(report.trend[1].rte_percent.count, 1);
  EXPECT_FALSE(report.trend[1].rte_percent.slope_per_session.has_value());

  const MetricTrend& k1 = report.trend[1].stiffness_Nm_per_rad;
  EXPECT_EQ(k1.count, 2);
  EXPECT_NEAR(*k1.slope_per_session, -0.3, 1e-12);
  EXPECT_NEAR(*k1.change, -0.6, 1e-12);
  const MetricTrend& b1 = report.trend[1].viscosity_Nms_per_rad;
  EXPECT_NEAR(*b1.slope_per_session, (0.04 - 0.10) / 2.0, 1e-12);

  const MetricTrend& b2 = report.trend[2].viscosity_Nms_per_rad;
  EXPECT_EQ(b2.count, 1);
  EXPECT_FALSE(b2.slope_per_session.has_value());
  EXPECT_EQ(b2.first, 0.05);
  EXPECT_EQ(b2.change, 0.0);
  EXPECT_EQ(report.trend[0].stiffness_Nm_per_rad.count, 0);
  EXPECT_FALSE(report.trend[0].stiffness_Nm_per_rad.first.has_value());

  EXPECT_THROW((void)buildProgressReport(db, 999), NotFoundError);
}

TEST(ProgressReport, TrendSlopeIsLeastSquares) {
  // y = 2 + 0.5 x at x = 0, 1, 3, 4 plus +0.1 at x = 1 and -0.1 at x = 3: x mean 2, sxx = 10, the
  // noise adds (1-2)(+0.1) + (3-2)(-0.1) = -0.2 to sxy = 5 -> slope (5 - 0.2) / 10 = 0.48.
  const MetricTrend t = computeTrend({{0, 2.0}, {1, 2.6}, {3, 3.4}, {4, 4.0}});
  ASSERT_TRUE(t.slope_per_session.has_value());
  EXPECT_NEAR(*t.slope_per_session, 0.48, 1e-12);
  EXPECT_EQ(t.count, 4);
  EXPECT_NEAR(*t.change, 2.0, 1e-12);
  EXPECT_FALSE(computeTrend({}).first.has_value());
}

}  // namespace
}  // namespace ulel::database
