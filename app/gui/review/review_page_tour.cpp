#include "gui/review/review_page.hpp"

// The screenshot tour of the review screen (`ulel gui --tour DIR`, the tests' tours).
#include <QComboBox>
#include <QDir>
#include <QEventLoop>
#include <QTabWidget>
#include <QTimer>
#include <functional>

#include "gui/station.hpp"

namespace ulel::app {
namespace {

/// Processes events until `done` (the tour's own short waits; the work itself never blocks).
void waitUntil(const std::function<bool()>& done, int timeout_ms = 60000) {
  QEventLoop loop;
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
    if (done()) loop.quit();
  });
  QTimer::singleShot(timeout_ms, &loop, &QEventLoop::quit);
  poll.start(10);
  if (!done()) loop.exec();
}

}  // namespace

void ReviewPage::tour(TourCamera& camera) {
  if (!shown_patient_ && patients_->count() > 0) {
    const auto id = station().currentPatient() ? *station().currentPatient() : patients_->itemData(0).toLongLong();
    showPatient(id);
  }
  waitUntil([this] { return !loading_; });
  tabs_->setCurrentIndex(0);
  camera.shoot(QStringLiteral("review-trends"));
  tabs_->setCurrentIndex(1);
  camera.shoot(QStringLiteral("review-sessions"));
  if (shown_ && !shown_->progress.sessions.empty()) {
    bool shown = false;
    const auto c = connect(this, &ReviewPage::sessionDetailShown, this, [&shown] { shown = true; });
    openSession(shown_->progress.sessions.back().session_id);
    waitUntil([&shown] { return shown; });
    disconnect(c);
    camera.shoot(QStringLiteral("review-session-detail"));
  }
  if (shown_) {
    bool done = false;
    const auto c = connect(this, &ReviewPage::exportFinished, this, [&done] { done = true; });
    exportPdf(QDir(camera.outputDirectory()).filePath(QStringLiteral("report.pdf")));
    waitUntil([&done, this] { return done || !exporting_; });
    disconnect(c);
  }
  tabs_->setCurrentIndex(0);
}

}  // namespace ulel::app
