// The storage service (openStationDatabase): the station's database file opened for the CLI and
// the GUI alike; each refusal is a StorageError with a stable code, and the file is left as it was.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include "storage/station_database.hpp"

namespace ulel::app {
namespace {

std::string codeOf(const QString& path, DatabaseAccess access) {
  try {
    (void)openStationDatabase(path, access);
  } catch (const StorageError& e) {
    EXPECT_FALSE(e.text().isEmpty());
    return e.code();
  }
  return "<opened>";
}

TEST(StorageService, ReadingNeedsAnExistingDatabaseAndCreatesNothing) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("sub/station.db"));
  EXPECT_EQ(codeOf(path, DatabaseAccess::Read), "storage.missing");
  EXPECT_FALSE(QDir(dir.filePath(QStringLiteral("sub"))).exists());
  EXPECT_EQ(codeOf(path, DatabaseAccess::Write), "<opened>");  // creates the file and its folder
  EXPECT_TRUE(QFile::exists(path));
  EXPECT_EQ(codeOf(path, DatabaseAccess::Read), "<opened>");
}

TEST(StorageService, AFolderOrAForeignFileIsRefusedUntouched) {
  QTemporaryDir dir;
  EXPECT_EQ(codeOf(dir.path(), DatabaseAccess::Write), "storage.not_a_file");
  const QString text = dir.filePath(QStringLiteral("notes.txt"));
  QFile f(text);
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write(QByteArray(4096, 'x'));
  f.close();
  EXPECT_EQ(codeOf(text, DatabaseAccess::Write), "storage.not_a_database");
  QFile again(text);
  ASSERT_TRUE(again.open(QIODevice::ReadOnly));
  EXPECT_EQ(again.readAll(), QByteArray(4096, 'x'));
}

TEST(StorageService, AReadOnlyFileIsRefusedForWriting) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("station.db"));
  (void)openStationDatabase(path, DatabaseAccess::Write);
  ASSERT_TRUE(QFile::setPermissions(path, QFile::ReadOwner));
  EXPECT_EQ(codeOf(path, DatabaseAccess::Write), "storage.read_only");
  EXPECT_EQ(codeOf(path, DatabaseAccess::Read), "<opened>");
}

}  // namespace
}  // namespace ulel::app
