// AccountService: the first account is an admin; afterwards only an admin adds, lists, disables
// accounts, sets another's password and the lockout policy; everyone changes their own password.
// A refused call writes nothing but its 'access.denied' row.
#include <gtest/gtest.h>

#include "service_fixture.hpp"

namespace ulel::app::testing {
namespace {

constexpr const char* kAccounts =
    "SELECT group_concat(username || '/' || role || '/' || active || '/' || password_hash, '|') FROM therapists";
constexpr const char* kPolicy = "SELECT group_concat(max_failed_logins || '/' || lockout_s) FROM account_policy";

class AccountServiceTest : public ServiceTest {};

TEST_F(AccountServiceTest, TheFirstAccountMustBeAnAdmin) {
  expectRefused(
      "first therapist",
      [&] {
        (void)s().accounts().add(Actor::setupMode(), {"nurse", "Nora", kTherapistPassword, Role::Therapist});
      },
      kAccounts);
  EXPECT_FALSE(s().accounts().loginRequired());
  accounts();
  EXPECT_TRUE(s().accounts().loginRequired());
}

TEST_F(AccountServiceTest, ATherapistManagesNoAccountButItsOwnPassword) {
  accounts();
  expectRefused(
      "add",
      [&] {
        (void)s().accounts().add(therapist_, {"other", "O", kTherapistPassword, Role::Therapist});
      },
      kAccounts);
  expectRefused("requireMayAdd", [&] { s().accounts().requireMayAdd(therapist_, "other", Role::Therapist); });
  expectRefused("list", [&] { (void)s().accounts().list(therapist_); });
  expectRefused(
      "disable", [&] { s().accounts().setActive(therapist_, "boss", false); }, kAccounts);
  expectRefused("requireMaySetPassword", [&] { s().accounts().requireMaySetPassword(therapist_, "boss"); });
  expectRefused(
      "setPassword", [&] { s().accounts().setPassword(therapist_, "boss", "a-new-password-2"); }, kAccounts);
  expectRefused("policy", [&] { (void)s().accounts().policy(therapist_); });
  expectRefused(
      "setPolicy", [&] { s().accounts().setPolicy(therapist_, AccountPolicy{}); }, kPolicy);

  // Its own password: allowed, and the new one logs in.
  EXPECT_NO_THROW(s().accounts().requireMaySetPassword(therapist_, "nurse"));
  s().accounts().setPassword(therapist_, "nurse", "a-new-password-2");
  EXPECT_NO_THROW((void)s().accounts().login("nurse", "a-new-password-2"));
}

TEST_F(AccountServiceTest, AnAdminManagesTheAccounts) {
  accounts();
  EXPECT_EQ(s().accounts().list(admin_).size(), 2U);
  s().accounts().setActive(admin_, "nurse", false);
  EXPECT_THROW((void)s().accounts().login("nurse", kTherapistPassword), AuthenticationFailed);
  s().accounts().setActive(admin_, "nurse", true);
  AccountPolicy policy = s().accounts().policy(admin_);
  policy.max_failed_logins = 7;
  s().accounts().setPolicy(admin_, policy);
  EXPECT_EQ(s().accounts().policy(admin_).max_failed_logins, 7);
  EXPECT_EQ(denials(), 0);
}

}  // namespace
}  // namespace ulel::app::testing
