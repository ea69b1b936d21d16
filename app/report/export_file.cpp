#include "report/export_file.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QSaveFile>

namespace ulel::app::report {

void checkExportTarget(const QString& path) {
  if (path.isEmpty() || path.endsWith(QLatin1Char('/')))
    throw ExportFileError(QCoreApplication::translate("ExportFile", "'%1' does not name a file").arg(path));
  const QFileInfo info(path);
  if (info.isSymLink())
    throw ExportFileError(
        QCoreApplication::translate("ExportFile", "'%1' is a symbolic link, not a regular file; not replaced")
            .arg(path));
  if (info.exists() && info.isDir())
    throw ExportFileError(
        QCoreApplication::translate("ExportFile", "'%1' is a directory, not a regular file; not replaced").arg(path));
  if (info.exists() && !info.isFile())
    throw ExportFileError(
        QCoreApplication::translate("ExportFile", "'%1' is not a regular file; not replaced").arg(path));
  if (info.exists() && !info.isWritable())
    throw ExportFileError(QCoreApplication::translate("ExportFile", "'%1' is read-only; not replaced").arg(path));
  const QFileInfo dir(info.absolutePath());
  if (!dir.exists() || !dir.isDir())
    throw ExportFileError(
        QCoreApplication::translate("ExportFile", "cannot write '%1': no folder '%2'").arg(path, dir.filePath()));
  if (!dir.isWritable())
    throw ExportFileError(
        QCoreApplication::translate("ExportFile", "cannot write '%1': the folder is not writable").arg(path));
}

void writeExportFile(const QString& path, const QByteArray& bytes) {
  checkExportTarget(path);
  QSaveFile out(path);
  if (!out.open(QIODevice::WriteOnly) || out.write(bytes) != bytes.size() || !out.commit())
    throw ExportFileError(
        QCoreApplication::translate("ExportFile", "cannot write '%1': %2").arg(path, out.errorString()));
}

}  // namespace ulel::app::report
