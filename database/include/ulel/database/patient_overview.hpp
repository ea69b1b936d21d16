#pragma once
// What a patient list shows, for every patient in one query: the record, when the patient was
// last seen, how many sessions were completed, and per joint the RTE of the last two completed
// sessions, from which the list draws a trend arrow.
//
//   last_session_at     started_at of the patient's newest session, whatever its status
//                       (completed, stopped, faulted, interrupted or running); nullopt: none.
//   sessions_completed  sessions with status 'completed'.
//   rte[j]              last / previous: rte_percent of joint j in the newest and the
//                       second-newest completed session that has an RTE for joint j
//                       (ordered by started_at, then by session id).
//   trend()             Down when the last RTE is lower than the previous one by more than
//                       kRteSteadyFraction of the previous one (the limb followed the prescribed
//                       motion more closely), Up when higher by more than that, Steady within it,
//                       Unknown with fewer than two values. RTE = ||e|| / ||q|| in percent
//                       (ulel/metrics/tracking_metrics.hpp).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ulel/database/patients.hpp"

namespace ulel::database {

class Database;

/// A change of the RTE within this fraction of the previous value is Steady.
inline constexpr double kRteSteadyFraction = 0.05;

enum class RteTrend { Unknown, Down, Steady, Up };
[[nodiscard]] const char* toText(RteTrend trend) noexcept;  ///< "unknown", "down", "steady", "up"

struct RecentRte {
  std::optional<double> last_percent;
  std::optional<double> previous_percent;
  [[nodiscard]] RteTrend trend() const noexcept;
};

struct PatientOverview {
  Patient patient;
  std::optional<std::string> last_session_at;  ///< ISO-8601 UTC
  int sessions_completed = 0;
  std::array<RecentRte, kJoints> rte{};  ///< shoulder, elbow, wrist
};

/// The patients of `filter`, ordered by identifier; one SQL statement whatever their number.
[[nodiscard]] std::vector<PatientOverview> patientOverview(Database& db, PatientFilter filter = PatientFilter::Active);

}  // namespace ulel::database
