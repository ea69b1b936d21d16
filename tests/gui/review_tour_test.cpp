// The review page's part of `ulel gui --tour DIR`: it shoots the trends, the sessions and a
// session's detail, and writes the PDF report to DIR/report.pdf.
#include <QDir>
#include <QFileInfo>
#include <QImage>

#include "review_fixture.hpp"

namespace ulel::app::testing {
namespace {

class PngCamera : public TourCamera {
 public:
  PngCamera(QWidget* window, QString dir) : window_(window), dir_(std::move(dir)) {}
  void shoot(const QString& name) override {
    QCoreApplication::processEvents();
    window_->grab().save(QDir(dir_).filePath(name + QStringLiteral(".png")));
    shots.push_back(name);
  }
  [[nodiscard]] QString outputDirectory() const override { return dir_; }
  QStringList shots;

 private:
  QWidget* window_;
  QString dir_;
};

class ReviewTourTest : public ReviewTest {};

TEST_F(ReviewTourTest, ShootsTheTrendsTheDetailAndWritesTheReport) {
  seedPatient();
  runSessions(3);
  auto* page = find<ReviewPage>(QStringLiteral("review"));
  ASSERT_NE(page, nullptr);
  station_->setCurrentPatient(patient_id_);
  ASSERT_TRUE(window_->showPage(page));
  const QString out = dir_.filePath(QStringLiteral("tour"));
  ASSERT_TRUE(QDir().mkpath(out));
  PngCamera camera(window_.get(), out);
  page->tour(camera);
  EXPECT_EQ(camera.shots, (QStringList{QStringLiteral("review-trends"), QStringLiteral("review-sessions"),
                                       QStringLiteral("review-session-detail")}));
  for (const auto& s : camera.shots)
    EXPECT_FALSE(QImage(QDir(out).filePath(s + QStringLiteral(".png"))).isNull()) << s.toStdString();
  const QString pdf = QDir(out).filePath(QStringLiteral("report.pdf"));
  ASSERT_TRUE(QFileInfo(pdf).isFile());
  EXPECT_TRUE(pdfText(pdf).contains(QString::fromUtf8(kName)));
  if (qEnvironmentVariableIsSet("ULEL_KEEP_TOUR")) {  // to look at the shots
    const QString keep = qEnvironmentVariable("ULEL_KEEP_TOUR");
    QDir().mkpath(keep);
    for (const auto& f : QDir(out).entryList(QDir::Files)) QFile::copy(QDir(out).filePath(f), QDir(keep).filePath(f));
  }
}

}  // namespace
}  // namespace ulel::app::testing
