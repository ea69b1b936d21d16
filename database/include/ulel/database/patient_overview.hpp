#pragma once
// What a patient list shows, for every patient in one query: the record, when the patient was
// last seen, how many sessions were completed, and per joint the RTE and the MCV of the last two
// completed sessions, from which the list draws trend arrows.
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
//   mcv[j]              the same for mcv_Nm, the maximal control value max|u| of joint j (N·m):
//                       Down when the last is lower by more than kMcvSteadyFraction (the drive
//                       needed less torque to move the limb along the exercise), Up, Steady, Unknown.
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
/// A change of the MCV within this fraction of the previous value is Steady.
inline constexpr double kMcvSteadyFraction = 0.05;

/// The way a value went between the last two completed sessions (RTE, MCV).
enum class RteTrend { Unknown, Down, Steady, Up };
[[nodiscard]] const char* toText(RteTrend trend) noexcept;  ///< "unknown", "down", "steady", "up"

struct RecentRte {
  std::optional<double> last_percent;
  std::optional<double> previous_percent;
  [[nodiscard]] RteTrend trend() const noexcept;
};

struct RecentMcv {
  std::optional<double> last_Nm;
  std::optional<double> previous_Nm;
  [[nodiscard]] RteTrend trend() const noexcept;
};

/// The trend rule above for any value: Unknown without both, else Down / Up beyond
/// steady_fraction of |previous|, Steady within it.
[[nodiscard]] RteTrend recentTrend(const std::optional<double>& last, const std::optional<double>& previous,
                                   double steady_fraction) noexcept;

struct PatientOverview {
  Patient patient;
  std::optional<std::string> last_session_at;  ///< ISO-8601 UTC
  int sessions_completed = 0;
  std::array<RecentRte, kJoints> rte{};  ///< shoulder, elbow, wrist
  std::array<RecentMcv, kJoints> mcv{};  ///< shoulder, elbow, wrist
};

/// The patients of `filter`, ordered by identifier; one SQL statement whatever their number.
[[nodiscard]] std::vector<PatientOverview> patientOverview(Database& db, PatientFilter filter = PatientFilter::Active);

}  // namespace ulel::database
