#include "gui/review/review_page.hpp"

// The exports: the PDF report, the sessions table and a session's series as CSV (written on a worker),
// each recorded in the audit trail.
#include <QDir>
#include <QFileDialog>
#include <QProgressBar>
#include <QtConcurrent/QtConcurrentRun>

#include "gui/review/pdf_export_job.hpp"
#include "gui/review/session_detail_view.hpp"
#include "gui/station.hpp"
#include "report/csv_export.hpp"
#include "report/export_file.hpp"

namespace ulel::app {

void ReviewPage::askForFile(const QString& object_name, const QString& caption, const QString& filter,
                            const QString& suggested, void (ReviewPage::*then)(const QString&)) {
  if (station().activeSession() != nullptr) return;  // no dialog may cover the e-stop
  auto* dialog = new QFileDialog(this, caption, QDir::homePath(), filter);
  dialog->setObjectName(object_name);
  dialog->setOption(QFileDialog::DontUseNativeDialog);  // the same widgets everywhere (and in the tests)
  dialog->setAcceptMode(QFileDialog::AcceptSave);
  dialog->setFileMode(QFileDialog::AnyFile);
  dialog->setDefaultSuffix(filter.contains(QLatin1String("pdf")) ? QStringLiteral("pdf") : QStringLiteral("csv"));
  dialog->selectFile(suggested);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QFileDialog::fileSelected, this, [this, then](const QString& file) { (this->*then)(file); });
  // A session started meanwhile closes the dialog (nothing may cover the e-stop).
  connect(&station(), &Station::activeSessionChanged, dialog, [dialog](bool running) {
    if (running) dialog->reject();
  });
  dialog->open();
}

void ReviewPage::exportPdf(const QString& path) {
  QString why;
  if (!shown_ || exporting_ || !mayViewReports(&why)) {
    if (!why.isEmpty()) showStatus(why, true);
    return;
  }
  exporting_ = true;
  const auto& actor = *station().actor();
  const QString author = actor.account() ? QString::fromStdString(actor.account()->display_name) : tr("setup mode");
  auto* job = new PdfExportJob(station().services().reports().reportLoader(actor, shown_->progress.patient.id), path,
                               author, this);
  progress_->setRange(0, PdfExportJob::totalSteps());
  progress_->setValue(0);
  progress_->setVisible(true);
  showStatus(tr("Writing the PDF report…"), false);
  connect(job, &PdfExportJob::progress, this, [this](int done, int total) {
    progress_->setRange(0, total);
    progress_->setValue(done);
  });
  connect(job, &PdfExportJob::finished, this,
          [this, patient = shown_->progress.patient.data.identifier](bool ok, const QString& message, int sessions) {
            if (ok)
              audit(QStringLiteral("patient:%1").arg(QString::fromStdString(patient)),
                    QStringLiteral("PDF, %1 session(s) to %2").arg(sessions).arg(message));
            exportDone(ok, message);
          });
  updateActions();
  job->start();
}

void ReviewPage::exportSessionsCsv(const QString& path) {
  QString why;
  if (!shown_ || exporting_ || !mayViewReports(&why)) {
    if (!why.isEmpty()) showStatus(why, true);
    return;
  }
  const auto& p = shown_->progress;
  writeInBackground(path, report::sessionsCsv(p),
                    QStringLiteral("patient:%1").arg(QString::fromStdString(p.patient.data.identifier)),
                    QStringLiteral("CSV, %1 session(s) to %2").arg(p.sessions.size()).arg(path));
}

void ReviewPage::exportSeriesCsv(const QString& path) {
  QString why;
  if (!detail_->detail() || exporting_ || !mayViewReports(&why)) {
    if (!why.isEmpty()) showStatus(why, true);
    return;
  }
  const auto& d = *detail_->detail();
  // Encoding a long session's series takes a while: on the worker too.
  exporting_ = true;
  setBusy(true, tr("Writing the CSV file…"));
  updateActions();
  const QString subject = QStringLiteral("session:%1").arg(d.record.id);
  const QString details = QStringLiteral("series CSV, %1 samples to %2").arg(d.samples.size()).arg(path);
  connect(&file_write_, &QFutureWatcher<QString>::finished, this, [this, subject, details, path] {
    disconnect(&file_write_, &QFutureWatcher<QString>::finished, this, nullptr);
    const QString error = file_write_.result();
    if (error.isEmpty()) audit(subject, details);
    exportDone(error.isEmpty(), error.isEmpty() ? path : error);
  });
  file_write_.setFuture(QtConcurrent::run([path, samples = d.samples] {
    try {
      report::writeExportFile(path, report::seriesCsv(samples));
      return QString();
    } catch (const report::ExportFileError& e) {
      return e.message();
    }
  }));
}

void ReviewPage::writeInBackground(const QString& path, QByteArray bytes, const QString& audit_subject,
                                   const QString& audit_details) {
  exporting_ = true;
  setBusy(true, tr("Writing the CSV file…"));
  updateActions();
  connect(&file_write_, &QFutureWatcher<QString>::finished, this, [this, path, audit_subject, audit_details] {
    disconnect(&file_write_, &QFutureWatcher<QString>::finished, this, nullptr);
    const QString error = file_write_.result();
    if (error.isEmpty()) audit(audit_subject, audit_details);
    exportDone(error.isEmpty(), error.isEmpty() ? path : error);
  });
  file_write_.setFuture(QtConcurrent::run([path, bytes = std::move(bytes)] {
    try {
      report::writeExportFile(path, bytes);
      return QString();
    } catch (const report::ExportFileError& e) {
      return e.message();
    }
  }));
}

void ReviewPage::exportDone(bool ok, const QString& path_or_message) {
  exporting_ = false;
  setBusy(false);
  showStatus(ok ? tr("Written: %1").arg(QDir::toNativeSeparators(path_or_message))
                : tr("Not exported: %1").arg(path_or_message),
             !ok);
  updateActions();
  Q_EMIT exportFinished(ok, path_or_message);
}

void ReviewPage::audit(const QString& subject, const QString& details) {
  try {
    const auto& actor = station().actor();
    if (!actor) return;
    station().services().reports().recordExport(*actor, subject.toStdString(), details.toStdString());
  } catch (const std::exception& e) {
    showStatus(tr("The export was not recorded in the audit trail: %1").arg(QString::fromUtf8(e.what())), true);
  }
}

}  // namespace ulel::app
