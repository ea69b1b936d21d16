#include "ulel/database/patient_overview.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "patient_row.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/statement.hpp"

namespace ulel::database {
namespace {

// ranked_<name>: per patient and joint, the completed sessions that have `column`, newest first.
// recent_<name>: the two newest of those, spread into columns (joint j: <name>j_last,
// <name>j_previous), keyed by `patient`.
std::string recentValuesCte(const std::string& name, const std::string& column, const std::string& patient) {
  std::string spread;
  for (int j = 0; j < kJoints; ++j) {
    for (const auto& [recency, suffix] : {std::pair{1, "last"}, std::pair{2, "previous"}}) {
      spread += spread.empty() ? "" : ",\n";
      spread += "         max(CASE WHEN joint = " + std::to_string(j) + " AND recency = " + std::to_string(recency) +
                " THEN v END) AS " + name + std::to_string(j) + "_" + suffix;
    }
  }
  return ",\nranked_" + name + " AS (\n  SELECT s.patient_id AS ranked_patient, r.joint AS joint, r." + column +
         " AS v,\n         row_number() OVER (PARTITION BY s.patient_id, r.joint ORDER BY s.started_at DESC, s.id "
         "DESC) AS recency\n  FROM sessions s JOIN session_joint_results r ON r.session_id = s.id\n  WHERE s.status = "
         "'completed' AND r." +
         column + " IS NOT NULL),\nrecent_" + name + " AS (\n  SELECT ranked_patient AS " + patient + ",\n" + spread +
         "\n  FROM ranked_" + name + " WHERE recency <= 2 GROUP BY ranked_patient)";
}

// activity: per patient, the newest session of any status and the number completed; then the
// recent RTE and MCV of each joint (recentValuesCte).
std::string overviewCte() {
  return "\nWITH activity AS (\n  SELECT patient_id AS activity_patient, max(started_at) AS last_session_at,\n"
         "         sum(status = 'completed') AS sessions_completed\n  FROM sessions GROUP BY patient_id)" +
         recentValuesCte("rte", "rte_percent", "recent_patient") + recentValuesCte("mcv", "mcv_Nm", "mcv_patient") +
         "\n";
}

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
  Statement q(db, overviewCte() + "SELECT " + kPatientColumns +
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
