#pragma once
// Who may do what: the one place below the front ends (CLI, GUI) where logins are
// checked and roles enforced, so every front end gets the same rules.
//
// Roles (roleAllows):
//   therapist  manages patients and protocols, runs sessions, reads reports;
//   admin      all of that, plus accounts, device configurations, the audit trail and the
//              clinic's identity (the reports' header).
// Setup mode: while the database has no account that can log in, there is nobody to
// authenticate, and every command is open (as before accounts existed). The only
// account that can be created then is an admin: the first admin. From then on every
// action needs an authenticated Actor, and managing accounts needs an admin.
// The credential rules themselves (password policy, Argon2id, lockout, disabled
// accounts, dummy hash) are in database::TherapistRepository; this class adds the
// role rules on top. Every refusal writes an 'access.denied' audit row.
#include <QCoreApplication>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "text/ui_text.hpp"
#include "ulel/database/therapists.hpp"

namespace ulel::database {
class Database;
}

namespace ulel::app {

enum class Permission : std::uint8_t {
  ViewPatients,        ///< list and show patients (health data)
  ManagePatients,      ///< add, edit, archive patients
  ViewProtocols,       ///< list, show, export protocols
  ManageProtocols,     ///< add, import protocols
  RunSessions,         ///< run, pause, resume, stop sessions
  ViewReports,         ///< progress reports
  ManageAccounts,      ///< create, disable, enable accounts, reset others' passwords, lockout policy
  ManageDeviceConfig,  ///< run with a device configuration other than the default, approve one for everyone
  ViewAudit,           ///< list, export and verify the audit trail
  ManageClinic,        ///< set the clinic's name and contact line (the reports' header)
};
[[nodiscard]] const char* toString(Permission p) noexcept;
/// The role table above.
[[nodiscard]] bool roleAllows(database::Role role, Permission p) noexcept;

/// The one who acts: an authenticated account, or setup mode (no login account exists).
class Actor {
 public:
  [[nodiscard]] static Actor setupMode() { return Actor(std::nullopt); }
  [[nodiscard]] static Actor of(database::Therapist account) { return Actor(std::move(account)); }
  [[nodiscard]] bool isSetupMode() const noexcept { return !account_.has_value(); }
  [[nodiscard]] const std::optional<database::Therapist>& account() const noexcept { return account_; }
  /// The therapist id recorded with what this actor does (nullopt in setup mode).
  [[nodiscard]] std::optional<std::int64_t> therapistId() const noexcept {
    return account_ ? std::optional<std::int64_t>(account_->id) : std::nullopt;
  }
  [[nodiscard]] std::string name() const { return account_ ? account_->username : std::string("(setup mode)"); }

 private:
  explicit Actor(std::optional<database::Therapist> a) : account_(std::move(a)) {}
  std::optional<database::Therapist> account_;
};

/// Refused by access control; front ends show text(), in the user's language (the CLI exits with 2).
/// what() is the English.
class AccessError : public std::runtime_error {
 public:
  explicit AccessError(const UiText& message)
      : std::runtime_error(message.english().toStdString()), message_(message) {}
  /// A message of access control: `source` marked QT_TRANSLATE_NOOP("AccessControl", …).
  explicit AccessError(const char* source, std::initializer_list<UiText> args = {})
      : AccessError(UiText("AccessControl", source, args)) {}
  [[nodiscard]] QString text() const { return message_.translated(); }

 private:
  UiText message_;
};
/// Wrong credentials of any kind. Always the same message (kLoginFailedMessage): it does not
/// say whether the user exists, is disabled or locked.
class AuthenticationFailed : public AccessError {
 public:
  AuthenticationFailed();
};
inline constexpr const char* kLoginFailedMessage = QT_TRANSLATE_NOOP(
    "AccessControl", "login failed: wrong user name or password, or the account is disabled or locked");
/// The actor's role does not allow the action (or a first-run rule refused it).
class AccessDenied : public AccessError {
 public:
  using AccessError::AccessError;
};

struct NewAccount {
  std::string username;
  std::string display_name;
  std::string password;
  database::Role role = database::Role::Therapist;
};

class AccessControl {
 public:
  explicit AccessControl(database::Database& db, database::PasswordCost cost = database::PasswordCost::Interactive,
                         database::TherapistRepository::Clock clock = {});

  /// True once an account that can log in exists: then every action needs a login.
  [[nodiscard]] bool loginRequired() const;
  /// One login attempt. Throws AuthenticationFailed (and the attempt is audited either way).
  [[nodiscard]] Actor login(const std::string& username, const std::string& password);
  /// Throws AccessDenied unless the actor may do p (setup mode: allowed until a login account
  /// exists; an account actor: its role, and it must still be active).
  void require(const Actor& actor, Permission p);
  /// A session on a device configuration other than the built-in default: allowed for an actor with
  /// ManageDeviceConfig, or when `document` (hardware::CanDeviceConfig::document, "" for none) is a device file an
  /// administrator approved (database/device_approvals.hpp). Throws AccessDenied otherwise.
  void requireDeviceConfig(const Actor& actor, const std::string& document);
  /// Approves a device file's canonical document for the sessions of every account that may run them (the
  /// station's robot, set in Settings). Needs ManageDeviceConfig; audited ('device_config.approve') when new.
  void approveDeviceConfig(const Actor& actor, const std::string& document);

  /// The first account (setup mode) must be an admin; afterwards only an admin creates accounts.
  /// Returns the id. Throws AccessDenied, or database::ValidationError / ConstraintError for bad input.
  std::int64_t addAccount(const Actor& by, const NewAccount& account);
  /// The rule of addAccount alone (front ends check it before asking for the new password).
  void requireMayAddAccount(const Actor& by, const std::string& username, database::Role role);
  [[nodiscard]] std::vector<database::Therapist> listAccounts(const Actor& by);
  /// Admins only; an admin cannot disable their own account (so one admin always remains).
  void setAccountActive(const Actor& by, const std::string& username, bool active);
  /// Anyone changes their own password; only an admin sets another account's.
  void setPassword(const Actor& by, const std::string& username, const std::string& new_password);
  [[nodiscard]] database::AccountPolicy policy() const;
  void setPolicy(const Actor& by, const database::AccountPolicy& policy);

  /// The system account `username` (created if missing, role therapist, never logs in) as an
  /// actor, for `ulel demo` in setup mode. Throws AccessDenied once login accounts exist.
  [[nodiscard]] Actor systemActor(const std::string& username, const std::string& display_name);

 private:
  /// Audits the refusal (its English) and throws AccessDenied("permission denied: <why>").
  [[noreturn]] void deny(const Actor& actor, const std::string& what, const UiText& why);

  database::Database& db_;
  database::TherapistRepository accounts_;
};

}  // namespace ulel::app
