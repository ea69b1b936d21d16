#include "session/controller_factory.hpp"

#include "session/session_request_error.hpp"
#include "ulel/control/adaptive_controller.hpp"
#include "ulel/control/aitsmc.hpp"
#include "ulel/control/controller_kind.hpp"
#include "ulel/control/pd_gravity.hpp"
#include "ulel/observe/observer_factory.hpp"
#include "ulel/observe/observer_kind.hpp"

namespace ulel::app {
namespace {

// The protocol validation's codes (protocols/validation.cpp): one text each, text/error_text.cpp.
[[noreturn]] void throwUnknown(const char* code, const char* what, const std::string& name, const std::string& valid) {
  throw SessionRequestError(SessionField::Protocol,
                            CodedError(code, {{"name", name}, {"valid", valid}},
                                       std::string("unknown ") + what + " \"" + name + "\" (known: " + valid + ")"));
}

}  // namespace

std::unique_ptr<control::Controller> makeController(const std::string& name, const model::NominalModel& nominal) {
  using control::ControllerKind;
  const auto kind = control::parseController(name);
  if (!kind) throwUnknown("protocol.controller.unknown", "controller", name, control::controllerNameList());
  switch (*kind) {
    case ControllerKind::Pd:
      return std::make_unique<control::PdGravityController>(nominal);
    case ControllerKind::Aitsmc: {
      // A nominal model with the reflected inertia needs the retuned wrist gain (model card).
      const bool with_ia = nominal.reflected_inertia_kgm2.squaredNorm() > 0.0;
      return std::make_unique<control::AitsmcController>(
          nominal, with_ia ? control::AitsmcGains::withReflectedInertiaModel() : control::AitsmcGains{});
    }
    case ControllerKind::Adaptive:  // ch. 3, with (gamma = 20) or without the estimator
    case ControllerKind::AdaptiveNoEstimator:
      return std::make_unique<control::AdaptiveController>(
          control::thesisE1AdaptiveConfig(nominal, *kind == ControllerKind::Adaptive ? 20.0 : 0.0));
  }
  throwUnknown("protocol.controller.unknown", "controller", name, control::controllerNameList());
}

std::unique_ptr<observe::InteractionObserver> makeObserver(const std::string& name, const model::DeviceConfig& device,
                                                           double encoder_counts_per_rev,
                                                           const Vec3& position_noise_std_rad) {
  if (!observe::parseObserver(name))
    throwUnknown("protocol.observer.unknown", "observer", name, observe::observerNameList());
  return observe::makeObserver(name, device, encoder_counts_per_rev, position_noise_std_rad);
}

}  // namespace ulel::app
