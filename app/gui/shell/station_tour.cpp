#include "gui/shell/station_tour.hpp"

#include <QApplication>
#include <QDir>
#include <QLineEdit>
#include <QPixmap>
#include <QPushButton>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QThread>
#include <memory>

#include "gui/main_window.hpp"
#include "gui/shell/demo_clinic.hpp"
#include "gui/shell/login_screen.hpp"
#include "gui/station.hpp"
#include "gui/station_page.hpp"
#include "gui/station_window.hpp"

namespace ulel::app {

namespace {

/// Processes events until pred() (the shell's workers run off the GUI thread) or ~2 min.
template <typename Pred>
bool settle(Pred pred) {
  for (int i = 0; i < 24000 && !pred(); ++i) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    QThread::msleep(5);
  }
  QCoreApplication::processEvents();
  return pred();
}

QString randomPassword() {
  static const QString alphabet = QStringLiteral("abcdefghijkmnopqrstuvwxyzABCDEFGHJKLMNPQRSTUVWXYZ23456789");
  QString p;
  for (int i = 0; i < 24; ++i)
    p += alphabet[static_cast<int>(QRandomGenerator::system()->bounded(static_cast<quint32>(alphabet.size())))];
  return p;
}

class WindowCamera : public TourCamera {
 public:
  WindowCamera(QWidget& window, QString dir, TourLog log)
      : window_(window), dir_(std::move(dir)), log_(std::move(log)) {}
  void shoot(const QString& name) override {
    QString file = name.toLower();
    file.replace(QRegularExpression(QStringLiteral("[^a-z0-9]+")), QStringLiteral("-"));
    if (file.isEmpty() || file == QLatin1String("-")) file = QStringLiteral("screen-%1").arg(shots_ + 1);
    QCoreApplication::processEvents();
    const QString path = QDir(dir_).filePath(file + QStringLiteral(".png"));
    if (!window_.grab().save(path, "PNG"))
      throw StationTourError(QT_TRANSLATE_NOOP("StationTour", "cannot write '%1'"), {path});
    ++shots_;
    log_(QStringLiteral("tour: %1\n").arg(path));
  }
  [[nodiscard]] QString outputDirectory() const override { return dir_; }
  [[nodiscard]] int shots() const noexcept { return shots_; }

 private:
  QWidget& window_;
  QString dir_;
  TourLog log_;
  int shots_ = 0;
};

void setText(QWidget& window, const char* name, const QString& text) {
  if (auto* e = window.findChild<QLineEdit*>(QString::fromLatin1(name))) e->setText(text);
}
void click(QWidget& window, const char* name) {
  if (auto* b = window.findChild<QPushButton*>(QString::fromLatin1(name))) b->click();
}

}  // namespace

int runStationTour(const QString& dir, const TourLog& log) {
  if (!QDir().mkpath(dir)) throw StationTourError(QT_TRANSLATE_NOOP("StationTour", "cannot create '%1'"), {dir});
  const QString out = QDir(dir).absolutePath();
  QTemporaryDir scratch;
  if (!scratch.isValid())
    throw StationTourError(QT_TRANSLATE_NOOP("StationTour", "no temporary directory for the tour's database"));
  Station station(openStationDatabase(scratch.filePath(QStringLiteral("tour.db")), DatabaseAccess::Write));
  station.applyLanguage();
  auto window = buildStationWindow(station);
  window->resize(1280, 800);
  window->show();
  QCoreApplication::processEvents();
  WindowCamera camera(*window, out, log);
  auto* login = window->findChild<LoginScreen*>();

  // 1. The empty database offers to create the first admin.
  setText(*window, "firstAdminUser", QStringLiteral("h.roux"));
  setText(*window, "firstAdminName", QStringLiteral("Hélène Roux"));
  camera.shoot(QStringLiteral("first-admin"));

  // 2. The tour's accounts (random passwords, never shown) and the demo clinic.
  const QString admin_password = randomPassword();
  AccountService& accounts = station.services().accounts();
  (void)accounts.add(Actor::setupMode(), {"h.roux", "Hélène Roux", admin_password.toStdString(), Role::Admin});
  const Actor admin = accounts.login("h.roux", admin_password.toStdString());
  const QString therapist_password = randomPassword();
  (void)accounts.add(admin, {"c.martin", "Claire Martin", therapist_password.toStdString(), Role::Therapist});
  const Actor therapist = accounts.login("c.martin", therapist_password.toStdString());  // she runs the sessions
  const DemoClinicSummary seeded = seedDemoClinic(station.services(), therapist);
  // The reports' header (an admin's to set): said to be demonstration data.
  station.services().reports().setClinic(admin, [](ClinicIdentity& c) {
    c = {"Demo Rehabilitation Centre", "Demonstration data, not a real clinic · ULEL therapy station"};
  });
  log(QStringLiteral("tour: demo clinic with %1 patients, %2 protocols, %3 sessions\n")
          .arg(seeded.patients_added)
          .arg(seeded.protocols_added)
          .arg(seeded.sessions_run));

  // 3. The log-in screen, a refused attempt, then the admin logs in through it.
  (void)station.logOff();  // the screen looks again: accounts exist now
  setText(*window, "loginUser", QStringLiteral("h.roux"));
  camera.shoot(QStringLiteral("login"));
  setText(*window, "loginPassword", QStringLiteral("not the password"));
  click(*window, "loginButton");
  settle([&] { return login == nullptr || !login->busy(); });
  camera.shoot(QStringLiteral("login-failed"));
  setText(*window, "loginUser", QStringLiteral("h.roux"));
  setText(*window, "loginPassword", admin_password);
  click(*window, "loginButton");
  if (!settle([&] { return station.actor().has_value(); }))
    throw StationTourError(QT_TRANSLATE_NOOP("StationTour", "the tour could not log in through the log-in screen"));

  // 4. Every page, in navigation order.
  for (StationPage* page : window->pages()) {
    if (!window->showPage(page)) continue;
    QCoreApplication::processEvents();
    page->tour(camera);
  }
  log(QStringLiteral("tour: %1 screenshots in %2\n").arg(camera.shots()).arg(out));
  window.reset();
  return 0;
}

}  // namespace ulel::app
