// The protocols screen in `ulel gui --tour`: the list with a template's preview, then the editor
// with a field beyond the device's range marked and its preview. The PNGs are written (to
// $ULEL_TEST_SHOTS_DIR if set, to look at them) and are real pictures of the window.
#include <QDir>
#include <QImage>
#include <QLabel>

#include "protocols_test_support.hpp"
#include "ulel/database/protocols_store.hpp"

namespace ulel::app::testing {
namespace {

class RecordingCamera : public TourCamera {
 public:
  RecordingCamera(QWidget& window, QString dir, ProtocolsPage& page)
      : window_(window), dir_(std::move(dir)), page_(page) {}
  void shoot(const QString& name) override {
    const QString path = QDir(dir_).filePath(name + QStringLiteral(".png"));
    EXPECT_TRUE(window_.grab().save(path)) << path.toStdString();
    shots.push_back(name);
    marks.push_back(page_.editor()->issueText("joints.elbow.max_rad"));
  }
  [[nodiscard]] QString outputDirectory() const override { return dir_; }
  std::vector<QString> shots;
  std::vector<QString> marks;  ///< the elbow maximum's message at each shot

 private:
  QWidget& window_;
  QString dir_;
  ProtocolsPage& page_;
};

TEST_F(ProtocolsPageTest, TheTourShootsTheListAndTheEditorWithAMarkedFieldAndItsPreview) {
  window_->resize(1600, 1000);
  QString dir = qEnvironmentVariable("ULEL_TEST_SHOTS_DIR");
  if (dir.isEmpty()) dir = dir_.path();
  RecordingCamera camera(*window_, dir, *page_);
  page_->tour(camera);
  ASSERT_EQ(camera.shots.size(), 2U);
  EXPECT_EQ(camera.shots[0], QStringLiteral("protocols"));
  EXPECT_EQ(camera.shots[1], QStringLiteral("protocols-editor"));
  EXPECT_TRUE(camera.marks[0].isEmpty());
  EXPECT_TRUE(camera.marks[1].contains(QStringLiteral("above the device limit"))) << camera.marks[1].toStdString();
  for (const QString& name : camera.shots) {
    const QImage shot(QDir(dir).filePath(name + QStringLiteral(".png")));
    ASSERT_FALSE(shot.isNull()) << name.toStdString();
    EXPECT_GE(shot.width(), 1280);
  }
  // The out-of-range draft is never stored by the tour: it is discarded, so that the tour's next
  // screen is not held by the unsaved-edits question.
  EXPECT_EQ(page_->draft(), ProtocolsPage::Draft::Nothing);
  EXPECT_FALSE(page_->hasUnsavedChanges());
  EXPECT_TRUE(database::ProtocolStore(station_->database()).list().empty());
}

}  // namespace
}  // namespace ulel::app::testing
