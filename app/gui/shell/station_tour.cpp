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

#include "cli/cli_support.hpp"
#include "gui/main_window.hpp"
#include "gui/shell/demo_clinic.hpp"
#include "gui/shell/login_screen.hpp"
#include "gui/station.hpp"
#include "gui/station_page.hpp"
#include "gui/station_window.hpp"
#include "report/clinic_identity.hpp"
#include "ulel/database/database.hpp"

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
  WindowCamera(QWidget& window, QString dir) : window_(window), dir_(std::move(dir)) {}
  void shoot(const QString& name) override {
    QString file = name.toLower();
    file.replace(QRegularExpression(QStringLiteral("[^a-z0-9]+")), QStringLiteral("-"));
    if (file.isEmpty() || file == QLatin1String("-")) file = QStringLiteral("screen-%1").arg(shots_ + 1);
    QCoreApplication::processEvents();
    const QString path = QDir(dir_).filePath(file + QStringLiteral(".png"));
    if (!window_.grab().save(path, "PNG"))
      throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "cannot write '%1'"), {path});
    ++shots_;
    printOut(QStringLiteral("tour: %1\n").arg(path));
  }
  [[nodiscard]] QString outputDirectory() const override { return dir_; }
  [[nodiscard]] int shots() const noexcept { return shots_; }

 private:
  QWidget& window_;
  QString dir_;
  int shots_ = 0;
};

void setText(QWidget& window, const char* name, const QString& text) {
  if (auto* e = window.findChild<QLineEdit*>(QString::fromLatin1(name))) e->setText(text);
}
void click(QWidget& window, const char* name) {
  if (auto* b = window.findChild<QPushButton*>(QString::fromLatin1(name))) b->click();
}

}  // namespace

int runStationTour(const QString& dir) {
  if (!QDir().mkpath(dir)) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "cannot create '%1'"), {dir});
  const QString out = QDir(dir).absolutePath();
  QTemporaryDir scratch;
  if (!scratch.isValid())
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "no temporary directory for the tour's database"));
  Station station(std::make_unique<database::Database>(scratch.filePath(QStringLiteral("tour.db")).toStdString()));
  station.applyLanguage();
  auto window = buildStationWindow(station);
  window->resize(1280, 800);
  window->show();
  QCoreApplication::processEvents();
  WindowCamera camera(*window, out);
  auto* login = window->findChild<LoginScreen*>();

  // 1. The empty database offers to create the first admin.
  setText(*window, "firstAdminUser", QStringLiteral("h.roux"));
  setText(*window, "firstAdminName", QStringLiteral("Hélène Roux"));
  camera.shoot(QStringLiteral("first-admin"));

  // 2. The tour's accounts (random passwords, never shown) and the demo clinic.
  const QString admin_password = randomPassword();
  AccessControl& access = station.access();
  (void)access.addAccount(Actor::setupMode(),
                          {"h.roux", "Hélène Roux", admin_password.toStdString(), database::Role::Admin});
  const Actor admin = access.login("h.roux", admin_password.toStdString());
  const QString therapist_password = randomPassword();
  (void)access.addAccount(admin,
                          {"c.martin", "Claire Martin", therapist_password.toStdString(), database::Role::Therapist});
  const Actor therapist = access.login("c.martin", therapist_password.toStdString());  // she runs the sessions
  const DemoClinicSummary seeded = seedDemoClinic(station.database(), therapist);
  // The reports' header (an admin's to set): said to be demonstration data.
  setClinicIdentity(access, station.database(), admin,
                    {"Demo Rehabilitation Centre", "Demonstration data, not a real clinic · ULEL therapy station"});
  printOut(QStringLiteral("tour: demo clinic with %1 patients, %2 protocols, %3 sessions\n")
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
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "the tour could not log in through the log-in screen"));

  // 4. Every page, in navigation order.
  for (StationPage* page : window->pages()) {
    if (!window->showPage(page)) continue;
    QCoreApplication::processEvents();
    page->tour(camera);
  }
  printOut(QStringLiteral("tour: %1 screenshots in %2\n").arg(camera.shots()).arg(out));
  window.reset();
  return 0;
}

}  // namespace ulel::app
