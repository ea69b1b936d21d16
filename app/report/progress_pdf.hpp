#pragma once
// The progress report as a PDF, built by one class for the GUI's export and for
// `ulel report --pdf` (the same bytes' content from the same data): the clinic header (the
// clinic's name and contact line as an admin set them, else "ULEL therapy station"; the
// database, when and by whom), the patient, each session's table (date, protocol, therapist,
// status, duration, per joint RTE, MCV, τh RMS and peak, k and b, and the therapist's note on
// the session), its safety events, the trend across sessions, the six trend charts
// (trend_chart.hpp) and the therapist's notes of the patient record. Numbers and dates in the locale's format; text in
// the reader's language (translation context "ProgressPdf").
//
// Threads: GUI thread (Qt Charts draws through QGraphicsView). The work is cut into steps so
// that a GUI can run one step per event-loop turn and show the progress: one step per trend
// chart, then one that lays out the pages and prints them into the PDF (in memory). The data
// query (report_data.hpp) and the file write (export_file.hpp) can run on a worker.
#include <QByteArray>
#include <QImage>
#include <QLocale>
#include <QString>
#include <vector>

#include "report/report_data.hpp"

namespace ulel::app::report {

class ProgressPdfBuilder {
 public:
  /// `author`: who exports it. The header is data.clinic's.
  ProgressPdfBuilder(ReportData data, QString author, QLocale locale = QLocale());

  [[nodiscard]] int stepCount() const noexcept;
  [[nodiscard]] int stepsDone() const noexcept { return steps_done_; }
  [[nodiscard]] bool done() const noexcept { return steps_done_ >= stepCount(); }
  /// Runs the next step (no-op once done()).
  void step();
  /// Every remaining step.
  void buildAll();
  /// The PDF, once done().
  [[nodiscard]] const QByteArray& pdf() const noexcept { return pdf_; }
  /// The document's HTML (what the PDF lays out), once done().
  [[nodiscard]] const QString& html() const noexcept { return html_; }
  [[nodiscard]] const ReportData& data() const noexcept { return data_; }

 private:
  [[nodiscard]] QString buildHtml() const;
  void renderChart(std::size_t index);
  void printDocument();

  ReportData data_;
  QString author_;
  QLocale locale_;
  std::vector<QImage> charts_;
  int steps_done_ = 0;
  QString html_;
  QByteArray pdf_;
};

/// The whole PDF of `data`, written atomically to `path` (export_file.hpp; throws ExportFileError).
void writeProgressPdf(const ReportData& data, const QString& author, const QString& path,
                      const QLocale& locale = QLocale());

}  // namespace ulel::app::report
