#include "report/report_service.hpp"

#include "patients/patient_identifier.hpp"
#include "report/clinic_identity.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/sample_reader.hpp"

namespace ulel::app {
namespace {

SessionDetail readDetail(database::Database& db, std::int64_t session_id) {
  const database::SessionRepository sessions(db);
  SessionDetail d;
  d.record = sessions.get(session_id);
  d.samples = database::readSessionSamples(db, session_id);
  d.events = sessions.events(session_id);
  d.timing = sessions.timing(session_id);
  return d;
}

}  // namespace

std::vector<database::Patient> ReportService::patients(const Actor& by) {
  access_.require(by, Permission::ViewReports);
  return patientRepository(db_).list(database::PatientFilter::All);
}

database::Patient ReportService::patientByIdentifier(const Actor& by, const QString& typed) {
  access_.require(by, Permission::ViewReports);
  return patientRepository(db_).getByIdentifier(normalizePatientIdentifier(typed));
}

ProgressReport ReportService::progress(const Actor& by, std::int64_t patient_id) {
  access_.require(by, Permission::ViewReports);
  return database::buildProgressReport(db_, patient_id);
}

std::vector<SessionRecord> ReportService::sessions(const Actor& by, std::int64_t patient_id) {
  access_.require(by, Permission::ViewReports);
  return database::SessionRepository(db_).listByPatient(patient_id);
}

report::ReportData ReportService::reportData(const Actor& by, std::int64_t patient_id) {
  access_.require(by, Permission::ViewReports);
  return report::loadReportData(db_, patient_id);
}

SessionDetail ReportService::sessionDetail(const Actor& by, std::int64_t session_id) {
  access_.require(by, Permission::ViewReports);
  return readDetail(db_, session_id);
}

std::function<report::ReportData()> ReportService::reportLoader(const Actor& by, std::int64_t patient_id) {
  access_.require(by, Permission::ViewReports);
  return [path = QString::fromStdString(db_.path()), patient_id] { return report::loadReportData(path, patient_id); };
}

std::function<SessionDetail()> ReportService::sessionDetailLoader(const Actor& by, std::int64_t session_id) {
  access_.require(by, Permission::ViewReports);
  return [path = db_.path(), session_id] {
    database::Database db(path, database::DatabaseOptions::reader());
    return readDetail(db, session_id);
  };
}

void ReportService::recordExport(const Actor& by, const std::string& subject, const std::string& details) {
  access_.require(by, Permission::ViewReports);
  if (db_.readOnly()) return;
  database::AuditLog(db_).record(by.therapistId(), database::audit_action::kReportExport, subject, details);
}

std::optional<StoredClinicIdentity> ReportService::clinic(const Actor& by) {
  access_.require(by, Permission::ViewReports);
  return clinicIdentity(db_);
}

void ReportService::setClinic(const Actor& by, const std::function<void(ClinicIdentity&)>& change) {
  access_.require(by, Permission::ManageClinic);
  ClinicIdentity identity;
  if (const auto stored = clinicIdentity(db_)) identity = stored->identity;
  change(identity);
  setClinicIdentity(access_, db_, by, identity);
}

}  // namespace ulel::app
