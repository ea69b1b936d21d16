#include "cli/session_field_flags.hpp"

namespace ulel::app {

QString sessionFieldFlag(SessionField field, bool can_backend) {
  switch (field) {
    case SessionField::None:
      return {};
    case SessionField::Patient:
      return QStringLiteral("--patient");
    case SessionField::Protocol:
      return QStringLiteral("--protocol");
    case SessionField::Backend:
      return QStringLiteral("--backend");
    case SessionField::Interface:
      return QStringLiteral("--interface");
    case SessionField::Period:
      return QStringLiteral("--period-ms");
    case SessionField::DeviceConfig:
      return can_backend ? QStringLiteral("--device-config") : QStringLiteral("--config");
    case SessionField::Subject:
      return QStringLiteral("--subject");
    case SessionField::Spasticity:
      return QStringLiteral("--spasticity");
    case SessionField::Spasms:
      return QStringLiteral("--spasm");
    case SessionField::StartPose:
      return QStringLiteral("--start-pose");
    case SessionField::ReferencePose:
      return QStringLiteral("--confirm-reference-pose");
    case SessionField::ClockMode:
      return QStringLiteral("--sync-clock-drives");
  }
  return {};
}

UsageError sessionUsageError(const SessionRequestError& e, bool can_backend) {
  const QString flag = sessionFieldFlag(e.field(), can_backend);
  return UsageError(UiText(flag.isEmpty() ? e.text() : flag + QStringLiteral(": ") + e.text()));
}

}  // namespace ulel::app
