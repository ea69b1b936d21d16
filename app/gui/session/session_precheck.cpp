#include "gui/session/session_precheck.hpp"

#include <QCoreApplication>
#include <QLocale>
#include <cmath>

#include "session/session_recording.hpp"
#include "session/session_service.hpp"
#include "session/session_setup.hpp"
#include "text/error_text.hpp"
#include "ulel/protocols/protocol_error.hpp"
#include "ulel/protocols/validation.hpp"
#include "ulel/session/backend_kind.hpp"

namespace ulel::app {

namespace {

PreCheckItem passed(QString text) { return {PreCheckItem::Status::Passed, std::move(text)}; }
PreCheckItem failed(QString text) { return {PreCheckItem::Status::Failed, std::move(text)}; }

QString minutesSeconds(double s) {
  const int total = static_cast<int>(std::lround(s));
  return QStringLiteral("%1:%2").arg(total / 60).arg(total % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace

PreCheck checkSessionRequest(database::Database& db, const std::optional<Actor>& actor, const SessionRequest& request) {
  PreCheck c;
  const QString not_checked = QCoreApplication::translate("ulel::app::SessionPreCheck", "Not checked: see above");
  // 1. Who may.
  if (!actor) {
    c.access = failed(QCoreApplication::translate("ulel::app::SessionPreCheck", "Nobody is logged in"));
  } else {
    try {
      requireMayRunSession(db, *actor, request);
      c.access = passed(QCoreApplication::translate("ulel::app::SessionPreCheck", "%1 may run sessions")
                            .arg(QString::fromStdString(actor->name())));
    } catch (const AccessError& e) {
      c.access = failed(QString::fromStdString(e.what()));
    }
  }
  // 2. What: the same build the service does, nothing stored.
  std::optional<SessionSetup> setup;
  if (request.patient_identifier.empty() || request.protocol_id.empty()) {
    c.range = failed(request.patient_identifier.empty()
                         ? QCoreApplication::translate("ulel::app::SessionPreCheck", "Choose a patient")
                         : QCoreApplication::translate("ulel::app::SessionPreCheck", "Choose a protocol"));
    c.duration = failed(not_checked);
    c.backend = failed(not_checked);
    return c;
  }
  Patient patient;
  try {
    SessionInputs in = loadSessionInputs(db, request);
    patient = std::move(in.patient);
    const protocols::Prescription& prescription = in.prescription;
    const model::DeviceConfig device = request.device.value_or(model::defaultDeviceConfig());
    // The range issues in the user's language (the shared error codes), then the rest of the build.
    const auto issues =
        protocols::validate(prescription, device, protocols::patientRangeFrom(patient.data.prescribed_range));
    if (!issues.empty()) {
      QStringList lines;
      for (const auto& i : issues) lines << errorText(i.code, i.params, i.message);
      c.range = failed(lines.join(QLatin1Char('\n')));
    } else {
      if (const auto* arm = std::get_if<SimulatedArmBackend>(&request.backend)) {
        setup = buildSimulatedSession(patient, prescription, simulatedOptions(*arm, device));
      } else {
        // The real robot's session is planned from the pose the encoders measure once the drives are
        // on (the service's planFromPose); the estimate plans it from the protocol's rest pose.
        const auto& can = std::get<CanRobotBackend>(request.backend);
        setup = buildRobotSession(patient, prescription, device, can.can.robot.counts_per_rev);
        planFromPose(*setup, patient, device, prescription.rest_pose_rad);
      }
      c.range = passed(QCoreApplication::translate("ulel::app::SessionPreCheck",
                                                   "Within the device's range and the range prescribed for %1")
                           .arg(QString::fromStdString(patient.data.identifier)));
    }
  } catch (const std::exception&) {  // an unknown patient or protocol, a document that does not parse, a bad arm
    c.range = failed(sessionErrorText(std::current_exception(), &c.field));
  }
  if (!setup) {
    c.duration = failed(not_checked);
    c.backend = failed(not_checked);
    return c;
  }
  c.duration_s = setup->trajectory->duration();
  c.duration =
      passed(QCoreApplication::translate("ulel::app::SessionPreCheck",
                                         "About %1 (min:s): ramp-in %2 s, exercise %3 s, ramp-out %4 s")
                 .arg(minutesSeconds(*c.duration_s))
                 .arg(QLocale().toString(setup->trajectory->rampInEnd_s(), 'f', 0))
                 .arg(QLocale().toString(setup->trajectory->exerciseEnd_s() - setup->trajectory->rampInEnd_s(), 'f', 0))
                 .arg(QLocale().toString(*c.duration_s - setup->trajectory->exerciseEnd_s(), 'f', 0)));
  // 3. The robot: built (above) and free (this station's lock, taken and released at once).
  if (const auto* can = std::get_if<CanRobotBackend>(&request.backend)) {
    if (request.clock == session::ClockMode::Lockstep && !can->drives_on_sync_clock) {
      c.backend = failed(QCoreApplication::translate(
          "ulel::cli",
          "the real robot runs at the wall clock: a lockstep session over CAN needs drives that step "
          "per SYNC (`ulel drives simulate --sync-clock`)"));
      return c;
    }
    try {
      (void)SessionRecording::lockDevice(db, std::string(session::toString(session::BackendKind::Canopen)),
                                         can->can.interface, "pre-check");
      // Free: the robot check's answer (the page's worker thread) decides this row.
      c.backend = {PreCheckItem::Status::Pending,
                   QCoreApplication::translate("ulel::app::SessionPreCheck", "Checking the robot on %1…")
                       .arg(QString::fromStdString(can->can.interface))};
    } catch (const std::exception&) {
      c.backend = failed(sessionErrorText(std::current_exception(), &c.field));
    }
    return c;
  }
  try {
    const std::string sim(session::toString(session::BackendKind::Sim));
    (void)SessionRecording::lockDevice(db, sim, sim, "pre-check");
    const auto& arm = setup->simulated_arm;
    c.backend =
        passed(arm ? QCoreApplication::translate("ulel::app::SessionPreCheck", "Simulated arm ready (%1 m, %2 kg)")
                         .arg(QLocale().toString(arm->height_m, 'f', 2))
                         .arg(QLocale().toString(arm->body_mass_kg, 'f', 0))
                   : QCoreApplication::translate("ulel::app::SessionPreCheck", "Simulated robot ready (no arm)"));
  } catch (const std::exception& e) {
    c.backend = failed(QString::fromStdString(e.what()));
  }
  return c;
}

QString sessionErrorText(const std::exception_ptr& error, SessionField* field) {
  if (field != nullptr) *field = SessionField::None;
  try {
    std::rethrow_exception(error);
  } catch (const SessionRequestError& e) {
    if (field != nullptr) *field = e.field();
    return e.text();
  } catch (const AccessError& e) {
    return e.text();
  } catch (const SessionBackendError& e) {
    return e.text();
  } catch (const CodedError& e) {
    return errorText(e);
  } catch (const std::exception& e) {
    // Until the session layer throws SessionRequestError everywhere: its English text.
    return QString::fromStdString(e.what());
  } catch (...) {
    return QCoreApplication::translate("ulel::app::SessionPage", "unknown error");
  }
}

PreCheckItem databaseItem(const std::optional<std::string>& problem) {
  if (!problem) return passed(QCoreApplication::translate("ulel::app::SessionPreCheck", "Database sound and writable"));
  return failed(QCoreApplication::translate("ulel::app::SessionPreCheck", "Database not usable: %1")
                    .arg(QString::fromStdString(*problem)));
}

}  // namespace ulel::app
