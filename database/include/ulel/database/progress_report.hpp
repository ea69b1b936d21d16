#pragma once
// Progress report data of one patient: one row per session (oldest first) and,
// per joint, the trend of RTE, passive stiffness and viscosity across sessions.
//
// Trend of a metric: over the sessions where it is known, x = the session's
// position in the date-ordered list (0, 1, 2, ...; sessions without the value
// still count as positions), y = the value: least-squares slope dy/dx ("per
// session"), first and last value, and change = last - first. With fewer than
// two values the slope is nullopt.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ulel/database/patients.hpp"
#include "ulel/database/sessions.hpp"

namespace ulel::database {

struct ProgressSessionRow {
  std::int64_t session_id = 0;
  std::string date;  ///< started_at, ISO-8601 UTC
  std::string protocol_id;
  std::string protocol_name;
  std::optional<double> duration_s;
  session::SessionStatus status = session::SessionStatus::Running;
  std::array<JointResult, kJoints> joints{};  ///< RTE, MCV, tau_h peak/RMS, stiffness, viscosity
  std::int64_t samples = 0;                   ///< stored time-series samples
  std::optional<std::string> therapist;       ///< username of the therapist who ran it (nullopt: none recorded)
  std::optional<SessionNote> note;            ///< the therapist's note on the session (newest version)
};

struct MetricTrend {
  int count = 0;  ///< sessions with a value
  std::optional<double> slope_per_session;
  std::optional<double> first;
  std::optional<double> last;
  std::optional<double> change;  ///< last - first
};

struct JointTrend {
  MetricTrend rte_percent;
  MetricTrend stiffness_Nm_per_rad;
  MetricTrend viscosity_Nms_per_rad;
};

struct ProgressReport {
  Patient patient;
  std::vector<ProgressSessionRow> sessions;
  std::array<JointTrend, kJoints> trend{};
};

/// Throws NotFoundError for an unknown patient.
[[nodiscard]] ProgressReport buildProgressReport(Database& db, std::int64_t patient_id);

/// Trend of (x, y) points as defined above (exposed for tests and the GUI).
[[nodiscard]] MetricTrend computeTrend(const std::vector<std::pair<double, double>>& points);

}  // namespace ulel::database
