#include "session/session_service.hpp"

#include <QString>
#include <algorithm>
#include <cmath>
#include <thread>
#include <utility>

#include "patients/patient_identifier.hpp"
#include "session/backend_keep_alive.hpp"
#include "session/device_document.hpp"
#include "session/display_tap.hpp"
#include "session/passive_resistance_tap.hpp"
#include "session/robot_referencing.hpp"
#include "session/session_recording.hpp"
#include "session/session_request_error.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/hardware/device_config_file.hpp"
#include "ulel/identify/passive_resistance.hpp"
#include "ulel/protocols/protocol_file.hpp"
#include "ulel/session/backend_kind.hpp"
#include "ulel/session/recorder.hpp"

namespace ulel::app {
namespace {

// What the session row and the station's device lock call the robots (the one table). The real robot's
// device is its CAN interface: two sessions on one bus are refused, two benches on two buses are not.
const std::string kSimulatedBackend(session::toString(session::BackendKind::Sim));
const std::string kSimulatedDevice = kSimulatedBackend;
const std::string kCanopenBackend(session::toString(session::BackendKind::Canopen));

}  // namespace

const char* toString(ServiceState s) noexcept {
  switch (s) {
    case ServiceState::Ready:
      return "ready";
    case ServiceState::Running:
      return "running";
    case ServiceState::Ended:
      return "ended";
    case ServiceState::Finished:
      return "finished";
  }
  return "unknown";
}

SessionService::SessionService(database::Database& db, const Actor& actor, const SessionRequest& request)
    : db_(db), clock_(request.clock) {
  // 1. Who may.
  AccessControl access(db);
  access.require(actor, Permission::RunSessions);
  if (request.device) access.requireDeviceConfig(actor, deviceDocumentOf(request));  // unless an admin approved it
  if (request.record_clock && request.record_clock() > std::chrono::system_clock::now() + std::chrono::seconds(1))
    throw SessionRequestError(
        SessionField::None, "session.record_clock.future",
        QT_TRANSLATE_NOOP("ulel::session", "a session cannot be recorded as starting in the future"));

  // 2. What: the patient, the protocol, and everything built from them (validated there).
  protocols::Prescription prescription;
  try {
    patient_ = patientRepository(db).getByIdentifier(
        normalizePatientIdentifier(QString::fromStdString(request.patient_identifier)));
  } catch (const database::NotFoundError& e) {
    throw SessionRequestError(SessionField::Patient, e);
  }
  try {
    prescription = protocols::parseProtocol(database::ProtocolStore(db).get(request.protocol_id).document_json);
  } catch (const database::NotFoundError& e) {
    throw SessionRequestError(SessionField::Protocol, e);
  }
  const model::DeviceConfig device = request.device.value_or(model::defaultDeviceConfig());
  const std::string holder = "patient " + patient_.data.identifier + ", protocol " + prescription.id;
  session::EngineConfig ec;
  ec.clock = request.clock;
  ec.max_session_s = device.max_session_s;
  std::string backend_name = kSimulatedBackend;
  std::optional<database::DeviceLock> lock;
  if (const auto* arm = std::get_if<SimulatedArmBackend>(&request.backend)) {
    setup_ = buildSimulatedSession(patient_, prescription, simulatedOptions(*arm, device));
    makeEngine(ec);
    // 3. The robot is this station's: lock it before touching it.
    lock.emplace(SessionRecording::lockDevice(db, kSimulatedBackend, kSimulatedDevice, holder));
    // 4. Configure and activate the backend (brakes on, zero torque).
    try {
      engine_->prepare();
    } catch (const std::exception& e) {
      throw SessionBackendError(e.what());
    }
  } else {
    backend_name = kCanopenBackend;
    lock.emplace(prepareCanRobot(db, std::get<CanRobotBackend>(request.backend), device, prescription, holder, ec));
  }

  // 5. Only now, with the backend active, is the session stored and its recording wired:
  //    Recorder -> DisplayTap -> PassiveResistanceTap -> SqliteSessionSink.
  try {
    database::NewSession ns;
    ns.patient_id = patient_.id;
    ns.therapist_id = actor.therapistId();
    ns.protocol_id = prescription.id;
    ns.backend = backend_name;
    ns.device_config_json = hardware::serializeDeviceConfig(device);
    ns.controller = prescription.controller;
    ns.observer = setup_.observer_name;
    if (request.recording.lossless) ns.stored_rate_hz = 1000.0;
    if (request.recording.float64) ns.encoding = database::SampleEncoding::Float64;
    if (request.record_clock) ns.started_at = database::utcTimeText(request.record_clock());
    recording_ = std::make_unique<SessionRecording>(db, std::move(*lock), ns, holder, request.record_clock);
    session_id_ = recording_->id();
    passive_tap_ = std::make_unique<PassiveResistanceTap>(
        recording_->sink(), device.geometry, setup_.expected_arm_chi, setup_.fit_reference_rad,
        [this](const identify::PassiveResistanceAccumulator& acc) { storePassiveFits(acc); });
    display_ = std::make_unique<DisplayTap>(*passive_tap_, displayStrideFor(ec.period_s));
    recorder_ = std::make_unique<session::Recorder>(*engine_, *display_);
  } catch (...) {
    keep_alive_.reset();      // the bus is this thread's again
    (void)engine_->finish();  // the backend goes back to inactive, brakes on
    throw;
  }
}

void SessionService::makeEngine(const session::EngineConfig& ec) {
  try {
    engine_ = std::make_unique<session::SessionEngine>(*setup_.robot, *setup_.controller, setup_.observer.get(),
                                                       setup_.plan, setup_.safety, ec);
  } catch (const std::invalid_argument& e) {  // a plan the supervisor would not follow
    throw SessionRequestError(SessionField::None, "session.plan.invalid",
                              QT_TRANSLATE_NOOP("ulel::session", "the session cannot be planned: %1"),
                              {QString::fromUtf8(e.what())});
  }
}

database::DeviceLock SessionService::prepareCanRobot(database::Database& db, const CanRobotBackend& can,
                                                     const model::DeviceConfig& device,
                                                     const protocols::Prescription& prescription,
                                                     const std::string& holder, session::EngineConfig& ec) {
  if (clock_ == session::ClockMode::Lockstep && !can.drives_on_sync_clock)
    throw SessionRequestError(
        SessionField::ClockMode, "session.clock.lockstep_needs_sync_drives",
        QT_TRANSLATE_NOOP("ulel::session",
                          "the real robot runs at the wall clock: a lockstep session over CAN needs drives that step "
                          "per SYNC (simulated drives on the SYNC clock)"));
  hardware::CanopenRobotConfig rc = can.can.robot;
  rc.device = device;  // one device description for the model, the safety limits and the drives' scaling
  const auto period_ns = static_cast<std::int64_t>(std::llround(rc.period_s * 1e9));
  // read() waits for a TPDO that is not there yet (bounded): in lockstep until the drives have answered the
  // last SYNC, as long as a lifecycle transition may take (drives on the SYNC clock are never late, only slow:
  // a loaded machine, the VM); at the wall clock at most half a period (the samples of the SYNC one period ago
  // are normally in).
  rc.tpdo_wait_ns =
      std::max(rc.tpdo_wait_ns, clock_ == session::ClockMode::Lockstep ? rc.lifecycle_timeout_ns : period_ns / 2);
  ec.period_s = rc.period_s;
  setup_ = buildRobotSession(patient_, prescription, device, rc.counts_per_rev);

  // 3. The bus is this station's: lock it before touching the drives.
  database::DeviceLock lock = SessionRecording::lockDevice(db, kCanopenBackend, can.can.interface, holder);
  // 4. Open the bus, start the drives up (NMT, SDO configuration, CiA 402 to Switched on: brakes on).
  std::unique_ptr<hardware::CanopenRobot> opened = openConfiguredCanRobot(can, rc);
  hardware::CanopenRobot* robot = opened.get();
  setup_.robot = std::move(opened);
  // No session starts unreferenced (incremental encoders): reference now if the therapist confirmed the
  // pose, else refuse before anything is stored (the engine's pre-checks would refuse it too, after the fact).
  if (can.confirm_reference_pose) referenceConfirmedPose(*robot);
  requireReferenced(*robot);
  if (robot->activate() != session::BackendStatus::Ok)
    throw SessionBackendError(QT_TRANSLATE_NOOP("ulel::session", "the drives did not switch on: %1"),
                              {QString::fromUtf8(robot->lastError())});
  can_robot_ = robot;
  // The trajectory starts where the arm is: the pose the encoders measure now (incremental encoders:
  // referenced at start-up against the device configuration's offsets).
  try {
    session::JointState measured;
    if (robot->read(measured) != session::BackendStatus::Ok || !measured.healthy())
      throw SessionBackendError(
          QT_TRANSLATE_NOOP("ulel::session", "the robot gave no healthy sample after switching on: %1"),
          {QString::fromUtf8(robot->lastError())});
    planFromPose(setup_, patient_, device, measured.q_rad);
    makeEngine(ec);
    // One more cycle with the brakes on and zero torque, so that prepare() reads a sample of its own.
    if (robot->write(session::JointCommand{}) != session::BackendStatus::Ok)
      throw SessionBackendError(QT_TRANSLATE_NOOP("ulel::session", "the CAN transport failed: %1"),
                                {QString::fromUtf8(robot->lastError())});
    engine_->prepare();
  } catch (const SessionRequestError&) {
    (void)robot->deactivate();
    throw;
  } catch (const SessionBackendError&) {
    (void)robot->deactivate();
    throw;
  } catch (const std::exception& e) {
    (void)robot->deactivate();
    throw SessionBackendError(e.what());
  }
  // Switched on, the drives time the master from now on: keep the bus alive until start() (header).
  keep_alive_ = std::make_unique<BackendKeepAlive>(*robot);
  return lock;
}

SessionService::~SessionService() {
  const std::lock_guard<std::mutex> lock(finish_mutex_);
  if (end_stored_) return;
  try {
    // A session nobody finished: a Ready one ends Stopped without motion, a running one is
    // emergency-stopped (the front end is gone); either way its end is stored.
    if (!launched_.load(std::memory_order_acquire)) {
      (void)command(session::SessionCommand::Stop);
    } else if (!ended()) {
      (void)command(session::SessionCommand::EmergencyStop);
    }
    (void)endSession();
  } catch (...) {
    // Nothing to tell anyone here: the row stays 'running' and the next open marks it interrupted.
  }
}

void SessionService::launch(bool auto_start) {
  if (keep_alive_) keep_alive_->stop();  // joined: the engine's worker takes the bus over from here
  recorder_->start();
  try {
    engine_->start(auto_start);
  } catch (...) {
    recorder_->stop();
    throw;
  }
  launched_.store(true, std::memory_order_release);
}

bool SessionService::ended() const noexcept { return launched_.load(std::memory_order_acquire) && !engine_->running(); }

session::CommandRefusal SessionService::command(session::SessionCommand c) {
  using session::CommandRefusal;
  using session::SessionCommand;
  const std::lock_guard<std::mutex> lock(command_mutex_);
  if (!launched_.load(std::memory_order_acquire)) {
    switch (c) {
      case SessionCommand::Start:
        launch(true);
        return CommandRefusal::None;
      case SessionCommand::Stop:
      case SessionCommand::EmergencyStop: {
        // Queued before the first cycle: the engine ends the session at once (brakes on).
        const CommandRefusal r = engine_->request(c);
        if (r == CommandRefusal::None) launch(false);
        return r;
      }
      case SessionCommand::Pause:
      case SessionCommand::Resume:
        return CommandRefusal::NotStarted;
    }
  }
  if (ended()) return CommandRefusal::SessionEnded;
  // Started means launched, even before the worker has handled the Start (phase still Idle).
  if (c == SessionCommand::Start) return CommandRefusal::AlreadyStarted;
  return engine_->request(c);  // the rule table (command_rules.hpp) against the phase, then the mailbox
}

session::CommandRefusal SessionService::start() { return command(session::SessionCommand::Start); }
session::CommandRefusal SessionService::pause() { return command(session::SessionCommand::Pause); }
session::CommandRefusal SessionService::resume() { return command(session::SessionCommand::Resume); }
session::CommandRefusal SessionService::stop() { return command(session::SessionCommand::Stop); }
session::CommandRefusal SessionService::emergencyStop() { return command(session::SessionCommand::EmergencyStop); }

session::Phase SessionService::phase() const noexcept { return engine_->phase(); }

ServiceState SessionService::state() const noexcept {
  if (finished_.load(std::memory_order_acquire)) return ServiceState::Finished;
  if (!launched_.load(std::memory_order_acquire)) return ServiceState::Ready;
  return engine_->running() ? ServiceState::Running : ServiceState::Ended;
}

std::size_t SessionService::drainTelemetry(std::vector<session::TelemetrySample>& out) {
  return display_->drainTelemetry(out);
}

std::size_t SessionService::drainEvents(std::vector<session::SessionEvent>& out) { return display_->drainEvents(out); }

std::uint64_t SessionService::displayStride() const noexcept { return display_->cycleStride(); }
std::uint64_t SessionService::droppedDisplaySamples() const noexcept { return display_->droppedSamples(); }
std::uint64_t SessionService::droppedDisplayEvents() const noexcept { return display_->droppedEvents(); }

bool SessionService::waitUntilEnded(std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!ended()) {
    if (!launched_.load(std::memory_order_acquire) || std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

session::SessionSummary SessionService::endSession() {
  const session::SessionSummary summary = engine_->join();  // the worker ends; the backend deactivates
  backend_stopped_.store(true, std::memory_order_release);
  end_stored_ = true;
  try {
    recorder_->finish(summary);  // the recorder's thread stops; everything left is stored, then the end
  } catch (...) {
    end_error_ = std::current_exception();
    throw;
  }
  return summary;
}

SessionOutcome SessionService::finish() {
  const std::lock_guard<std::mutex> lock(finish_mutex_);
  if (outcome_) return *outcome_;
  if (end_error_) std::rethrow_exception(end_error_);
  if (!launched_.load(std::memory_order_acquire)) (void)command(session::SessionCommand::Stop);
  SessionOutcome o;
  o.session_id = session_id_;
  o.summary = endSession();
  database::SessionRepository sessions(db_);
  o.record = sessions.get(session_id_);
  o.events = sessions.events(session_id_);
  outcome_ = std::move(o);
  finished_.store(true, std::memory_order_release);
  return *outcome_;
}

void SessionService::storePassiveFits(const identify::PassiveResistanceAccumulator& acc) {
  // Runs in Recorder::finish() (the finishing thread), on the recorder's connection.
  database::SessionRepository sessions(recording_->recorderConnection());
  for (int j = 0; j < kJoints; ++j) {
    if (!setup_.prescription.joints[static_cast<size_t>(j)]) continue;  // not exercised
    const auto fit = acc.fit(j);
    if (const char* reason = identify::passiveFitRejection(fit)) {
      sessions.setPassiveFitWithheld(session_id_, j, reason);
    } else {
      sessions.setPassiveProperties(session_id_, j, fit.stiffness_Nmprad, fit.viscosity_Nmsprad);
    }
  }
}

}  // namespace ulel::app
