#include "cli/report_pdf.hpp"

#include <QCoreApplication>

#include "cli/cli_support.hpp"
#include "cli/terminal_text.hpp"
#include "report/export_file.hpp"
#include "report/progress_pdf.hpp"
#include "report/report_data.hpp"

namespace ulel::app {

void checkReportPdfTarget(const QString& path) {
  try {
    report::checkExportTarget(path);
  } catch (const report::ExportFileError& e) {
    throw UsageError(UiText(e.message()));  // already in the reader's language
  }
}

void writeReportPdf(const report::ReportData& data, const Actor& actor, const QString& path) {
  const QString author = actor.account() ? QString::fromStdString(actor.account()->display_name)
                                         : QCoreApplication::translate("ReportPdf", "setup mode");
  try {
    report::writeProgressPdf(data, author, path);
  } catch (const report::ExportFileError& e) {
    throw UsageError(UiText(e.message()));  // already in the reader's language
  }
}

int reportPdfWritten(const ProgressReport& report, const QString& path) {
  printOut(QCoreApplication::translate("ReportPdf", "wrote the progress report of %1 (%2 session(s)) to %3")
               .arg(escapeForTerminal(QString::fromStdString(report.patient.data.identifier)))
               .arg(report.sessions.size())
               .arg(escapeForTerminal(path)) +
           QLatin1Char('\n'));
  return 0;
}

}  // namespace ulel::app
