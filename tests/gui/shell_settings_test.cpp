// The settings page: a live language switch (the main window's and a page's visible texts change
// at once, no restart), the auto-logoff minutes and the recording rate kept in the settings, and
// the units shown as fixed degrees.
#include <QComboBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTest>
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

}  // namespace
}  // namespace ulel::app::testing
