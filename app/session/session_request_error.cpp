#include "session/session_request_error.hpp"

#include "text/error_text.hpp"

namespace ulel::app {

std::string_view sessionFieldId(SessionField field) noexcept {
  switch (field) {
    case SessionField::None:
      return "";
    case SessionField::Patient:
      return "patient";
    case SessionField::Protocol:
      return "protocol";
    case SessionField::Backend:
      return "backend";
    case SessionField::Interface:
      return "interface";
    case SessionField::Period:
      return "period";
    case SessionField::DeviceConfig:
      return "device_config";
    case SessionField::Subject:
      return "subject";
    case SessionField::Spasticity:
      return "spasticity";
    case SessionField::Spasms:
      return "spasms";
    case SessionField::StartPose:
      return "start_pose";
    case SessionField::ReferencePose:
      return "reference_pose";
    case SessionField::ClockMode:
      return "clock";
  }
  return "";
}

SessionRequestError::SessionRequestError(SessionField field, std::string code, const char* source,
                                         std::initializer_list<UiText> args)
    : SessionRequestError(field, std::move(code), UiText(kSessionContext, source, args)) {}

SessionRequestError::SessionRequestError(SessionField field, std::string code, UiText message)
    : std::runtime_error(message.english().toStdString()),
      field_(field),
      code_(std::move(code)),
      message_(std::move(message)) {}

SessionRequestError::SessionRequestError(SessionField field, const CodedError& cause)
    : std::runtime_error(cause.what()),
      field_(field),
      code_(cause.code()),
      cause_(std::make_shared<const CodedError>(cause)) {}

QString SessionRequestError::text() const {
  if (cause_) return errorText(*cause_);
  return message_.translated();
}

}  // namespace ulel::app
