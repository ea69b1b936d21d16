#pragma once
// What the shell's screens say when the app's services refuse something: in the user's language
// and in the same words as the CLI (coded errors through errorText(), database::ValidationError's
// messages, AccessControl's refusals; a failed log-in always says kLoginFailedMessage's text).
#include <QCoreApplication>
#include <QString>
#include <exception>

namespace ulel::app {

class ShellText {
  Q_DECLARE_TR_FUNCTIONS(ShellText)
 public:
  /// The failed log-in (kLoginFailedMessage), translated.
  [[nodiscard]] static QString loginFailed();
  /// The two password fields differ (the CLI's words).
  [[nodiscard]] static QString passwordsDiffer();
  /// What `error` (from a service call) means for the user.
  [[nodiscard]] static QString errorMessage(const std::exception_ptr& error);
};

}  // namespace ulel::app
