#include "gui/review/pdf_export_job.hpp"

#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include "report/export_file.hpp"
#include "report/report_text.hpp"
#include "text/error_text.hpp"
#include "ulel/error.hpp"

namespace ulel::app {

PdfExportJob::PdfExportJob(std::function<report::ReportData()> load, QString path, QString author, QObject* parent)
    : QObject(parent), read_(std::move(load)), path_(std::move(path)), author_(std::move(author)) {}

PdfExportJob::~PdfExportJob() {
  load_.waitForFinished();
  write_.waitForFinished();
}

int PdfExportJob::totalSteps() noexcept { return 1 + static_cast<int>(report::kTrendMetrics.size()) + 1 + 1; }

void PdfExportJob::start() {
  try {
    report::checkExportTarget(path_);
  } catch (const report::ExportFileError& e) {
    // Reported from the event loop, like every other outcome.
    QTimer::singleShot(0, this, [this, m = e.message()] { fail(m); });
    return;
  }
  Q_EMIT progress(0, totalSteps());
  connect(&load_, &QFutureWatcher<report::ReportData>::finished, this, [this] {
    try {
      report::ReportData data = load_.result();  // rethrows the worker's exception
      sessions_ = static_cast<int>(data.progress.sessions.size());
      builder_ = std::make_unique<report::ProgressPdfBuilder>(std::move(data), author_);
    } catch (const CodedError& e) {
      fail(errorText(e));
      return;
    } catch (const std::exception& e) {
      fail(QString::fromUtf8(e.what()));
      return;
    }
    Q_EMIT progress(1, totalSteps());
    QTimer::singleShot(0, this, [this] { paintStep(); });
  });
  load_.setFuture(QtConcurrent::run(read_));
}

void PdfExportJob::paintStep() {
  try {
    builder_->step();
  } catch (const std::exception& e) {
    fail(QString::fromUtf8(e.what()));
    return;
  }
  Q_EMIT progress(1 + builder_->stepsDone(), totalSteps());
  if (!builder_->done()) {
    QTimer::singleShot(0, this, [this] { paintStep(); });  // one step per event-loop turn
    return;
  }
  connect(&write_, &QFutureWatcher<QString>::finished, this, [this] {
    const QString error = write_.result();
    if (!error.isEmpty()) {
      fail(error);
      return;
    }
    Q_EMIT progress(totalSteps(), totalSteps());
    Q_EMIT finished(true, path_, sessions_);
    deleteLater();
  });
  write_.setFuture(QtConcurrent::run([path = path_, bytes = builder_->pdf()] {
    try {
      report::writeExportFile(path, bytes);
      return QString();
    } catch (const report::ExportFileError& e) {
      return e.message();
    }
  }));
}

void PdfExportJob::fail(const QString& message) {
  Q_EMIT finished(false, message, sessions_);
  deleteLater();
}

}  // namespace ulel::app
