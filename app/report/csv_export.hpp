#pragma once
// CSV exports of the review (RFC 4180: comma-separated, CRLF, UTF-8, quoted where needed),
// machine-readable whatever the GUI's language: stable English column names with the SI unit
// in the name, numbers with a '.' and the shortest text that reads back to the same double,
// times as stored (ISO-8601 UTC), an empty field where a value is null. A text field that a
// spreadsheet would run as a formula (leading = + - @) gets a leading apostrophe.
#include <QByteArray>
#include <vector>

#include "ulel/database/progress_report.hpp"
#include "ulel/database/sample_encoding.hpp"

namespace ulel::app::report {

/// One row per session (oldest first): session_id, started_at, protocol_id, protocol_name,
/// therapist, status, duration_s, samples, then per joint (shoulder, elbow, wrist)
/// rte_percent_<joint>, mcv_Nm_<joint>, tau_h_rms_Nm_<joint>, tau_h_peak_Nm_<joint>,
/// stiffness_Nm_per_rad_<joint>, viscosity_Nms_per_rad_<joint>.
[[nodiscard]] QByteArray sessionsCsv(const database::ProgressReport& progress);
/// One row per stored sample: t_s, phase, safety_flags, then per joint q_rad_<joint>,
/// qd_rad_<joint> (reference), u_Nm_<joint>, tau_h_hat_Nm_<joint>.
[[nodiscard]] QByteArray seriesCsv(const std::vector<database::RecordedSample>& samples);

}  // namespace ulel::app::report
