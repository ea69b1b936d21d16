// The settings page: a live language switch (the main window's and a page's visible texts change
// at once, no restart), the auto-logoff minutes and the recording rate kept in the settings, and
// the units shown as fixed degrees; saving the station's robot reads its device file and writes
// the approval off the GUI thread.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTest>
#include <QTimer>
#include <cerrno>
#include <chrono>
#include <future>
#include <thread>
#include <tuple>

#include "gui/shell/settings_page.hpp"
#include "gui/station.hpp"
#include "gui_fixture.hpp"

namespace ulel::app::testing {
namespace {

class ShellSettingsTest : public GuiTest {
 protected:
  void SetUp() override {
    GuiTest::SetUp();
    station_->logIn(Actor::setupMode());
  }
  void TearDown() override {
    QSettings().clear();
    station_->applyLanguage();  // back to the default language for the next test
    GuiTest::TearDown();
  }
  SettingsPage* page() const { return find<SettingsPage>(QStringLiteral("settings")); }
  QStringList navigationTexts() const {
    QStringList t;
    auto* nav = find<QListWidget>(QStringLiteral("navigation"));
    for (int i = 0; nav != nullptr && i < nav->count(); ++i) t << nav->item(i)->text();
    return t;
  }
};

TEST_F(ShellSettingsTest, SwitchingToFrenchRetranslatesTheWindowAndThePageAtOnce) {
  ASSERT_NE(page(), nullptr);
  ASSERT_TRUE(window_->showPage(page()));
  auto* log_off = find<QPushButton>(QStringLiteral("logOffButton"));
  auto* units = find<QLabel>(QStringLiteral("unitsLabel"));
  ASSERT_NE(log_off, nullptr);
  ASSERT_NE(units, nullptr);
  EXPECT_EQ(log_off->text(), QStringLiteral("Log off"));
  EXPECT_EQ(window_->windowTitle(), QStringLiteral("ULEL therapy station"));
  EXPECT_TRUE(navigationTexts().contains(QStringLiteral("Settings")));
  EXPECT_TRUE(units->text().startsWith(QStringLiteral("Angles in degrees")));

  auto* language = find<QComboBox>(QStringLiteral("languageCombo"));
  ASSERT_NE(language, nullptr);
  language->setCurrentIndex(language->findData(QStringLiteral("fr")));
  QCoreApplication::processEvents();  // LanguageChange events are posted

  EXPECT_EQ(station_->settings().language, QStringLiteral("fr"));
  EXPECT_EQ(log_off->text(), QStringLiteral("Se déconnecter"));
  EXPECT_EQ(window_->windowTitle(), QStringLiteral("Poste de thérapie ULEL"));
  EXPECT_TRUE(navigationTexts().contains(QStringLiteral("Paramètres"))) << navigationTexts().join(',').toStdString();
  EXPECT_EQ(page()->title(), QStringLiteral("Paramètres"));
  EXPECT_TRUE(units->text().startsWith(QStringLiteral("Angles en degrés"))) << units->text().toStdString();
  EXPECT_EQ(QSettings().value(QStringLiteral("gui/language")).toString(), QStringLiteral("fr"));

  language->setCurrentIndex(language->findData(QStringLiteral("en")));
  QCoreApplication::processEvents();
  EXPECT_EQ(log_off->text(), QStringLiteral("Log off"));
  EXPECT_TRUE(navigationTexts().contains(QStringLiteral("Settings")));
}

TEST_F(ShellSettingsTest, AutoLogoffAndRecordingRateAreKept) {
  auto* logoff = find<QSpinBox>(QStringLiteral("autoLogoffSpin"));
  auto* rate = find<QComboBox>(QStringLiteral("recordingRateCombo"));
  ASSERT_NE(logoff, nullptr);
  ASSERT_NE(rate, nullptr);
  EXPECT_EQ(logoff->value(), 10);
  EXPECT_EQ(rate->currentData().toInt(), 100);
  logoff->setValue(25);
  rate->setCurrentIndex(rate->findData(1000));
  EXPECT_EQ(station_->settings().auto_logoff_min, 25);
  EXPECT_EQ(station_->settings().recording_rate_hz, 1000);
  logoff->setValue(0);  // below the spin box's range: clamped to 1
  EXPECT_EQ(station_->settings().auto_logoff_min, 1);
  openStation();  // a new station reads them back
  EXPECT_EQ(station_->settings().auto_logoff_min, 1);
  EXPECT_EQ(station_->settings().recording_rate_hz, 1000);
}

TEST_F(ShellSettingsTest, TheStationsRobotIsStoredByTheBackendTablesNameAndOldNamesAreMigrated) {
  // The names stored before the backend table (backend_kind.hpp): "can", "simulated".
  for (const auto& [stored, can, migrated] :
       {std::tuple{"can", true, "canopen"}, std::tuple{"simulated", false, "sim"},
        std::tuple{"canopen", true, "canopen"}, std::tuple{"sim", false, "sim"}}) {
    QSettings().setValue(QStringLiteral("robot/backend"), QString::fromLatin1(stored));
    openStation();
    EXPECT_EQ(station_->settings().robot.can, can) << stored;
    station_->setSettings(station_->settings());  // saved again: by the table's name
    EXPECT_EQ(QSettings().value(QStringLiteral("robot/backend")).toString(), QString::fromLatin1(migrated)) << stored;
  }
  EXPECT_EQ(storedBackend(QString()), session::BackendKind::Sim);
  EXPECT_EQ(storedBackend(QStringLiteral("unknown")), session::BackendKind::Sim);
}

TEST_F(ShellSettingsTest, SavingTheRobotRunsOffTheGuiThreadAndShowsItsResultAfterwards) {
  ASSERT_TRUE(window_->showPage(page()));
  auto* kind = find<QComboBox>(QStringLiteral("robotBackendCombo"));
  auto* interface = find<QLineEdit>(QStringLiteral("robotInterfaceEdit"));
  auto* file = find<QLineEdit>(QStringLiteral("robotDeviceConfigEdit"));
  auto* save = find<QPushButton>(QStringLiteral("robotSaveButton"));
  auto* status = find<QLabel>(QStringLiteral("robotStatus"));
  ASSERT_TRUE(kind && interface && file && save && status);
  kind->setCurrentIndex(kind->findData(QStringLiteral("canopen")));
  interface->setText(QStringLiteral("can1"));
  // The device file is a FIFO: reading it waits until this test writes it, so the save stays in
  // progress exactly as long as the test wants (a slow disk, a network share).
  const QString fifo = dir_.filePath(QStringLiteral("robot-device.json"));
  ASSERT_EQ(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
  file->setText(fifo);
  QFile example(QStringLiteral(ULEL_SOURCE_DIR "/hardware/examples/device-config.json"));
  ASSERT_TRUE(example.open(QIODevice::ReadOnly));
  const QByteArray device = example.readAll();
  std::promise<void> release;
  // The writer: waits for the save to open the FIFO, and to be released; writes the device file,
  // puts a regular copy in the FIFO's place (for the pages that read the station's robot later),
  // and closes: the save reads one copy, to its end.
  std::thread writer([&fifo, &device, released = release.get_future()] {
    int fd = -1;
    for (int i = 0; i < 2000 && fd < 0; ++i) {  // until the save opens it for reading (at most 10 s)
      fd = ::open(QFile::encodeName(fifo).constData(), O_WRONLY | O_NONBLOCK);
      if (fd < 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    // Released by the test; a save on the GUI thread never lets it, so it gives up after 3 s.
    (void)released.wait_for(std::chrono::seconds(3));
    QFile copy(fifo + QStringLiteral(".copy"));
    if (copy.open(QIODevice::WriteOnly)) {
      copy.write(device);
      copy.close();
      (void)::rename(QFile::encodeName(copy.fileName()).constData(), QFile::encodeName(fifo).constData());
    }
    if (fd < 0) return;
    ::fcntl(fd, F_SETFL, 0);
    (void)!::write(fd, device.constData(), static_cast<std::size_t>(device.size()));
    ::close(fd);
  });

  QTest::mouseClick(save, Qt::LeftButton);
  // In progress: the page says so, the robot's controls are disabled, and the event loop runs.
  EXPECT_FALSE(save->isEnabled());
  EXPECT_FALSE(kind->isEnabled());
  EXPECT_TRUE(status->text().startsWith(QStringLiteral("Checking the device file"))) << status->text().toStdString();
  int ticks = 0;
  QTimer timer;
  timer.setInterval(10);
  QObject::connect(&timer, &QTimer::timeout, [&ticks] { ++ticks; });
  timer.start();
  EXPECT_TRUE(waitFor([&ticks] { return ticks >= 10; }, 5000));
  EXPECT_FALSE(save->isEnabled()) << "the save ended before the device file was written";
  EXPECT_FALSE(station_->settings().robot.can);  // nothing kept yet

  release.set_value();
  EXPECT_TRUE(waitFor([save] { return save->isEnabled(); }, 10000));
  EXPECT_TRUE(status->text().startsWith(QStringLiteral("Saved: "))) << status->text().toStdString();
  EXPECT_TRUE(status->text().contains(QStringLiteral("approved"))) << status->text().toStdString();
  EXPECT_TRUE(station_->settings().robot.can);
  EXPECT_EQ(station_->settings().robot.device_config, fifo);
  EXPECT_EQ(station_->services().devices().approvals(*station_->actor()).size(), 1U);
  writer.join();
}

}  // namespace
}  // namespace ulel::app::testing
