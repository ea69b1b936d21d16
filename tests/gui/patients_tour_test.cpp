// The patients screen's part of `ulel gui --tour`: the list, the editor with a patient, and an
// inline validation error, each shot while that state is on screen.
#include <QDir>
#include <QImage>
#include <QPixmap>

#include "patients_test_support.hpp"

namespace ulel::app::testing {
namespace {

/// Records what the window showed at each shot; saves the PNGs to $ULEL_TOUR_SHOTS if set.
class RecordingCamera : public TourCamera {
 public:
  explicit RecordingCamera(QWidget& window) : window_(window) {}
  void shoot(const QString& name) override {
    names.push_back(name);
    QCoreApplication::processEvents();  // layouts settle, as on screen
    const QImage image = window_.grab().toImage();
    sizes.push_back(image.size());
    auto* birth = window_.findChild<QLabel*>(QStringLiteral("birthDateError"));
    birth_date_errors.push_back(birth != nullptr && birth->isVisible() ? birth->text() : QString());
    auto* name_edit = window_.findChild<QLineEdit*>(QStringLiteral("nameEdit"));
    names_in_form.push_back(name_edit != nullptr && name_edit->isVisible() ? name_edit->text() : QString());
    const QString dir = qEnvironmentVariable("ULEL_TOUR_SHOTS");
    if (!dir.isEmpty()) image.save(QDir(dir).filePath(name + QStringLiteral(".png")));
  }
  [[nodiscard]] QString outputDirectory() const override { return QDir::tempPath(); }

  std::vector<QString> names, birth_date_errors, names_in_form;
  std::vector<QSize> sizes;

 private:
  QWidget& window_;
};

using PatientsTourTest = PatientsTest;

TEST_F(PatientsTourTest, ShootsTheListTheEditorAndAnInlineError) {
  const std::int64_t ana = addPatient("P-001", "Ana Example");
  const std::int64_t marc = addPatient("P-002", "Marc Lefèvre");
  addPatient("P-003", "Zoé Martin");
  addSession(ana, "2026-03-01T09:00:00.000Z", "completed", {20.0, 12.0, 8.0});
  addSession(ana, "2026-03-08T09:00:00.000Z", "completed", {14.0, 12.2, 9.5});
  addSession(marc, "2026-02-01T09:00:00.000Z", "completed", {10.0, 10.0, 10.0});
  addSession(marc, "2026-02-03T09:00:00.000Z", "completed", {12.0, 9.0, 10.1});
  enter();
  window_->resize(1280, 800);
  RecordingCamera camera(*window_);
  page()->tour(camera);

  ASSERT_EQ(camera.names, (std::vector<QString>{"patients-list", "patients-editor", "patients-validation"}));
  for (const QSize& s : camera.sizes) EXPECT_FALSE(s.isEmpty());
  EXPECT_TRUE(camera.names_in_form[0].isEmpty());  // the list alone
  EXPECT_EQ(camera.names_in_form[1], QStringLiteral("Ana Example"));
  EXPECT_TRUE(camera.birth_date_errors[1].isEmpty());
  EXPECT_TRUE(camera.birth_date_errors[2].contains(QStringLiteral("future")));
  // The tour leaves no trace: its refused patient was never stored.
  EXPECT_EQ(patientRepository(station_->database()).list(database::PatientFilter::All).size(), 3U);
}

}  // namespace
}  // namespace ulel::app::testing
