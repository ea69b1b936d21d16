// The log-in screen: the first administrator on a new database, log-in and its refusals
// (inline, in the CLI's words), with the Argon2 work off the GUI thread behind a busy indicator.
#include <QCheckBox>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTest>

#include "access/access_control.hpp"
#include "gui/shell/login_screen.hpp"
#include "gui/shell/shell_text.hpp"
#include "gui_fixture.hpp"
#include "text/error_text.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/sessions.hpp"
#include "ulel/database/therapists.hpp"

namespace ulel::app::testing {
namespace {

constexpr const char* kPassword = "correct horse battery";

class ShellLoginTest : public GuiTest {
 protected:
  LoginScreen* screen() const { return find<LoginScreen>(QStringLiteral("loginScreen")); }
  void type(const char* field, const QString& text) const {
    auto* e = find<QLineEdit>(QString::fromLatin1(field));
    ASSERT_NE(e, nullptr);
    e->clear();
    bool ascii = true;
    for (const QChar c : text) ascii = ascii && c.unicode() < 0x80;
    if (ascii)
      QTest::keyClicks(e, text);  // typed, as a user would
    else
      e->setText(text);  // QTest types ASCII only
  }
  void click(const char* button) const {
    auto* b = find<QPushButton>(QString::fromLatin1(button));
    ASSERT_NE(b, nullptr);
    QTest::mouseClick(b, Qt::LeftButton);
  }
  /// The audit actions, oldest first, on a connection of the test's own.
  std::vector<std::string> auditActions() const {
    database::Database db(databasePath().toStdString());
    std::vector<std::string> actions;
    for (const auto& e : database::AuditLog(db).list()) actions.push_back(e.action);
    return actions;
  }
  /// An account made outside the GUI (as `ulel therapist add` would), then a fresh station.
  void addAccount(const std::string& user, database::Role role) {
    {
      database::Database db(databasePath().toStdString());
      AccessControl access(db, database::PasswordCost::Minimum);
      std::optional<Actor> admin;
      if (access.loginRequired()) admin = access.login("admin", kPassword);
      (void)access.addAccount(admin ? *admin : Actor::setupMode(), {user, user, kPassword, role});
    }
    openStation();
  }
  QString message() const {
    auto* m = find<QLabel>(QStringLiteral("loginMessage"));
    return m != nullptr && m->isVisible() ? m->text() : QString();
  }
};

TEST_F(ShellLoginTest, TheFailedLoginTextIsTheAccessControlsMessage) {
  EXPECT_EQ(ShellText::loginFailed().toStdString(), std::string(kLoginFailedMessage));
}

TEST_F(ShellLoginTest, ANewDatabaseCreatesTheFirstAdminAndLogsIn) {
  ASSERT_NE(screen(), nullptr);
  EXPECT_TRUE(screen()->isVisible());
  EXPECT_TRUE(screen()->showsFirstAdminForm());
  type("firstAdminUser", QStringLiteral("admin"));
  type("firstAdminName", QStringLiteral("Hélène Roux"));
  type("firstAdminPassword", QString::fromLatin1(kPassword));
  type("firstAdminRepeat", QString::fromLatin1(kPassword));
  click("firstAdminButton");
  EXPECT_TRUE(screen()->busy());  // the hashing runs off the GUI thread
  EXPECT_TRUE(find<QProgressBar>(QStringLiteral("loginBusy"))->isVisible());
  ASSERT_TRUE(waitFor([&] { return station_->actor().has_value(); })) << message().toStdString();
  EXPECT_FALSE(screen()->busy());
  ASSERT_TRUE(station_->actor()->account().has_value());
  EXPECT_EQ(station_->actor()->account()->username, "admin");
  EXPECT_EQ(station_->actor()->account()->display_name, "Hélène Roux");
  EXPECT_EQ(station_->actor()->account()->role, database::Role::Admin);
  EXPECT_FALSE(screen()->isVisible());  // the workspace shows

  database::Database db(databasePath().toStdString());
  const auto accounts = database::TherapistRepository(db, database::PasswordCost::Minimum).list();
  ASSERT_EQ(accounts.size(), 1u);
  EXPECT_EQ(accounts[0].role, database::Role::Admin);
  const auto actions = auditActions();
  EXPECT_EQ(actions, (std::vector<std::string>{"therapist.create", "login.ok"}));
}

TEST_F(ShellLoginTest, TheFirstAdminCanAddTheDemoClinicAsThemselves) {
  auto* demo = find<QCheckBox>(QStringLiteral("firstAdminDemoClinic"));
  ASSERT_NE(demo, nullptr);
  EXPECT_FALSE(demo->isChecked());  // off unless asked for
  demo->setChecked(true);
  type("firstAdminUser", QStringLiteral("admin"));
  type("firstAdminPassword", QString::fromLatin1(kPassword));
  type("firstAdminRepeat", QString::fromLatin1(kPassword));
  click("firstAdminButton");
  ASSERT_TRUE(waitFor([&] { return station_->actor().has_value(); }, 120000)) << message().toStdString();
  const auto admin_id = station_->actor()->therapistId();
  ASSERT_TRUE(admin_id.has_value());
  database::Database db(databasePath().toStdString());
  const auto patients = database::PatientRepository(db).list();
  EXPECT_EQ(patients.size(), 4u);
  int sessions = 0;
  for (const auto& p : patients)
    for (const auto& s : database::SessionRepository(db).listByPatient(p.id)) {
      ++sessions;
      EXPECT_EQ(s.therapist_id, admin_id);
    }
  EXPECT_GT(sessions, 0);
  EXPECT_EQ(database::TherapistRepository(db, database::PasswordCost::Minimum).list().size(), 1u);  // no other account
}

TEST_F(ShellLoginTest, DifferentPasswordsCreateNoAccount) {
  type("firstAdminUser", QStringLiteral("admin"));
  type("firstAdminPassword", QString::fromLatin1(kPassword));
  type("firstAdminRepeat", QStringLiteral("correct horse batterx"));
  click("firstAdminButton");
  EXPECT_EQ(message(), ShellText::passwordsDiffer());
  EXPECT_EQ(message(), QStringLiteral("the two passwords differ; nothing was changed"));
  EXPECT_FALSE(station_->actor().has_value());
  EXPECT_FALSE(station_->access().loginRequired());
}

TEST_F(ShellLoginTest, AShortPasswordIsRefusedInTheCliWords) {
  type("firstAdminUser", QStringLiteral("admin"));
  type("firstAdminPassword", QStringLiteral("short"));
  type("firstAdminRepeat", QStringLiteral("short"));
  click("firstAdminButton");
  ASSERT_TRUE(waitFor([&] { return !screen()->busy(); }));
  QString expected;  // what the CLI prints for the same password (errorText of the repository's error)
  try {
    database::TherapistRepository::validatePassword("admin", "short");
  } catch (const database::ValidationError& e) {
    expected = errorText(e);
  }
  ASSERT_FALSE(expected.isEmpty());
  EXPECT_TRUE(expected.contains(QStringLiteral("at least 10 characters")));
  EXPECT_EQ(message(), expected);
  EXPECT_FALSE(station_->actor().has_value());
  EXPECT_FALSE(station_->access().loginRequired());  // nothing was created
  EXPECT_TRUE(screen()->showsFirstAdminForm());
}

TEST_F(ShellLoginTest, AWrongPasswordShowsTheMessageInlineAndLogsNobodyIn) {
  addAccount("admin", database::Role::Admin);
  addAccount("anna", database::Role::Therapist);
  ASSERT_FALSE(screen()->showsFirstAdminForm());
  type("loginUser", QStringLiteral("anna"));
  type("loginPassword", QStringLiteral("not the password"));
  click("loginButton");
  ASSERT_TRUE(waitFor([&] { return !screen()->busy(); }));
  EXPECT_EQ(message(), ShellText::loginFailed());
  EXPECT_FALSE(station_->actor().has_value());
  EXPECT_TRUE(find<QLineEdit>(QStringLiteral("loginPassword"))->text().isEmpty());  // never kept
  EXPECT_EQ(auditActions().back(), database::audit_action::kLoginFailed);

  // An unknown user gets the very same words.
  type("loginUser", QStringLiteral("nobody"));
  type("loginPassword", QString::fromLatin1(kPassword));
  click("loginButton");
  ASSERT_TRUE(waitFor([&] { return !screen()->busy(); }));
  EXPECT_EQ(message(), ShellText::loginFailed());
  EXPECT_FALSE(station_->actor().has_value());

  type("loginUser", QStringLiteral("anna"));
  type("loginPassword", QString::fromLatin1(kPassword));
  click("loginButton");
  ASSERT_TRUE(waitFor([&] { return station_->actor().has_value(); })) << message().toStdString();
  EXPECT_EQ(station_->actor()->account()->username, "anna");
  EXPECT_EQ(auditActions().back(), database::audit_action::kLoginOk);
}

TEST_F(ShellLoginTest, LogOffShowsACleanLoginForm) {
  addAccount("admin", database::Role::Admin);
  type("loginUser", QStringLiteral("admin"));
  type("loginPassword", QString::fromLatin1(kPassword));
  click("loginButton");
  ASSERT_TRUE(waitFor([&] { return station_->actor().has_value(); }));
  ASSERT_TRUE(station_->logOff());
  EXPECT_TRUE(screen()->isVisible());
  EXPECT_FALSE(screen()->showsFirstAdminForm());
  EXPECT_TRUE(find<QLineEdit>(QStringLiteral("loginPassword"))->text().isEmpty());
  EXPECT_TRUE(message().isEmpty());
}

}  // namespace
}  // namespace ulel::app::testing
