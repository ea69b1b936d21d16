// `ulel session run`: one therapy session on the simulated robot, recorded in SQLite.
#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <atomic>
#include <chrono>
#include <csignal>
#include <memory>
#include <stdexcept>
#include <thread>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/database_option.hpp"
#include "cli/login_option.hpp"
#include "cli/patient_identifier.hpp"
#include "session/passive_resistance_tap.hpp"
#include "session/session_recording.hpp"
#include "session/session_setup.hpp"
#include "text/joint_text.hpp"
#include "ulel/angles.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/database/sessions.hpp"
#include "ulel/hardware/device_config_file.hpp"
#include "ulel/protocols/protocol_file.hpp"
#include "ulel/session/backend_kind.hpp"
#include "ulel/session/recorder.hpp"
#include "ulel/session/session_engine.hpp"

namespace ulel::app {
namespace {

std::atomic<bool> g_stop_requested{false};  // set by SIGINT/SIGTERM during a session
extern "C" void onStopSignal(int) { g_stop_requested.store(true); }

/// SIGINT and SIGTERM request a controlled stop while it lives (both clock modes).
class StopSignals {
 public:
  StopSignals() {
    g_stop_requested.store(false);
    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
  }
  ~StopSignals() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};

QString report(std::int64_t id, const session::SessionSummary& s, const database::SessionRecord& rec) {
  QString t = QStringLiteral("session %1: %2 after %3 s (%4 samples produced, %5 stored)\n")
                  .arg(id)
                  .arg(QString::fromLatin1(session::toString(s.status)))
                  .arg(s.duration_s, 0, 'f', 1)
                  .arg(s.samples)
                  .arg(rec.samples_stored);
  t += QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
           .arg(QStringLiteral("joint"), -9)
           .arg(QStringLiteral("RTE %"), 8)
           .arg(QStringLiteral("MCV N·m"), 9)
           .arg(QStringLiteral("τh RMS N·m"), 11)
           .arg(QStringLiteral("τh peak N·m"), 12)
           .arg(QStringLiteral("k N·m/rad"), 10)
           .arg(QStringLiteral("b N·m·s/rad"), 12);
  for (int j = 0; j < kJoints; ++j) {
    const auto& r = rec.joints[static_cast<size_t>(j)];
    auto num = [](const std::optional<double>& v, int w, int prec) {
      return v ? QStringLiteral("%1").arg(*v, w, 'f', prec) : QStringLiteral("%1").arg(QStringLiteral("—"), w);
    };
    t += QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
             .arg(jointKey(j), -9)
             .arg(num(r.rte_percent, 8, 3), num(r.mcv_Nm, 9, 2), num(r.tau_h_rms_Nm, 11, 3),
                  num(r.tau_h_peak_Nm, 12, 3), num(r.stiffness_Nm_per_rad, 10, 3), num(r.viscosity_Nms_per_rad, 12, 4));
  }
  for (int j = 0; j < kJoints; ++j) {
    const auto& note = rec.joints[static_cast<size_t>(j)].passive_fit_note;
    if (note)
      t += QStringLiteral("%1 passive resistance withheld: %2\n").arg(jointKey(j), QString::fromStdString(*note));
  }
  const auto& tm = s.timing;
  t += QStringLiteral(
           "timing: %1 cycles, %2 overruns, wake-up latency p50/p99/p99.9/max %3/%4/%5/%6 µs, compute p50/max %7/%8 "
           "µs%9\n")
           .arg(tm.cycles)
           .arg(tm.overruns)
           .arg(tm.latency_p50_us, 0, 'f', 0)
           .arg(tm.latency_p99_us, 0, 'f', 0)
           .arg(tm.latency_p999_us, 0, 'f', 0)
           .arg(tm.latency_max_us, 0, 'f', 0)
           .arg(tm.compute_p50_us, 0, 'f', 1)
           .arg(tm.compute_max_us, 0, 'f', 1)
           .arg(tm.dropped_samples ? QStringLiteral(", %1 telemetry samples dropped").arg(tm.dropped_samples)
                                   : QString());
  return t;
}

int run(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(
      "Run one therapy session for a patient with a stored protocol on the simulated robot, and record it.\n"
      "Lockstep by default (as fast as the CPU allows, deterministic); --realtime paces it at 1 kHz wall clock.");
  p.addHelpOption();
  addDatabaseOption(p);
  p.addOption({"patient", "Patient identifier.", "ID"});
  p.addOption({"protocol", "Protocol identifier.", "ID"});
  const std::string sim(session::toString(session::BackendKind::Sim));  // the one backend `session run` drives
  p.addOption({"backend", QStringLiteral("Robot backend: %1.").arg(QString::fromStdString(sim)), "NAME",
               QString::fromStdString(sim)});
  p.addOption({"subject", "Simulated arm: none, A, B or H,M (default: the patient's height and mass).", "S"});
  p.addOption({"spasticity", "Spastic stretch-reflex gain of the simulated arm, N·m·s/rad (above 0.3 rad/s).", "GAIN"});
  p.addOption({"start-pose", "Where the simulated arm starts, degrees (default: the protocol's rest pose).", "A,B,C"});
  p.addOption({"realtime", "Wall-clock 1 kHz (SCHED_FIFO and mlockall where permitted)."});
  p.addOption({"lossless", "Store every 1 kHz sample (default: every 10th, 100 Hz)."});
  p.addOption(
      {"float64", "Store samples as float64, bit-exact (default float32: ~1e-7 relative, finer than the encoders)."});
  p.addOption({"seed", "Seed of the simulated plant.", "N", "1"});
  p.addOption({"spasm",
               "Simulate a spasm (repeatable, up to 8): AT_S:JOINT:TORQUE_NM[:DURATION_S], JOINT shoulder, elbow or "
               "wrist, duration 1 s by default; the torque opposes the joint's motion at onset.",
               "SPEC"});
  p.addOption({"config", "Device configuration file (JSON).", "FILE"});
  p.addOption({"json", "Print the session's results as JSON."});
  addLoginOptions(p);
  parseArguments(p, QStringList{"ulel session run"} + args);
  if (!p.isSet("patient") || !p.isSet("protocol")) throw UsageError("--patient and --protocol are required");
  if (p.value("backend").toStdString() != sim)
    throw UsageError("unknown backend '" + p.value("backend").toStdString() + "' (valid: " + sim + ")");

  SessionOptions opt;
  if (p.isSet("config")) {
    try {
      opt.device = hardware::loadDeviceConfig(p.value("config").toStdString());
    } catch (const hardware::DeviceConfigError& e) {
      throw UsageError(e);
    }
  }
  if (p.isSet("subject")) opt.subject = p.value("subject").toStdString();
  if (p.isSet("spasticity")) opt.spasticity_gain_Nmsprad = parseDouble(p.value("spasticity"), "spasticity");
  if (p.isSet("start-pose")) opt.start_pose_rad = parseVec3(p.value("start-pose"), "start-pose") * kRadPerDeg;
  for (const QString& spec : p.values("spasm")) {
    try {
      opt.spasms.add(sim::parseSpasm(spec.toStdString()));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--spasm: ") + e.what());
    }
  }
  const long long seed = parseInteger(p.value("seed"), "seed");
  if (seed < 0) throw UsageError("--seed must not be negative");
  opt.seed = static_cast<std::uint64_t>(seed);

  auto db = openDatabase(p, DatabaseAccess::Write);
  requireSoundDatabase(*db);
  const Actor actor = authorize(p, *db, Permission::RunSessions);
  if (p.isSet("config")) AccessControl(*db).require(actor, Permission::ManageDeviceConfig);
  database::Patient patient;
  protocols::Prescription prescription;
  try {
    patient = patientRepository(*db).getByIdentifier(normalizePatientIdentifier(p.value("patient")));
    prescription =
        protocols::parseProtocol(database::ProtocolStore(*db).get(p.value("protocol").toStdString()).document_json);
  } catch (const database::NotFoundError& e) {
    throw UsageError(e);
  }
  SessionSetup setup = buildSimulatedSession(patient, prescription, opt);

  session::EngineConfig ec;
  ec.clock = p.isSet("realtime") ? session::ClockMode::WallClock : session::ClockMode::Lockstep;
  ec.max_session_s = opt.device.max_session_s;
  std::unique_ptr<session::SessionEngine> engine_owner;
  try {
    engine_owner = std::make_unique<session::SessionEngine>(*setup.robot, *setup.controller, setup.observer.get(),
                                                            setup.plan, setup.safety, ec);
  } catch (const std::invalid_argument& e) {  // a plan the supervisor would not follow: nothing was stored
    throw UsageError(std::string("the session cannot be planned: ") + e.what());
  }
  session::SessionEngine& engine = *engine_owner;

  // Only now, with everything valid, is the session stored.
  database::SessionRepository sessions(*db);
  database::NewSession ns;
  ns.patient_id = patient.id;
  ns.therapist_id = actor.therapistId();
  ns.protocol_id = prescription.id;
  ns.backend = sim;
  ns.device_config_json = hardware::serializeDeviceConfig(opt.device);
  ns.controller = prescription.controller;
  ns.observer = setup.observer_name;
  if (p.isSet("lossless")) ns.stored_rate_hz = 1000.0;
  if (p.isSet("float64")) ns.encoding = database::SampleEncoding::Float64;
  // From the moment the session's row exists, Ctrl-C and SIGTERM stop it under control.
  const StopSignals signals;
  // The robot is this station's; the row is owned by this process; the recorder has its own connection.
  SessionRecording recording(*db, ns, sim, "patient " + patient.data.identifier + ", protocol " + prescription.id);
  const std::int64_t session_id = recording.id();
  PassiveResistanceTap tap(recording.sink(), opt.device.geometry, setup.expected_arm_chi, setup.fit_reference_rad,
                           [&](const identify::PassiveResistanceAccumulator& acc) {
                             database::SessionRepository recorder_sessions(recording.recorderConnection());
                             for (int j = 0; j < kJoints; ++j) {
                               if (!prescription.joints[static_cast<size_t>(j)]) continue;  // not exercised
                               const auto fit = acc.fit(j);
                               if (const char* reason = identify::passiveFitRejection(fit)) {
                                 recorder_sessions.setPassiveFitWithheld(session_id, j, reason);
                               } else {
                                 recorder_sessions.setPassiveProperties(session_id, j, fit.stiffness_Nmprad,
                                                                        fit.viscosity_Nmsprad);
                               }
                             }
                           });
  session::Recorder recorder(engine, tap);

  session::SessionSummary summary;
  {
    if (ec.clock == session::ClockMode::WallClock) {
      recorder.start();
      engine.start();
      bool stop_posted = false;
      while (engine.running()) {
        if (g_stop_requested.load() && !stop_posted) stop_posted = engine.post(session::SessionCommand::Stop);
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      summary = engine.join();
    } else {
      summary = engine.runLockstep(&recorder, &g_stop_requested);
    }
  }
  recorder.finish(summary);

  const database::SessionRecord rec = sessions.get(session_id);
  if (setup.observer_defaulted)
    printErr(QStringLiteral("note: the protocol names no observer; the device default '%1' estimates τh\n")
                 .arg(QString::fromStdString(setup.observer_name)));
  QJsonArray spasm_events;
  for (const auto& e : sessions.events(session_id)) {
    if (e.kind != session::EventKind::SafetyTrip) continue;
    const bool spasm = e.message.rfind("spasm", 0) == 0 || e.message.rfind("torque-saturation", 0) == 0;
    if (!spasm) continue;
    QJsonObject o;
    o["t_s"] = e.t_s;
    o["joint"] = e.joint >= 0 && e.joint < kJoints ? QJsonValue(jointKey(e.joint)) : QJsonValue();
    o["value"] = e.value;
    o["limit"] = e.limit;
    o["message"] = QString::fromStdString(e.message);
    spasm_events.append(o);
    if (summary.status == session::SessionStatus::Completed)
      printErr(QStringLiteral("  t = %1 s: %2 (residual %3 N·m, threshold %4 N·m)\n")
                   .arg(e.t_s, 0, 'f', 3)
                   .arg(QString::fromStdString(e.message))
                   .arg(e.value, 0, 'f', 2)
                   .arg(e.limit, 0, 'f', 2));
  }
  if (summary.status != session::SessionStatus::Completed) {
    for (const auto& e : sessions.events(session_id))
      if (e.kind == session::EventKind::SafetyTrip || e.kind == session::EventKind::Transition)
        printErr(QStringLiteral("  t = %1 s: %2\n").arg(e.t_s, 0, 'f', 3).arg(QString::fromStdString(e.message)));
  }
  if (p.isSet("json")) {
    QJsonObject o;
    o["id"] = static_cast<double>(session_id);
    o["status"] = QString::fromLatin1(session::toString(summary.status));
    o["duration_s"] = summary.duration_s;
    o["rte_percent"] = toJson(summary.rte_percent);
    o["mcv_Nm"] = toJson(summary.mcv_Nm);
    o["tau_h_rms_Nm"] = toJson(summary.tau_h_rms_Nm);
    o["tau_h_peak_Nm"] = toJson(summary.tau_h_peak_Nm);
    o["samples"] = static_cast<double>(rec.samples_stored);
    o["overruns"] = static_cast<double>(summary.timing.overruns);
    o["observer"] = QString::fromStdString(setup.observer_name);
    o["spasm_trips"] = spasm_events;
    QJsonArray k, b, notes;
    auto optional = [](const std::optional<double>& v) { return v ? QJsonValue(*v) : QJsonValue(); };
    for (const auto& jr : rec.joints) {
      k.append(optional(jr.stiffness_Nm_per_rad));
      b.append(optional(jr.viscosity_Nms_per_rad));
      notes.append(jr.passive_fit_note ? QJsonValue(QString::fromStdString(*jr.passive_fit_note)) : QJsonValue());
    }
    o["stiffness_Nm_per_rad"] = k;
    o["viscosity_Nms_per_rad"] = b;
    o["passive_fit_note"] = notes;
    printOut(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented)));
  } else {
    printOut(report(session_id, summary, rec));
  }
  return summary.status == session::SessionStatus::Completed ? 0 : 3;
}
}  // namespace

int runSessionCommand(const QStringList& args) {
  return dispatchVerb(args, QStringLiteral("usage: ulel session run [options] (see 'ulel session run --help')"),
                      "session", {{"run", run}});
}

}  // namespace ulel::app
