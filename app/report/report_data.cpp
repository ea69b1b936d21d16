#include "report/report_data.hpp"

#include <QFileInfo>

#include "ulel/database/database.hpp"

namespace ulel::app::report {

ReportData loadReportData(database::Database& db, std::int64_t patient_id) {
  ReportData d;
  d.progress = database::buildProgressReport(db, patient_id);
  const database::SessionRepository sessions(db);
  for (const auto& s : d.progress.sessions) {
    auto& list = d.safety_events[s.session_id];
    for (auto& e : sessions.events(s.session_id))
      if (e.kind == session::EventKind::SafetyTrip || e.kind == session::EventKind::Alarm) list.push_back(std::move(e));
  }
  if (auto clinic = database::ClinicRepository(db).get()) d.clinic = std::move(clinic->identity);
  d.database_path = QFileInfo(QString::fromStdString(db.path())).absoluteFilePath();
  d.generated_at = QDateTime::currentDateTimeUtc();
  return d;
}

ReportData loadReportData(const QString& database_path, std::int64_t patient_id) {
  database::Database db(database_path.toStdString(), database::DatabaseOptions::reader());
  return loadReportData(db, patient_id);
}

}  // namespace ulel::app::report
