// The session screen's tour: a short lockstep session shot before the start, mid-session (paused,
// plots filled) and after the end. The PNGs go to a scratch directory (or ULEL_SESSION_TOUR_DIR,
// to look at them).
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QSettings>
#include <QTest>

#include "gui/session/live_plot.hpp"
#include "session_gui_helpers.hpp"

namespace ulel::app::testing {
namespace {

class DirCamera : public TourCamera {
 public:
  DirCamera(QWidget* window, QString dir) : window_(window), dir_(std::move(dir)) {}
  void shoot(const QString& name) override {
    const QString path = QDir(dir_).filePath(name + QStringLiteral(".png"));
    EXPECT_TRUE(window_->grab().save(path)) << path.toStdString();
    shots.push_back(name);
  }
  [[nodiscard]] QString outputDirectory() const override { return dir_; }
  std::vector<QString> shots;

 private:
  QWidget* window_;
  QString dir_;
};

using SessionTourTest = SessionGuiTest;

TEST_F(SessionTourTest, ShootsBeforeDuringAndAfterASession) {
  const QString dir = qEnvironmentVariableIsSet("ULEL_SESSION_TOUR_DIR") ? qEnvironmentVariable("ULEL_SESSION_TOUR_DIR")
                                                                         : dir_.filePath(QStringLiteral("tour"));
  ASSERT_TRUE(QDir().mkpath(dir));
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("long")));
  page_->setClockMode(session::ClockMode::WallClock);
  DirCamera camera(window_.get(), dir);
  page_->tour(camera);
  EXPECT_EQ(page_->clockMode(), session::ClockMode::WallClock);  // the tour's lockstep was its own
  // The session on the simulated arm, then the station's robot: simulated drives checked, then one in fault.
  const std::vector<QString> expected = {
      QStringLiteral("session-precheck"),    QStringLiteral("session-running"),
      QStringLiteral("session-outcome"),     QStringLiteral("session-robot-checking"),
      QStringLiteral("session-robot-check"), QStringLiteral("session-robot-fault")};
  ASSERT_EQ(camera.shots, expected);
  for (const QString& name : camera.shots) {
    const QImage img(QDir(dir).filePath(name + QStringLiteral(".png")));
    EXPECT_GE(img.width(), 1024) << name.toStdString();
  }
  EXPECT_GT(page_->plot()->samplesShown(), 1000u);
  ASSERT_TRUE(page_->outcome().has_value());
  EXPECT_EQ(page_->outcome()->summary.status, session::SessionStatus::Completed);  // paused and resumed
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions WHERE status = 'completed'"), 1);
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 1) << "the robot's part of the tour runs no session";
  // The tour's robot was its own: the station's settings have none, the page is back on the simulated arm.
  EXPECT_FALSE(page_->robotChosen());
  EXPECT_FALSE(station_->settings().robot.can);
  EXPECT_FALSE(QSettings().contains(QStringLiteral("robot/backend")));
  EXPECT_TRUE(page_->preCheck().drives.empty());
}

}  // namespace
}  // namespace ulel::app::testing
