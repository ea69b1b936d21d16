// `ulel session run`: one therapy session on the simulated robot, recorded in SQLite.
// Parses the options into a SessionRequest; the SessionService (session/session_service.hpp)
// validates, runs and records it (cli/session_run.hpp).
#include <QCommandLineParser>
#include <stdexcept>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/database_option.hpp"
#include "cli/login_option.hpp"
#include "cli/session_run.hpp"
#include "ulel/angles.hpp"
#include "ulel/hardware/device_config_file.hpp"
#include "ulel/session/backend_kind.hpp"

namespace ulel::app {
namespace {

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

  SessionRequest request;
  request.patient_identifier = p.value("patient").toStdString();
  request.protocol_id = p.value("protocol").toStdString();
  request.clock = p.isSet("realtime") ? session::ClockMode::WallClock : session::ClockMode::Lockstep;
  request.recording.lossless = p.isSet("lossless");
  request.recording.float64 = p.isSet("float64");
  if (p.isSet("config")) {
    try {
      request.device = hardware::loadDeviceConfig(p.value("config").toStdString());
    } catch (const hardware::DeviceConfigError& e) {
      throw UsageError(e);
    }
  }
  SimulatedArmBackend arm;
  if (p.isSet("subject")) arm.subject = p.value("subject").toStdString();
  if (p.isSet("spasticity")) arm.spasticity_gain_Nmsprad = parseDouble(p.value("spasticity"), "spasticity");
  if (p.isSet("start-pose")) arm.start_pose_rad = parseVec3(p.value("start-pose"), "start-pose") * kRadPerDeg;
  for (const QString& spec : p.values("spasm")) {
    try {
      arm.spasms.add(sim::parseSpasm(spec.toStdString()));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--spasm: ") + e.what());
    }
  }
  const long long seed = parseInteger(p.value("seed"), "seed");
  if (seed < 0) throw UsageError("--seed must not be negative");
  arm.seed = static_cast<std::uint64_t>(seed);
  request.backend = arm;

  auto db = openDatabase(p, DatabaseAccess::Write);
  requireSoundDatabase(*db);
  // The service checks the actor's permissions (RunSessions; ManageDeviceConfig with --config).
  const Actor actor = authenticate(p, *db);
  return runSessionAndReport(*db, actor, request, p.isSet("json"));
}
}  // namespace

int runSessionCommand(const QStringList& args) {
  return dispatchVerb(args, QStringLiteral("usage: ulel session run [options] (see 'ulel session run --help')"),
                      "session", {{"run", run}});
}

}  // namespace ulel::app
