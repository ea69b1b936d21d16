#pragma once
// What the report, review, PDF and CSV pages read, as a service for every front end: the
// patients, a patient's progress report and its sessions' safety events, one session's detail
// (row, stored series, events, timing), the clinic's identity of the reports' header, and the
// audit row of an export. Reading needs ViewReports, setting the clinic ManageClinic; refusals
// are AccessDenied (audited), or database::DatabaseError (NotFoundError for an unknown id).
//
// The long reads (a progress report, a session's series) run on a worker thread: the loaders
// below check the permission at once, on the caller's connection, and return the job that
// reads on a read-only connection of its own.
#include <QString>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "access/access_control.hpp"
#include "report/report_data.hpp"
#include "ulel/database/clinic.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/progress_report.hpp"
#include "ulel/database/sample_encoding.hpp"
#include "ulel/database/sessions.hpp"

namespace ulel::app {

// The report records, for the front ends (which include no ulel/database/ header).
using ProgressReport = database::ProgressReport;
using ProgressSessionRow = database::ProgressSessionRow;
using SessionRecord = database::SessionRecord;
using RecordedSample = database::RecordedSample;
using StoredEvent = database::StoredEvent;
using ClinicIdentity = database::ClinicIdentity;
using StoredClinicIdentity = database::StoredClinicIdentity;
using database::kMaxClinicContactCharacters;
using database::kMaxClinicNameCharacters;

/// One recorded session as the review's detail view shows it.
struct SessionDetail {
  SessionRecord record;
  std::vector<RecordedSample> samples;
  std::vector<StoredEvent> events;
  std::optional<session::TimingStatistics> timing;
};

class ReportService {
 public:
  ReportService(database::Database& db, AccessControl& access) : db_(db), access_(access) {}

  /// The rule of every read below alone (a front end checks it before it offers an export).
  void requireMayView(const Actor& by) { access_.require(by, Permission::ViewReports); }
  /// Every patient, archived ones too, by identifier (ViewReports).
  [[nodiscard]] std::vector<database::Patient> patients(const Actor& by);
  /// The patient the identifier as typed names (normalized, found without regard to case).
  [[nodiscard]] database::Patient patientByIdentifier(const Actor& by, const QString& typed);
  /// The patient's progress report (ViewReports).
  [[nodiscard]] ProgressReport progress(const Actor& by, std::int64_t patient_id);
  /// The patient's recorded sessions, oldest first (ViewReports).
  [[nodiscard]] std::vector<SessionRecord> sessions(const Actor& by, std::int64_t patient_id);
  /// Everything a report shows: the progress, each session's safety trips and alarms, the clinic.
  [[nodiscard]] report::ReportData reportData(const Actor& by, std::int64_t patient_id);
  /// One session's detail (ViewReports).
  [[nodiscard]] SessionDetail sessionDetail(const Actor& by, std::int64_t session_id);

  /// ViewReports now; the job reads the report on a read-only connection of its own.
  [[nodiscard]] std::function<report::ReportData()> reportLoader(const Actor& by, std::int64_t patient_id);
  /// ViewReports now; the job reads the session's detail on a read-only connection of its own.
  [[nodiscard]] std::function<SessionDetail()> sessionDetailLoader(const Actor& by, std::int64_t session_id);

  /// Records that `by` exported a report of `subject` ('report.export'; nothing on a read-only
  /// database, which is opened so only while it has no accounts).
  void recordExport(const Actor& by, const std::string& subject, const std::string& details);

  /// The clinic's identity of the reports' header (ViewReports). nullopt: not set yet.
  [[nodiscard]] std::optional<StoredClinicIdentity> clinic(const Actor& by);
  /// Sets what `change` makes of the stored identity (ManageClinic; validated, audited).
  void setClinic(const Actor& by, const std::function<void(ClinicIdentity&)>& change);

 private:
  database::Database& db_;
  AccessControl& access_;
};

}  // namespace ulel::app
