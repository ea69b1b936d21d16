#pragma once
// Why a session request cannot run, in the domain's words: a stable code, the request field
// it is about, and the message (context "ulel::session", or a lower layer's coded error).
// Front ends map the field to their own control: the CLI to its flag (cli/session_field_flags),
// the GUI to the widget it marks. No text here names a command-line flag.
#include <QString>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "text/ui_text.hpp"
#include "ulel/error.hpp"

namespace ulel::app {

/// The translation context of the session service's own messages.
inline constexpr const char* kSessionContext = "ulel::session";

/// The part of a SessionRequest (session_request.hpp) an error is about.
enum class SessionField : std::uint8_t {
  None,           ///< the request as a whole (the robot is busy, the database, the record clock)
  Patient,        ///< SessionRequest::patient_identifier
  Protocol,       ///< SessionRequest::protocol_id
  Backend,        ///< SessionRequest::backend (which robot)
  Interface,      ///< CanRobotBackend::can.interface
  Period,         ///< the control period (CanRobotBackend::can.period_s)
  DeviceConfig,   ///< SessionRequest::device / the CAN device file
  Subject,        ///< SimulatedArmBackend::subject
  Spasticity,     ///< SimulatedArmBackend::spasticity_gain_Nmsprad
  Spasms,         ///< SimulatedArmBackend::spasms
  StartPose,      ///< SimulatedArmBackend::start_pose_rad, or the robot's measured pose
  ReferencePose,  ///< CanRobotBackend::confirm_reference_pose (referencing)
  ClockMode,      ///< SessionRequest::clock
};

/// The field's stable identifier ("patient", "protocol", "backend", "interface", "period",
/// "device_config", "subject", "spasticity", "spasms", "start_pose", "reference_pose", "clock", "" for None).
[[nodiscard]] std::string_view sessionFieldId(SessionField field) noexcept;

class SessionRequestError : public std::runtime_error {
 public:
  /// A message of the session service: `source` marked QT_TRANSLATE_NOOP("ulel::session", …),
  /// `code` a stable dotted name ("session.spasticity.not_positive"); `args` fill %1, %2, ….
  SessionRequestError(SessionField field, std::string code, const char* source,
                      std::initializer_list<UiText> args = {});
  /// A lower layer's coded error about `field`: code() is the cause's code.
  SessionRequestError(SessionField field, const CodedError& cause);

  [[nodiscard]] SessionField field() const noexcept { return field_; }
  [[nodiscard]] const std::string& code() const noexcept { return code_; }
  /// The coded error this one reports, or nullptr.
  [[nodiscard]] const CodedError* cause() const noexcept { return cause_.get(); }
  /// The message in the user's language (the cause's through text/error_text.hpp).
  [[nodiscard]] QString text() const;

 private:
  SessionRequestError(SessionField field, std::string code, UiText message);

  SessionField field_;
  std::string code_;
  UiText message_;
  std::shared_ptr<const CodedError> cause_;
};

}  // namespace ulel::app
