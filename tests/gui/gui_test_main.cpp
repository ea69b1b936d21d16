// main() of the GUI tests: the offscreen platform (unless QT_QPA_PLATFORM says otherwise), one
// QApplication for every test, and Qt's test mode for QStandardPaths. QSettings live in a directory
// of this process alone: ctest runs the tests as parallel processes, which would otherwise share
// (and race on) one settings file, and no test reads or writes the user's settings.
#include <gtest/gtest.h>

#include <QApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QStandardPaths::setTestModeEnabled(true);
  QApplication app(argc, argv);
  QTemporaryDir settings_dir;
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_dir.path());
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings_dir.path());
  QCoreApplication::setOrganizationName(QStringLiteral("ulel-gui-tests"));
  QCoreApplication::setApplicationName(QStringLiteral("ulel"));
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
