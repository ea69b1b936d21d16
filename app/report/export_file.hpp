#pragma once
// Writing an exported file (PDF report, CSV) safely: the target must name a regular file or
// nothing yet (a directory, device, FIFO or symbolic link is refused, as is a read-only file
// or a missing folder), and the bytes go to a temporary file beside it that replaces the
// target by an atomic rename once complete and flushed to disk (QSaveFile): a crash or a full
// disk never leaves a half-written report, and a refused export changes nothing.
#include <QByteArray>
#include <QString>
#include <stdexcept>

namespace ulel::app::report {

/// Why an export was refused or failed; message() is in the reader's language.
class ExportFileError : public std::runtime_error {
 public:
  explicit ExportFileError(const QString& message) : std::runtime_error(message.toStdString()), message_(message) {}
  [[nodiscard]] const QString& message() const noexcept { return message_; }

 private:
  QString message_;
};

/// Throws ExportFileError unless `path` may be written (see above). Writes nothing.
void checkExportTarget(const QString& path);
/// checkExportTarget(), then the atomic write. Throws ExportFileError.
void writeExportFile(const QString& path, const QByteArray& bytes);

}  // namespace ulel::app::report
