#include "accounts/account_service.hpp"

namespace ulel::app {

void AccountService::requireMaySetPassword(const Actor& by, const std::string& username) {
  if (username != by.name()) access_.require(by, Permission::ManageAccounts);
}

AccountPolicy AccountService::policy(const Actor& by) {
  access_.require(by, Permission::ManageAccounts);
  return access_.policy();
}

}  // namespace ulel::app
