#pragma once
// The progress review (navigation "Review"): for the station's current patient (or the one
// chosen in the page's patient picker) the trends across sessions of RTE, MCV, τh RMS and
// peak, passive stiffness and viscosity per joint (dated charts), the sessions table, a
// session's detail (zoomable series, events, timing), the therapist's notes (the patient record's
// and each session's), and the exports: the PDF report (the
// same builder as `ulel report --pdf`), the sessions table as CSV, a session's series as CSV.
// The numbers are ReportService's (database::buildProgressReport()), the ones `ulel report` prints.
//
// Every query runs on a worker thread on its own read-only connection, the PDF's charts and
// pages are painted one step per event-loop turn, with a progress bar. No modal dialog while
// a session runs: the exports (which ask for a file) wait until it has ended.
#include <QFutureWatcher>
#include <QPointer>
#include <cstdint>
#include <optional>

#include "gui/review/session_detail.hpp"
#include "gui/station_page.hpp"
#include "report/report_data.hpp"

QT_BEGIN_NAMESPACE
class QComboBox;
class QFileDialog;
class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QTabWidget;
class QTableView;
QT_END_NAMESPACE

namespace ulel::app {

class SessionDetailView;
class SessionsTableModel;
class TrendsView;

class ReviewPage : public StationPage {
  Q_OBJECT
 public:
  explicit ReviewPage(Station& station, QWidget* parent = nullptr);
  ~ReviewPage() override;

  [[nodiscard]] QString title() const override { return tr("Review"); }
  void retranslate() override;
  void activated() override;
  void tour(TourCamera& camera) override;

  /// Shows the patient (database row id): loads the report on a worker; trendsShown() follows.
  void showPatient(std::int64_t patient_id);
  /// Loads session `id` into the detail view (on a worker); sessionDetailShown() follows.
  void openSession(std::int64_t session_id);
  /// The exports, to a path chosen already (the buttons ask with a file dialog first).
  void exportPdf(const QString& path);
  void exportSessionsCsv(const QString& path);
  void exportSeriesCsv(const QString& path);

  [[nodiscard]] std::optional<std::int64_t> shownPatient() const noexcept { return shown_patient_; }
  [[nodiscard]] TrendsView* trends() const noexcept { return trends_; }
  [[nodiscard]] SessionsTableModel* sessionsModel() const noexcept { return model_; }
  [[nodiscard]] SessionDetailView* detailView() const noexcept { return detail_; }

 Q_SIGNALS:
  /// The trends and the sessions table show `patient_id`'s report.
  void trendsShown(std::int64_t patient_id);
  void sessionDetailShown(std::int64_t session_id);
  /// An export ended: ok, and the file or why it failed.
  void exportFinished(bool ok, const QString& path_or_message);

 private:
  void refreshPatients();
  void updateActions();
  void askForFile(const QString& object_name, const QString& caption, const QString& filter, const QString& suggested,
                  void (ReviewPage::*then)(const QString&));
  void writeInBackground(const QString& path, QByteArray bytes, const QString& audit_subject,
                         const QString& audit_details);
  void exportDone(bool ok, const QString& path_or_message);
  void audit(const QString& subject, const QString& details);
  [[nodiscard]] bool mayViewReports(QString* why) const;
  void setBusy(bool busy, const QString& status = {});
  void showStatus(const QString& text, bool error);
  void showSummary();
  /// The patient record's notes and the sessions' notes of the shown report.
  void showNotes();

  QComboBox* patients_ = nullptr;
  QLabel* patient_label_ = nullptr;
  QLabel* summary_ = nullptr;
  QPushButton* export_pdf_ = nullptr;
  QPushButton* export_csv_ = nullptr;
  QPushButton* open_session_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  TrendsView* trends_ = nullptr;
  SessionsTableModel* model_ = nullptr;
  QTableView* table_ = nullptr;
  QLabel* notes_title_ = nullptr;
  QPlainTextEdit* notes_ = nullptr;
  SessionDetailView* detail_ = nullptr;

  std::optional<std::int64_t> shown_patient_;
  std::optional<report::ReportData> shown_;
  std::uint64_t generation_ = 0;
  QFutureWatcher<report::ReportData> report_load_;
  QFutureWatcher<SessionDetail> detail_load_;
  QFutureWatcher<QString> file_write_;
  bool exporting_ = false;
  bool loading_ = false;
};

}  // namespace ulel::app
