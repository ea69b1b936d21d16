// The demo clinic (patients, the embedded example protocols, completed lockstep sessions, and
// no account) and `ulel gui --tour DIR` (the real executable: every screen as a PNG).
#include <QDateTime>
#include <QDir>
#include <QImage>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>

#include "access/access_control.hpp"
#include "gui/shell/demo_clinic.hpp"
#include "gui_fixture.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/database/sessions.hpp"
#include "ulel/database/therapists.hpp"

namespace ulel::app::testing {
namespace {

using ShellTourTest = GuiTest;

TEST_F(ShellTourTest, TheExampleProtocolsAreEmbedded) {
  const QStringList shipped =
      QDir(QStringLiteral(ULEL_SOURCE_DIR "/protocols/examples")).entryList({QStringLiteral("*.json")}, QDir::Files);
  ASSERT_FALSE(shipped.isEmpty());
  QStringList embedded;
  for (const QString& r : exampleProtocolResources()) embedded << QFileInfo(r).fileName();
  EXPECT_EQ(embedded, shipped);
}

TEST_F(ShellTourTest, TheDemoClinicHasPatientsProtocolsAndCompletedSessionsAndNoAccount) {
  database::Database& db = station_->database();
  const DemoClinicSummary s = seedDemoClinic(station_->services(), Actor::setupMode());
  EXPECT_EQ(s.patients_added, 4);
  EXPECT_EQ(s.protocols_added, static_cast<int>(exampleProtocolResources().size()) + 1);
  EXPECT_GE(s.sessions_run, 5);
  EXPECT_TRUE(database::TherapistRepository(db, database::PasswordCost::Minimum).list().empty());
  EXPECT_FALSE(station_->access().loginRequired());  // the first-admin setup stays possible

  const auto patients = database::PatientRepository(db).list();
  ASSERT_EQ(patients.size(), 4u);
  int sessions = 0, patients_with_trends = 0;
  for (const auto& p : patients) {
    const auto rows = database::SessionRepository(db).listByPatient(p.id);
    if (rows.size() >= 2) ++patients_with_trends;
    for (const auto& r : rows) {
      ++sessions;
      EXPECT_EQ(r.status, session::SessionStatus::Completed) << p.data.name << " session " << r.id;
      EXPECT_EQ(r.protocol_id, kDemoSessionProtocol);
      EXPECT_TRUE(r.joints[1].rte_percent.has_value());
    }
  }
  EXPECT_EQ(sessions, s.sessions_run);
  EXPECT_GE(patients_with_trends, 2);

  // A history: the sessions are dated over the past weeks, on different days, each ending after it
  // started and before now.
  const QDateTime now = QDateTime::currentDateTimeUtc();
  for (const auto& p : patients) {
    const auto rows = database::SessionRepository(db).listByPatient(p.id);
    QSet<QDate> days;
    for (const auto& r : rows) {
      const QDateTime started = QDateTime::fromString(QString::fromStdString(r.started_at), Qt::ISODateWithMs);
      ASSERT_TRUE(r.ended_at);
      const QDateTime ended = QDateTime::fromString(QString::fromStdString(*r.ended_at), Qt::ISODateWithMs);
      ASSERT_TRUE(started.isValid() && ended.isValid()) << r.started_at;
      EXPECT_LT(started, now.addDays(-1)) << r.started_at;
      EXPECT_LE(started, ended);
      EXPECT_LT(ended, now.addDays(-1));
      days.insert(started.date());
    }
    EXPECT_EQ(days.size(), static_cast<qsizetype>(rows.size())) << p.data.name << ": one session a day";
    if (rows.size() < 4) continue;
    const QDate first =
        QDateTime::fromString(QString::fromStdString(rows.front().started_at), Qt::ISODateWithMs).date();
    const QDate last = QDateTime::fromString(QString::fromStdString(rows.back().started_at), Qt::ISODateWithMs).date();
    EXPECT_GE(first.daysTo(last), 14) << p.data.name;
  }
  for (const QString& r : exampleProtocolResources())
    EXPECT_NO_THROW((void)database::ProtocolStore(db).get(QFileInfo(r).baseName().toStdString()));

  const DemoClinicSummary again = seedDemoClinic(station_->services(), Actor::setupMode());  // idempotent
  EXPECT_EQ(again.patients_added + again.protocols_added + again.sessions_run, 0);
}

TEST_F(ShellTourTest, SeedingNeedsAnActorWhoMay) {
  {
    AccessControl access(station_->database(), database::PasswordCost::Minimum);
    (void)access.addAccount(Actor::setupMode(), {"admin", "Admin", "correct horse battery", database::Role::Admin});
  }
  EXPECT_THROW((void)seedDemoClinic(station_->services(), Actor::setupMode()), AccessDenied);
  EXPECT_TRUE(database::PatientRepository(station_->database()).list().empty());
}

TEST_F(ShellTourTest, TheTourWritesAPngOfEveryScreen) {
  QTemporaryDir out;
  ASSERT_TRUE(out.isValid());
  QProcess ulel;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.remove(QStringLiteral("QT_QPA_PLATFORM"));   // the tour chooses offscreen itself
  env.insert(QStringLiteral("HOME"), out.path());  // no user settings of the machine's
  ulel.setProcessEnvironment(env);
  ulel.start(QStringLiteral(ULEL_EXECUTABLE), {QStringLiteral("gui"), QStringLiteral("--tour"), out.path()});
  ASSERT_TRUE(ulel.waitForFinished(10 * 60 * 1000));
  ASSERT_EQ(ulel.exitStatus(), QProcess::NormalExit);
  ASSERT_EQ(ulel.exitCode(), 0) << ulel.readAllStandardError().toStdString();
  const QStringList pngs = QDir(out.path()).entryList({QStringLiteral("*.png")}, QDir::Files);
  for (const char* name :
       {"first-admin", "login", "login-failed", "settings", "accounts", "audit", "device-configurations"})
    EXPECT_TRUE(pngs.contains(QString::fromLatin1(name) + QStringLiteral(".png"))) << name;
  EXPECT_GE(pngs.size(), static_cast<qsizetype>(window_->pages().size()) + 3);
  for (const QString& png : pngs) {
    const QImage image(QDir(out.path()).filePath(png));
    ASSERT_FALSE(image.isNull()) << png.toStdString();
    EXPECT_EQ(image.size(), QSize(1280, 800)) << png.toStdString();
  }
  EXPECT_TRUE(QDir(out.path()).entryList({QStringLiteral("*.db")}, QDir::Files).isEmpty());  // nothing left behind
}

}  // namespace
}  // namespace ulel::app::testing
