// ulel::app::AccessControl as a library (no CLI): every Permission for every role, allowed and
// refused, from the table documented in app/access/access_control.hpp; setup mode and the first-run
// rule; disabled accounts; the account-management rules; and one 'access.denied' audit row, naming
// the actor, for each refusal (none for an allowed action).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "access/access_control.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"

namespace ulel::app {
namespace {
using database::Role;
using ::testing::HasSubstr;

// The documented rules: a therapist manages patients and protocols, runs sessions and reads
// reports; an admin also manages accounts, device configurations and the audit trail.
struct Rule {
  Permission permission;
  bool therapist;
  bool admin;
};
constexpr Rule kRules[] = {
    {Permission::ViewPatients, true, true},    {Permission::ManagePatients, true, true},
    {Permission::ViewProtocols, true, true},   {Permission::ManageProtocols, true, true},
    {Permission::RunSessions, true, true},     {Permission::ViewReports, true, true},
    {Permission::ManageAccounts, false, true}, {Permission::ManageDeviceConfig, false, true},
    {Permission::ViewAudit, false, true},      {Permission::ManageClinic, false, true},
};
constexpr const char* kAdminPassword = "admin-password-1";
constexpr const char* kTherapistPassword = "therapist-password-1";

std::vector<database::AuditEntry> denials(database::Database& db) {
  std::vector<database::AuditEntry> out;
  for (auto& e : database::AuditLog(db).list())
    if (e.action == database::audit_action::kAccessDenied) out.push_back(std::move(e));
  return out;
}

template <typename E>
std::string messageOf(const auto& fn) {
  try {
    fn();
  } catch (const E& e) {
    return e.what();
  }
  return "<no exception>";
}

/// A fresh database; accounts() creates admin 'boss' (the first account) and therapist 'nurse'.
class AccessControlTest : public ::testing::Test {
 protected:
  void accounts() {
    (void)access_.addAccount(Actor::setupMode(), {"boss", "The Boss", kAdminPassword, Role::Admin});
    admin_ = access_.login("boss", kAdminPassword);
    (void)access_.addAccount(admin_, {"nurse", "Nora Nurse", kTherapistPassword, Role::Therapist});
    therapist_ = access_.login("nurse", kTherapistPassword);
  }
  /// Runs fn, which must be refused: AccessDenied, and exactly one new access.denied row by `by`.
  void expectDenied(const Actor& by, const auto& fn, const std::string& why) {
    const std::size_t before = denials(db_).size();
    EXPECT_THAT(messageOf<AccessDenied>(fn), HasSubstr(why));
    const auto rows = denials(db_);
    ASSERT_EQ(rows.size(), before + 1) << why;
    EXPECT_EQ(rows.back().therapist_id, by.therapistId()) << why;
    EXPECT_THAT(rows.back().details, HasSubstr(why));
  }
  void expectAllowed(const auto& fn, const std::string& what) {
    const std::size_t before = denials(db_).size();
    EXPECT_NO_THROW(fn()) << what;
    EXPECT_EQ(denials(db_).size(), before) << what;
  }

  database::Database db_{":memory:"};
  AccessControl access_{db_, database::PasswordCost::Minimum};
  Actor admin_ = Actor::setupMode();
  Actor therapist_ = Actor::setupMode();
};

TEST(AccessRules, TheTableCoversEveryPermission) {
  // kRules lists the permissions in declaration order, and there is none after the last.
  for (std::size_t i = 0; i < std::size(kRules); ++i)
    EXPECT_EQ(static_cast<std::size_t>(kRules[i].permission), i) << toString(kRules[i].permission);
  const auto after_last =
      static_cast<Permission>(static_cast<std::uint8_t>(kRules[std::size(kRules) - 1].permission) + 1);
  EXPECT_STREQ(toString(after_last), "unknown") << "a new Permission needs a row in kRules";
  EXPECT_FALSE(roleAllows(Role::Admin, after_last));
}

TEST(AccessRules, RoleAllowsExactlyTheDocumentedPermissions) {
  for (const Rule& r : kRules) {
    SCOPED_TRACE(toString(r.permission));
    EXPECT_EQ(roleAllows(Role::Therapist, r.permission), r.therapist);
    EXPECT_EQ(roleAllows(Role::Admin, r.permission), r.admin);
  }
}

TEST_F(AccessControlTest, EachRoleIsAllowedAndRefusedEveryPermissionAsDocumented) {
  accounts();
  for (const Rule& r : kRules) {
    SCOPED_TRACE(toString(r.permission));
    const std::string what = std::string(toString(r.permission));
    for (const auto& [actor, allowed, role] :
         {std::tuple{&therapist_, r.therapist, "therapist"}, std::tuple{&admin_, r.admin, "admin"}}) {
      const auto fn = [&, a = actor, p = r.permission] { access_.require(*a, p); };
      if (allowed) {
        expectAllowed(fn, std::string(role) + " " + what);
      } else {
        expectDenied(*actor, fn, "the role " + std::string(role) + " may not " + what);
        EXPECT_EQ(denials(db_).back().subject, "permission:" + what);
      }
    }
  }
  // The table's refusals are the therapist's (one per admin-only permission), and the admin has none.
  std::size_t therapist_refusals = 0;
  for (const Rule& r : kRules) therapist_refusals += r.therapist ? 0U : 1U;
  EXPECT_EQ(therapist_refusals, 4U);  // accounts, audit, device configurations, the clinic
  EXPECT_EQ(denials(db_).size(), therapist_refusals);
}

TEST_F(AccessControlTest, SetupModeIsOpenUntilALoginAccountExistsAndThenRefusedEverything) {
  EXPECT_FALSE(access_.loginRequired());
  for (const Rule& r : kRules)
    expectAllowed([&] { access_.require(Actor::setupMode(), r.permission); }, toString(r.permission));
  accounts();
  EXPECT_TRUE(access_.loginRequired());
  for (const Rule& r : kRules)
    expectDenied(
        Actor::setupMode(), [&] { access_.require(Actor::setupMode(), r.permission); },
        "this database has accounts: log in to " + std::string(toString(r.permission)));
}

TEST_F(AccessControlTest, TheFirstAccountMustBeAnAdminAndAfterwardsOnlyAnAdminAddsAccounts) {
  expectDenied(
      Actor::setupMode(),
      [&] {
        (void)access_.addAccount(Actor::setupMode(), {"nurse", "N", kTherapistPassword, Role::Therapist});
      },
      "the first account must be an admin");
  EXPECT_FALSE(access_.loginRequired());  // nothing was created
  expectAllowed(
      [&] {
        (void)access_.addAccount(Actor::setupMode(), {"boss", "B", kAdminPassword, Role::Admin});
      },
      "first admin");
  EXPECT_TRUE(access_.loginRequired());
  // Setup mode is over: a second admin without a login is refused.
  expectDenied(
      Actor::setupMode(),
      [&] {
        (void)access_.addAccount(Actor::setupMode(), {"boss2", "B2", kAdminPassword, Role::Admin});
      },
      "accounts exist: only an admin may create accounts");
  admin_ = access_.login("boss", kAdminPassword);
  expectAllowed(
      [&] {
        (void)access_.addAccount(admin_, {"nurse", "N", kTherapistPassword, Role::Therapist});
      },
      "admin adds a therapist");
  therapist_ = access_.login("nurse", kTherapistPassword);
  for (const Role role : {Role::Therapist, Role::Admin})
    expectDenied(
        therapist_,
        [&] {
          (void)access_.addAccount(therapist_, {"other", "O", "other-password-1", role});
        },
        "the role therapist may not manage accounts");
  EXPECT_EQ(access_.listAccounts(admin_).size(), 2U);
}

TEST_F(AccessControlTest, ADisabledAccountIsRefusedEvenWithAnEarlierLoginAndCannotLogIn) {
  accounts();
  access_.setAccountActive(admin_, "nurse", false);
  // The Actor from before the change: require() reads the account again.
  for (const Rule& r : kRules)
    expectDenied(
        therapist_, [&] { access_.require(therapist_, r.permission); }, "the account is disabled");
  EXPECT_EQ(messageOf<AuthenticationFailed>([&] { (void)access_.login("nurse", kTherapistPassword); }),
            kLoginFailedMessage);
  access_.setAccountActive(admin_, "nurse", true);
  expectAllowed([&] { access_.require(therapist_, Permission::RunSessions); }, "re-enabled");
  EXPECT_NO_THROW((void)access_.login("nurse", kTherapistPassword));
}

TEST_F(AccessControlTest, AccountManagementIsForAdminsAndNoAdminDisablesThemselves) {
  accounts();
  expectDenied(
      therapist_, [&] { (void)access_.listAccounts(therapist_); }, "may not manage accounts");
  expectDenied(
      therapist_, [&] { access_.setAccountActive(therapist_, "boss", false); }, "may not manage accounts");
  expectDenied(
      therapist_, [&] { access_.setPassword(therapist_, "boss", "taken-over-pw-1"); }, "may not manage accounts");
  expectDenied(
      therapist_,
      [&] {
        access_.setPolicy(therapist_, database::AccountPolicy{3, std::chrono::seconds(60)});
      },
      "may not manage accounts");
  expectDenied(
      admin_, [&] { access_.setAccountActive(admin_, "boss", false); }, "an admin cannot disable their own account");
  EXPECT_TRUE(access_.listAccounts(admin_).front().active);
  // Allowed: anyone their own password, an admin another's, and the policy.
  expectAllowed([&] { access_.setPassword(therapist_, "nurse", "nurse-new-password"); }, "own password");
  expectAllowed([&] { access_.setPassword(admin_, "nurse", "reset-by-admin-1"); }, "admin resets");
  expectAllowed([&] { access_.setPolicy(admin_, database::AccountPolicy{3, std::chrono::seconds(60)}); }, "policy");
  EXPECT_EQ(access_.policy().max_failed_logins, 3);
  EXPECT_NO_THROW((void)access_.login("nurse", "reset-by-admin-1"));
}

TEST_F(AccessControlTest, TheDemoSystemActorExistsOnlyInSetupMode) {
  const Actor demo = access_.systemActor("demo", "Demo");
  ASSERT_TRUE(demo.account());
  EXPECT_FALSE(demo.account()->can_login);
  EXPECT_FALSE(access_.loginRequired());  // a system account does not end setup mode
  EXPECT_EQ(access_.systemActor("demo", "Demo").therapistId(), demo.therapistId());
  accounts();
  expectDenied(
      Actor::setupMode(), [&] { (void)access_.systemActor("demo", "Demo"); },
      "accounts exist: log in to act as 'demo'");
  expectDenied(
      Actor::setupMode(), [&] { (void)access_.systemActor("nurse", "N"); }, "accounts exist");
}

TEST_F(AccessControlTest, WrongCredentialsGiveTheOneMessageWhetherOrNotTheUserExists) {
  accounts();
  for (const auto& [user, password] : {std::pair{"nurse", "wrong-password-1"}, std::pair{"nobody", "whatever-pass"}})
    EXPECT_EQ(messageOf<AuthenticationFailed>([&] { (void)access_.login(user, password); }), kLoginFailedMessage)
        << user;
}

}  // namespace
}  // namespace ulel::app
