#include "gui/shell/shell_text.hpp"

#include "access/access_control.hpp"
#include "text/error_text.hpp"
#include "ulel/error.hpp"

namespace ulel::app {

QString ShellText::loginFailed() {
  // Source text: kLoginFailedMessage (a test checks that they agree).
  return tr("login failed: wrong user name or password, or the account is disabled or locked");
}

QString ShellText::passwordsDiffer() { return tr("the two passwords differ; nothing was changed"); }

QString ShellText::errorMessage(const std::exception_ptr& error) {
  if (!error) return {};
  try {
    std::rethrow_exception(error);
  } catch (const AuthenticationFailed&) {
    return loginFailed();
  } catch (const CodedError& e) {  // database::ValidationError, ConstraintError, ...: the CLI's words
    return errorText(e);
  } catch (const std::exception& e) {  // AccessDenied and the like: their own message, as the CLI prints it
    return QString::fromUtf8(e.what());
  } catch (...) {
    return tr("unexpected error");
  }
}

}  // namespace ulel::app
