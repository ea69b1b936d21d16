// The admin pages: only admins see them; the accounts page creates, disables, enables and
// re-passwords accounts through AccessControl (the database and the audit rows checked on a
// connection of the test's own); the audit page shows the trail and the hash-chain verdict of
// `ulel audit verify`; the device configurations page shows the built-in default in degrees and
// the configurations the sessions ran with.
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QTableView>
#include <QTest>

#include "access/access_control.hpp"
#include "gui/shell/accounts_model.hpp"
#include "gui/shell/accounts_page.hpp"
#include "gui/shell/audit_model.hpp"
#include "gui/shell/audit_page.hpp"
#include "gui/shell/device_configs_model.hpp"
#include "gui/shell/device_configs_page.hpp"
#include "gui_fixture.hpp"
#include "patients/patient_identifier.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/database/sessions.hpp"
#include "ulel/database/therapists.hpp"
#include "ulel/hardware/device_config_file.hpp"

namespace ulel::app::testing {
namespace {

constexpr const char* kPassword = "correct horse battery";

class ShellAdminTest : public GuiTest {
 protected:
  void SetUp() override {
    GuiTest::SetUp();
    {
      database::Database db(databasePath().toStdString());
      AccessControl access(db, database::PasswordCost::Minimum);
      admin_id_ = access.addAccount(Actor::setupMode(), {"admin", "Hélène Roux", kPassword, database::Role::Admin});
      (void)access.addAccount(access.login("admin", kPassword),
                              {"paul", "Paul Girard", kPassword, database::Role::Therapist});
    }
    openStation();
  }
  void logInAs(const std::string& user) {
    database::Database db(databasePath().toStdString());
    station_->logIn(AccessControl(db, database::PasswordCost::Minimum).login(user, kPassword));
  }
  QStringList navigationTexts() const {
    QStringList t;
    auto* nav = find<QListWidget>(QStringLiteral("navigation"));
    for (int i = 0; nav != nullptr && i < nav->count(); ++i) t << nav->item(i)->text();
    return t;
  }
  void type(const char* field, const QString& text) const {
    auto* e = find<QLineEdit>(QString::fromLatin1(field));
    ASSERT_NE(e, nullptr);
    e->setText(text);
  }
  void click(const char* button) const {
    auto* b = find<QPushButton>(QString::fromLatin1(button));
    ASSERT_NE(b, nullptr);
    QTest::mouseClick(b, Qt::LeftButton);
  }
  void selectAccount(AccountsPage* page, const std::string& user) const {
    auto* table = find<QTableView>(QStringLiteral("accountsTable"));
    const auto& accounts = page->model()->rows();
    for (std::size_t r = 0; r < accounts.size(); ++r)
      if (accounts[r].username == user) table->selectRow(static_cast<int>(r));
  }
  std::vector<database::AuditEntry> audit() const {
    database::Database db(databasePath().toStdString());
    return database::AuditLog(db).list();
  }
  database::Therapist account(const std::string& user) const {
    database::Database db(databasePath().toStdString());
    return database::TherapistRepository(db, database::PasswordCost::Minimum).getByUsername(user);
  }
  QString text(const char* label) const { return find<QLabel>(QString::fromLatin1(label))->text(); }

  std::int64_t admin_id_ = 0;
};

TEST_F(ShellAdminTest, OnlyAdminsSeeTheAdminPages) {
  auto* accounts = find<AccountsPage>(QStringLiteral("accounts"));
  auto* audit_page = find<AuditPage>(QStringLiteral("audit"));
  auto* devices = find<DeviceConfigsPage>(QStringLiteral("device-configurations"));
  ASSERT_TRUE(accounts && audit_page && devices);
  EXPECT_TRUE(accounts->adminOnly() && audit_page->adminOnly() && devices->adminOnly());

  logInAs("paul");
  EXPECT_TRUE(navigationTexts().contains(QStringLiteral("Settings")));
  EXPECT_FALSE(navigationTexts().contains(QStringLiteral("Accounts")));
  EXPECT_FALSE(navigationTexts().contains(QStringLiteral("Audit trail")));
  EXPECT_FALSE(navigationTexts().contains(QStringLiteral("Device configurations")));
  EXPECT_FALSE(window_->showPage(accounts));
  EXPECT_FALSE(window_->showPage(audit_page));
  EXPECT_NE(window_->currentPage(), accounts);

  ASSERT_TRUE(station_->logOff());
  logInAs("admin");
  EXPECT_TRUE(navigationTexts().contains(QStringLiteral("Accounts")));
  EXPECT_TRUE(navigationTexts().contains(QStringLiteral("Audit trail")));
  EXPECT_TRUE(navigationTexts().contains(QStringLiteral("Device configurations")));
  EXPECT_TRUE(window_->showPage(accounts));
  EXPECT_EQ(window_->currentPage(), accounts);
}

TEST_F(ShellAdminTest, TheAccountsPageCreatesDisablesEnablesAndRePasswordsThroughAccessControl) {
  logInAs("admin");
  auto* page = find<AccountsPage>(QStringLiteral("accounts"));
  ASSERT_NE(page, nullptr);
  ASSERT_TRUE(window_->showPage(page));
  ASSERT_EQ(page->model()->rowCount(), 2);

  type("newAccountUser", QStringLiteral("anna.petit"));
  type("newAccountName", QStringLiteral("Anna Petit"));
  type("newAccountPassword", QStringLiteral("a long enough secret"));
  type("newAccountRepeat", QStringLiteral("a long enough secret"));
  click("createAccountButton");
  EXPECT_TRUE(page->busy());  // Argon2 off the GUI thread
  ASSERT_TRUE(waitFor([&] { return !page->busy(); }));
  EXPECT_EQ(page->model()->rowCount(), 3) << text("accountsMessage").toStdString();
  const database::Therapist anna = account("anna.petit");
  EXPECT_EQ(anna.display_name, "Anna Petit");
  EXPECT_EQ(anna.role, database::Role::Therapist);
  EXPECT_TRUE(anna.active);
  const auto created = audit().back();
  EXPECT_EQ(created.action, database::audit_action::kAccountCreate);
  EXPECT_EQ(created.subject, "therapist:anna.petit");
  EXPECT_EQ(created.therapist_id, admin_id_);

  // A duplicate user name: refused, nothing written.
  const std::size_t rows_before = audit().size();
  type("newAccountUser", QStringLiteral("anna.petit"));
  type("newAccountPassword", QStringLiteral("a long enough secret"));
  type("newAccountRepeat", QStringLiteral("a long enough secret"));
  click("createAccountButton");
  ASSERT_TRUE(waitFor([&] { return !page->busy(); }));
  EXPECT_FALSE(text("accountsMessage").isEmpty());
  EXPECT_EQ(page->model()->rowCount(), 3);
  EXPECT_EQ(audit().size(), rows_before);

  selectAccount(page, "anna.petit");
  click("disableAccountButton");
  EXPECT_FALSE(account("anna.petit").active);
  EXPECT_EQ(audit().back().action, database::audit_action::kAccountDisable);
  click("enableAccountButton");
  EXPECT_TRUE(account("anna.petit").active);
  EXPECT_EQ(audit().back().action, database::audit_action::kAccountEnable);

  // The role rule: an admin cannot disable their own account.
  selectAccount(page, "admin");
  click("disableAccountButton");
  EXPECT_TRUE(account("admin").active);
  EXPECT_TRUE(text("accountsMessage").contains(QStringLiteral("cannot disable their own account")));
  EXPECT_EQ(audit().back().action, database::audit_action::kAccessDenied);

  selectAccount(page, "anna.petit");
  type("resetPassword", QStringLiteral("another long secret"));
  type("resetRepeat", QStringLiteral("another long secret"));
  click("resetPasswordButton");
  ASSERT_TRUE(waitFor([&] { return !page->busy(); }));
  EXPECT_EQ(audit().back().action, database::audit_action::kAccountPassword);
  database::Database db(databasePath().toStdString());
  AccessControl access(db, database::PasswordCost::Minimum);
  EXPECT_NO_THROW((void)access.login("anna.petit", "another long secret"));
  EXPECT_THROW((void)access.login("anna.petit", "a long enough secret"), AuthenticationFailed);
}

TEST_F(ShellAdminTest, TheAuditPageShowsTheTrailAndTheChainVerdict) {
  logInAs("admin");
  auto* page = find<AuditPage>(QStringLiteral("audit"));
  ASSERT_NE(page, nullptr);
  ASSERT_TRUE(window_->showPage(page));
  ASSERT_TRUE(waitFor([&] { return !page->busy(); }));
  const auto expected = audit();
  ASSERT_EQ(page->model()->rows().size(), expected.size());
  EXPECT_EQ(page->model()->rows().back().hash, expected.back().hash);
  EXPECT_EQ(page->model()->data(page->model()->index(0, AuditModel::Action), Qt::DisplayRole).toString(),
            QString::fromStdString(expected.front().action));
  click("auditVerifyButton");
  ASSERT_TRUE(waitFor([&] { return !page->busy(); }));
  database::Database db(databasePath().toStdString());
  const auto v = database::AuditLog(db).verify();
  ASSERT_TRUE(v.intact());
  EXPECT_EQ(page->verdict(), QStringLiteral("audit trail intact: %1 entries, chain head %2")
                                 .arg(v.entries)
                                 .arg(QString::fromStdString(v.head_hash)));
}

TEST_F(ShellAdminTest, TheDeviceConfigurationsPageShowsTheDefaultAndWhatSessionsUsed) {
  {
    database::Database db(databasePath().toStdString());
    database::PatientData p;
    p.identifier = "P-1";
    p.name = "Louise Bernard";
    const auto patient = patientRepository(db).add(p);
    database::ProtocolStore(db).add("elbow", "Elbow", R"({"id": "elbow"})");
    model::DeviceConfig custom = model::defaultDeviceConfig();
    custom.joints[1].q_max_rad = 1.7453292519943295;  // elbow limit at 100°
    for (const auto& json :
         {hardware::serializeDeviceConfig(model::defaultDeviceConfig()),
          hardware::serializeDeviceConfig(model::defaultDeviceConfig()), hardware::serializeDeviceConfig(custom)}) {
      database::NewSession s;
      s.patient_id = patient;
      s.protocol_id = "elbow";
      s.device_config_json = json;
      (void)database::SessionRepository(db).create(s);
    }
  }
  logInAs("admin");
  auto* page = find<DeviceConfigsPage>(QStringLiteral("device-configurations"));
  ASSERT_NE(page, nullptr);
  ASSERT_TRUE(window_->showPage(page));
  ASSERT_EQ(page->model()->rowCount(), 2);  // the default (used twice) and the custom one
  EXPECT_TRUE(page->model()->rows().at(0).builtin_default);
  EXPECT_EQ(page->model()->rows().at(0).sessions, 2);
  EXPECT_EQ(page->model()->rows().at(1).sessions, 1);
  auto* joints = find<QTableView>(QStringLiteral("deviceJointTable"));
  ASSERT_NE(joints, nullptr);
  // The model card's elbow: 10° to 110° (thesis Table 2.1), shown in degrees.
  EXPECT_EQ(joints->model()->index(1, 1).data().toString(), QStringLiteral("10.0"));
  EXPECT_EQ(joints->model()->index(1, 2).data().toString(), QStringLiteral("110.0"));
  find<QTableView>(QStringLiteral("deviceConfigList"))->selectRow(1);
  EXPECT_EQ(joints->model()->index(1, 2).data().toString(), QStringLiteral("100.0"));
}

}  // namespace
}  // namespace ulel::app::testing
