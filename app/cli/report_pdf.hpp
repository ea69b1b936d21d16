#pragma once
// `ulel report --pdf FILE`: the progress report as the same PDF the GUI exports
// (report/progress_pdf.hpp, the same builder), written atomically; a target that is not a
// regular file, or a folder that cannot be written, is refused with a UsageError (exit 2)
// before anything is read or written.
#include <QString>
#include <cstdint>

#include "access/access_control.hpp"
#include "report/report_service.hpp"

namespace ulel::app {

/// UsageError unless `path` may be written (report/export_file.hpp). Writes nothing.
void checkReportPdfTarget(const QString& path);
/// Builds the PDF of the report `data` (ReportService::reportData) and writes it to `path`; UsageError if it cannot.
void writeReportPdf(const report::ReportData& data, const Actor& actor, const QString& path);
/// Prints where the PDF went and returns the exit code (0).
int reportPdfWritten(const ProgressReport& report, const QString& path);

}  // namespace ulel::app
