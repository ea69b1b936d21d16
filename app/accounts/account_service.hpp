#pragma once
// The accounts of the station (therapists and admins) as a service for every front end: log-in,
// add, list, disable and enable, passwords, the lockout policy. The rules are AccessControl's
// (access/access_control.hpp): the first account is an admin, afterwards only an admin manages
// accounts; everyone changes their own password. Each call checks them first; refusals are
// AccessDenied / AuthenticationFailed, or database::ValidationError / ConstraintError for bad input.
#include <string>
#include <vector>

#include "access/access_control.hpp"
#include "ulel/database/therapists.hpp"

namespace ulel::app {

// The account records, for the front ends (which include no ulel/database/ header).
using Role = database::Role;
using AccountPolicy = database::AccountPolicy;
using PasswordCost = database::PasswordCost;
using database::roleFromText;
using database::toText;

class AccountService {
 public:
  explicit AccountService(AccessControl& access) : access_(access) {}

  /// True once an account that can log in exists: then every action needs a login.
  [[nodiscard]] bool loginRequired() const { return access_.loginRequired(); }
  /// One login attempt (audited either way). Throws AuthenticationFailed.
  [[nodiscard]] Actor login(const std::string& username, const std::string& password) {
    return access_.login(username, password);
  }
  /// The rule of add() alone (checked before a front end asks for the new password).
  void requireMayAdd(const Actor& by, const std::string& username, Role role) {
    access_.requireMayAddAccount(by, username, role);
  }
  /// Creates an account; returns its id.
  std::int64_t add(const Actor& by, const NewAccount& account) { return access_.addAccount(by, account); }
  [[nodiscard]] std::vector<database::Therapist> list(const Actor& by) { return access_.listAccounts(by); }
  /// Admins only; an admin cannot disable their own account.
  void setActive(const Actor& by, const std::string& username, bool active) {
    access_.setAccountActive(by, username, active);
  }
  /// The rule of setPassword() alone: one's own password, or an admin (before asking for it).
  void requireMaySetPassword(const Actor& by, const std::string& username);
  void setPassword(const Actor& by, const std::string& username, const std::string& new_password) {
    access_.setPassword(by, username, new_password);
  }
  /// The lockout rule (ManageAccounts).
  [[nodiscard]] AccountPolicy policy(const Actor& by);
  void setPolicy(const Actor& by, const AccountPolicy& policy) { access_.setPolicy(by, policy); }
  /// The system account `username` as an actor (setup mode only), e.g. for the demo clinic.
  [[nodiscard]] Actor systemActor(const std::string& username, const std::string& display_name) {
    return access_.systemActor(username, display_name);
  }

 private:
  AccessControl& access_;
};

}  // namespace ulel::app
