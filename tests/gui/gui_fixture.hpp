#pragma once
// What the GUI tests share: a scratch database in a temporary directory, a station on it and its
// main window (buildStationWindow, as `ulel gui` builds it), and small helpers to find widgets.
#include <gtest/gtest.h>

#include <QApplication>
#include <QTemporaryDir>
#include <QWidget>
#include <memory>

#include "gui/main_window.hpp"
#include "gui/station.hpp"

namespace ulel::app::testing {

class GuiTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  /// A new station and window on the scratch database (the database file stays across calls).
  void openStation();
  [[nodiscard]] QString databasePath() const { return dir_.filePath(QStringLiteral("station.db")); }
  /// The first descendant of the window with this object name and type; fails the test if none.
  template <class W>
  W* find(const QString& object_name) const {
    W* w = window_->findChild<W*>(object_name);
    EXPECT_NE(w, nullptr) << "no widget named " << object_name.toStdString();
    return w;
  }
  /// Processes events until pred() or timeout_ms (simulated sessions run in lockstep: no timing assert).
  bool waitFor(const std::function<bool()>& pred, int timeout_ms = 20000);

  QTemporaryDir dir_;
  std::unique_ptr<Station> station_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace ulel::app::testing
