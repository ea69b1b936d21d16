#pragma once
// What a progress report shows, read from the database in one go: the same
// database::buildProgressReport() that `ulel report` prints (so the GUI, the PDF and the CLI
// show the same numbers; each session's row carries the therapist's note), each session's safety
// events (trips, spasms, alarms), the clinic's identity (the header, database::ClinicRepository:
// the same in the GUI and in `ulel report --pdf`), and where and when the report was made. Plain data: built on any
// thread, shown on the GUI thread.
#include <QDateTime>
#include <QString>
#include <cstdint>
#include <map>
#include <vector>

#include "ulel/database/clinic.hpp"
#include "ulel/database/progress_report.hpp"
#include "ulel/database/sessions.hpp"

namespace ulel::database {
class Database;
}

namespace ulel::app::report {

struct ReportData {
  database::ProgressReport progress;
  /// Per session id: its stored safety trips (spasms included) and alarms, in time order.
  std::map<std::int64_t, std::vector<database::StoredEvent>> safety_events;
  std::optional<database::ClinicIdentity> clinic;  ///< nullopt: not set by an admin yet
  QString database_path;                           ///< the station's database file
  QDateTime generated_at;                          ///< UTC
};

/// Throws database::NotFoundError for an unknown patient.
[[nodiscard]] ReportData loadReportData(database::Database& db, std::int64_t patient_id);
/// The same on a connection of its own, opened read-only on `database_path` (nothing is
/// written): for a worker thread (a connection belongs to the thread that opened it).
[[nodiscard]] ReportData loadReportData(const QString& database_path, std::int64_t patient_id);

}  // namespace ulel::app::report
