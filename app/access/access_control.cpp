#include "access/access_control.hpp"

#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/device_approvals.hpp"
#include "ulel/database/error.hpp"

namespace ulel::app {

using database::Role;

const char* toString(Permission p) noexcept {
  switch (p) {
    case Permission::ViewPatients:
      return "view patients";
    case Permission::ManagePatients:
      return "manage patients";
    case Permission::ViewProtocols:
      return "view protocols";
    case Permission::ManageProtocols:
      return "manage protocols";
    case Permission::RunSessions:
      return "run sessions";
    case Permission::ViewReports:
      return "view reports";
    case Permission::ManageAccounts:
      return "manage accounts";
    case Permission::ManageDeviceConfig:
      return "manage device configurations";
    case Permission::ViewAudit:
      return "view the audit trail";
    case Permission::ManageClinic:
      return "manage the clinic's identity";
  }
  return "unknown";
}

bool roleAllows(Role role, Permission p) noexcept {
  switch (p) {
    case Permission::ViewPatients:
    case Permission::ManagePatients:
    case Permission::ViewProtocols:
    case Permission::ManageProtocols:
    case Permission::RunSessions:
    case Permission::ViewReports:
      return role == Role::Therapist || role == Role::Admin;
    case Permission::ManageAccounts:
    case Permission::ManageDeviceConfig:
    case Permission::ViewAudit:
    case Permission::ManageClinic:
      return role == Role::Admin;
  }
  return false;
}

AuthenticationFailed::AuthenticationFailed() : AccessError(kLoginFailedMessage) {}

AccessControl::AccessControl(database::Database& db, database::PasswordCost cost,
                             database::TherapistRepository::Clock clock)
    : db_(db), accounts_(db, cost, std::move(clock)) {}

bool AccessControl::loginRequired() const { return accounts_.loginAccountsExist(); }

Actor AccessControl::login(const std::string& username, const std::string& password) {
  database::LoginOutcome o = accounts_.login(username, password);
  if (o.result != database::LoginResult::Ok || !o.account) throw AuthenticationFailed();
  return Actor::of(std::move(*o.account));
}

void AccessControl::deny(const Actor& actor, const std::string& what, const UiText& why) {
  database::AuditLog(db_).record(actor.therapistId(), database::audit_action::kAccessDenied, what,
                                 why.english().toStdString());
  throw AccessDenied(QT_TRANSLATE_NOOP("AccessControl", "permission denied: %1"), {why});
}

void AccessControl::require(const Actor& actor, Permission p) {
  if (actor.isSetupMode()) {
    if (!loginRequired()) return;
    deny(actor, std::string("permission:") + toString(p),
         UiText("AccessControl", QT_TRANSLATE_NOOP("AccessControl", "this database has accounts: log in to %1"),
                {QString::fromLatin1(toString(p))}));
  }
  const database::Therapist current = accounts_.get(actor.account()->id);  // disabled since the login?
  if (!current.active)
    deny(actor, std::string("permission:") + toString(p),
         UiText("AccessControl", QT_TRANSLATE_NOOP("AccessControl", "the account is disabled")));
  if (!roleAllows(current.role, p)) {
    deny(actor, std::string("permission:") + toString(p),
         UiText("AccessControl", QT_TRANSLATE_NOOP("AccessControl", "the role %1 may not %2"),
                {QString::fromLatin1(database::toText(current.role)), QString::fromLatin1(toString(p))}));
  }
}

void AccessControl::requireDeviceConfig(const Actor& actor, const std::string& document) {
  if (document.empty()) return require(actor, Permission::ManageDeviceConfig);
  if (database::DeviceApprovals(db_).isApproved(document)) return;
  // A device file, not (or no longer) approved: those who may approve it may run it; the others are told why.
  const bool may = actor.isSetupMode() ? !loginRequired() : [&] {
    const database::Therapist current = accounts_.get(actor.account()->id);
    return current.active && roleAllows(current.role, Permission::ManageDeviceConfig);
  }();
  if (may) return;
  deny(actor, std::string("permission:") + toString(Permission::ManageDeviceConfig),
       UiText("AccessControl",
              QT_TRANSLATE_NOOP("AccessControl",
                                "this device file is not approved for sessions (new, or changed since an "
                                "administrator approved it): an administrator saves the station's robot in the "
                                "Settings again")));
}

void AccessControl::approveDeviceConfig(const Actor& actor, const std::string& document) {
  require(actor, Permission::ManageDeviceConfig);
  (void)database::DeviceApprovals(db_).approve(document, actor.therapistId());
}

void AccessControl::requireMayAddAccount(const Actor& by, const std::string& username, Role role) {
  if (!loginRequired()) {
    if (role != Role::Admin) {
      deny(by, "therapist:" + username,
           UiText("AccessControl",
                  QT_TRANSLATE_NOOP(
                      "AccessControl",
                      "the first account must be an admin (ulel therapist add --username NAME --role admin)")));
    }
    return;
  }
  if (by.isSetupMode())
    deny(by, "therapist:" + username,
         UiText("AccessControl",
                QT_TRANSLATE_NOOP("AccessControl", "accounts exist: only an admin may create accounts")));
  require(by, Permission::ManageAccounts);
}

std::int64_t AccessControl::addAccount(const Actor& by, const NewAccount& a) {
  requireMayAddAccount(by, a.username, a.role);
  return accounts_.create(a.username, a.display_name, a.password, a.role, by.therapistId());
}

std::vector<database::Therapist> AccessControl::listAccounts(const Actor& by) {
  require(by, Permission::ManageAccounts);
  return accounts_.list();
}

void AccessControl::setAccountActive(const Actor& by, const std::string& username, bool active) {
  require(by, Permission::ManageAccounts);
  const database::Therapist t = accounts_.getByUsername(username);
  if (!active && by.account() && by.account()->id == t.id) {
    deny(by, "therapist:" + username,
         UiText("AccessControl", QT_TRANSLATE_NOOP("AccessControl", "an admin cannot disable their own account")));
  }
  accounts_.setActive(t.id, active, by.therapistId());
}

void AccessControl::setPassword(const Actor& by, const std::string& username, const std::string& new_password) {
  const bool self = by.account() && by.account()->username == username;
  if (self) {
    require(by, Permission::ViewPatients);  // any active account of a known role
  } else {
    require(by, Permission::ManageAccounts);
  }
  const database::Therapist t = accounts_.getByUsername(username);
  accounts_.changePassword(t.id, new_password, by.therapistId());
}

database::AccountPolicy AccessControl::policy() const { return accounts_.policy(); }

void AccessControl::setPolicy(const Actor& by, const database::AccountPolicy& policy) {
  require(by, Permission::ManageAccounts);
  accounts_.setPolicy(policy, by.therapistId());
}

Actor AccessControl::systemActor(const std::string& username, const std::string& display_name) {
  if (loginRequired()) {
    deny(Actor::setupMode(), "therapist:" + username,
         UiText("AccessControl", QT_TRANSLATE_NOOP("AccessControl", "accounts exist: log in to act as '%1'"),
                {QString::fromStdString(username)}));
  }
  auto existing = accounts_.findByUsername(username);
  if (existing && existing->can_login) {
    deny(Actor::setupMode(), "therapist:" + username,
         UiText("AccessControl", QT_TRANSLATE_NOOP("AccessControl", "'%1' is a login account"),
                {QString::fromStdString(username)}));
  }
  if (!existing) {
    accounts_.createSystemAccount(username, display_name, Role::Therapist);
    existing = accounts_.findByUsername(username);
  }
  return Actor::of(*existing);
}

}  // namespace ulel::app
