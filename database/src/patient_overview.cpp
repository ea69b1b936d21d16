#include "ulel/database/patient_overview.hpp"

#include <cmath>
#include <string>

#include "patient_row.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/statement.hpp"

namespace ulel::database {
namespace {

// activity: per patient, the newest session of any status and the number completed.
// ranked_rte / ranked_mcv: per patient and joint, the completed sessions that have that value,
// newest first. recent_rte / recent_mcv: the two newest of those, spread into columns (joint j:
// last, previous).
constexpr const char* kOverviewCte = R"sql(
WITH activity AS (
  SELECT patient_id AS activity_patient, max(started_at) AS last_session_at,
         sum(status = 'completed') AS sessions_completed
  FROM sessions GROUP BY patient_id),
ranked_rte AS (
  SELECT s.patient_id AS ranked_patient, r.joint AS joint, r.rte_percent AS v,
         row_number() OVER (PARTITION BY s.patient_id, r.joint ORDER BY s.started_at DESC, s.id DESC) AS recency
  FROM sessions s JOIN session_joint_results r ON r.session_id = s.id
  WHERE s.status = 'completed' AND r.rte_percent IS NOT NULL),
ranked_mcv AS (
  SELECT s.patient_id AS ranked_patient, r.joint AS joint, r.mcv_Nm AS v,
         row_number() OVER (PARTITION BY s.patient_id, r.joint ORDER BY s.started_at DESC, s.id DESC) AS recency
  FROM sessions s JOIN session_joint_results r ON r.session_id = s.id
  WHERE s.status = 'completed' AND r.mcv_Nm IS NOT NULL),
recent_rte AS (
  SELECT ranked_patient AS recent_patient,
         max(CASE WHEN joint = 0 AND recency = 1 THEN v END) AS rte0_last,
         max(CASE WHEN joint = 0 AND recency = 2 THEN v END) AS rte0_previous,
         max(CASE WHEN joint = 1 AND recency = 1 THEN v END) AS rte1_last,
         max(CASE WHEN joint = 1 AND recency = 2 THEN v END) AS rte1_previous,
         max(CASE WHEN joint = 2 AND recency = 1 THEN v END) AS rte2_last,
         max(CASE WHEN joint = 2 AND recency = 2 THEN v END) AS rte2_previous
  FROM ranked_rte WHERE recency <= 2 GROUP BY ranked_patient),
recent_mcv AS (
  SELECT ranked_patient AS mcv_patient,
         max(CASE WHEN joint = 0 AND recency = 1 THEN v END) AS mcv0_last,
         max(CASE WHEN joint = 0 AND recency = 2 THEN v END) AS mcv0_previous,
         max(CASE WHEN joint = 1 AND recency = 1 THEN v END) AS mcv1_last,
         max(CASE WHEN joint = 1 AND recency = 2 THEN v END) AS mcv1_previous,
         max(CASE WHEN joint = 2 AND recency = 1 THEN v END) AS mcv2_last,
         max(CASE WHEN joint = 2 AND recency = 2 THEN v END) AS mcv2_previous
  FROM ranked_mcv WHERE recency <= 2 GROUP BY ranked_patient)
)sql";

}  // namespace

const char* toText(RteTrend trend) noexcept {
  switch (trend) {
    case RteTrend::Unknown:
      return "unknown";
    case RteTrend::Down:
      return "down";
    case RteTrend::Steady:
      return "steady";
    case RteTrend::Up:
      return "up";
  }
  return "unknown";
}

RteTrend recentTrend(const std::optional<double>& last, const std::optional<double>& previous,
                     double steady_fraction) noexcept {
  if (!last || !previous) return RteTrend::Unknown;
  const double change = *last - *previous;
  const double band = steady_fraction * std::abs(*previous);
  if (change < -band) return RteTrend::Down;
  if (change > band) return RteTrend::Up;
  return RteTrend::Steady;
}

RteTrend RecentRte::trend() const noexcept { return recentTrend(last_percent, previous_percent, kRteSteadyFraction); }

RteTrend RecentMcv::trend() const noexcept { return recentTrend(last_Nm, previous_Nm, kMcvSteadyFraction); }

std::vector<PatientOverview> patientOverview(Database& db, PatientFilter filter) {
  // The patient's columns first (readPatientRow reads them from column 0), then the figures.
  constexpr int first = kPatientColumnCount;
  Statement q(db, std::string(kOverviewCte) + "SELECT " + kPatientColumns +
                      ", last_session_at, coalesce(sessions_completed, 0), rte0_last, rte0_previous, rte1_last, "
                      "rte1_previous, rte2_last, rte2_previous, mcv0_last, mcv0_previous, mcv1_last, mcv1_previous, "
                      "mcv2_last, mcv2_previous FROM patients "
                      "LEFT JOIN activity ON activity_patient = patients.id "
                      "LEFT JOIN recent_rte ON recent_patient = patients.id "
                      "LEFT JOIN recent_mcv ON mcv_patient = patients.id WHERE " +
                      patientFilterSql(filter) + " ORDER BY identifier");
  std::vector<PatientOverview> out;
  while (q.step()) {
    PatientOverview o;
    o.patient = readPatientRow(q);
    o.last_session_at = q.columnOptionalText(first);
    o.sessions_completed = static_cast<int>(q.columnInt64(first + 1));
    for (int j = 0; j < kJoints; ++j) {
      auto& r = o.rte[static_cast<std::size_t>(j)];
      r.last_percent = q.columnOptionalDouble(first + 2 + 2 * j);
      r.previous_percent = q.columnOptionalDouble(first + 3 + 2 * j);
      auto& m = o.mcv[static_cast<std::size_t>(j)];
      m.last_Nm = q.columnOptionalDouble(first + 8 + 2 * j);
      m.previous_Nm = q.columnOptionalDouble(first + 9 + 2 * j);
    }
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace ulel::database
