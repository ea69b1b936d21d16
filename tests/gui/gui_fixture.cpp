#include "gui_fixture.hpp"

#include <QElapsedTimer>
#include <QSettings>
#include <QTest>

#include "gui/station_window.hpp"
#include "ulel/database/database.hpp"

namespace ulel::app::testing {

void GuiTest::SetUp() {
  ASSERT_TRUE(dir_.isValid());
  QSettings().clear();  // test-mode settings: each test starts from the defaults
  openStation();
}

void GuiTest::TearDown() {
  window_.reset();
  station_.reset();
}

void GuiTest::openStation() {
  window_.reset();
  station_.reset();
  station_ = std::make_unique<Station>(std::make_unique<database::Database>(databasePath().toStdString()));
  window_ = buildStationWindow(*station_);
  window_->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
}

#ifndef ULEL_TEST_TIMEOUT_SCALE
#define ULEL_TEST_TIMEOUT_SCALE 1
#endif

bool GuiTest::waitFor(const std::function<bool()>& pred, int timeout_ms) {
  // Scaled like every test's CTest timeout (ULEL_TEST_TIMEOUT_SCALE, tests/CMakeLists.txt).
  const qint64 limit_ms = qint64{timeout_ms} * ULEL_TEST_TIMEOUT_SCALE;
  QElapsedTimer t;
  t.start();
  while (!pred()) {
    if (t.elapsed() > limit_ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    QTest::qWait(5);
  }
  return true;
}

}  // namespace ulel::app::testing
