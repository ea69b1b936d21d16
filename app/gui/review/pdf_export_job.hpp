#pragma once
// The GUI's PDF export, without blocking the GUI thread: the report's data is read on a
// worker (its own read-only connection), the charts and pages are painted on the GUI thread
// one step per event-loop turn (Qt Charts needs it; report/progress_pdf.hpp), and the file is
// written on a worker (atomically, report/export_file.hpp). progress() after each stage;
// finished() once, with the outcome. The job deletes itself after finished().
#include <QFutureWatcher>
#include <QLocale>
#include <QObject>
#include <QString>
#include <cstdint>
#include <memory>

#include "report/progress_pdf.hpp"
#include "report/report_data.hpp"

namespace ulel::app {

class PdfExportJob : public QObject {
  Q_OBJECT
 public:
  /// load: the report's reading job (ReportService::reportLoader: the permission already checked), run on a worker.
  PdfExportJob(std::function<report::ReportData()> load, QString path, QString author, QObject* parent = nullptr);
  ~PdfExportJob() override;

  /// Starts the work (returns at once).
  void start();
  /// Steps: reading, each chart and the pages, writing.
  [[nodiscard]] static int totalSteps() noexcept;

 Q_SIGNALS:
  void progress(int done, int total);
  /// ok: the PDF is at path. Otherwise message says why (nothing was written).
  void finished(bool ok, const QString& message, int sessions);

 private:
  void paintStep();
  void fail(const QString& message);

  std::function<report::ReportData()> read_;
  QString path_;
  QString author_;
  std::unique_ptr<report::ProgressPdfBuilder> builder_;
  QFutureWatcher<report::ReportData> load_;
  QFutureWatcher<QString> write_;  // "" or the error
  int sessions_ = 0;
};

}  // namespace ulel::app
