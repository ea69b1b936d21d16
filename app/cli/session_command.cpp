// `ulel session run`: one therapy session on the simulated robot, recorded in SQLite.
// Parses the options into a SessionRequest; the SessionService (session/session_service.hpp)
// validates, runs and records it (cli/session_run.hpp).
// `ulel session note`: the therapist's note on an ended session (session/session_notes.hpp).
#include <QCommandLineParser>
#include <stdexcept>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/database_option.hpp"
#include "cli/login_option.hpp"
#include "cli/session_can_options.hpp"
#include "cli/session_field_flags.hpp"
#include "cli/session_run.hpp"
#include "session/session_notes.hpp"
#include "storage/station_database.hpp"
#include "ulel/angles.hpp"
#include "ulel/hardware/device_config_file.hpp"
#include "ulel/session/backend_kind.hpp"

namespace ulel::app {
namespace {

int run(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(Cli::tr(
      "Run one therapy session for a patient with a stored protocol on the simulated robot (or the real one:\n"
      "--backend canopen), and record it.\n"
      "Lockstep by default (as fast as the CPU allows, deterministic); --realtime paces it at 1 kHz wall clock."));
  p.addHelpOption();
  addDatabaseOption(p);
  p.addOption({"patient", Cli::tr("Patient identifier."), "ID"});
  p.addOption({"protocol", Cli::tr("Protocol identifier."), "ID"});
  const std::string sim(session::toString(session::BackendKind::Sim));
  const std::string can(session::toString(session::BackendKind::Canopen));  // session_can_options.hpp
  p.addOption({"backend",
               Cli::tr("Robot backend: %1 (simulated robot) or %2 (the real robot over CAN).")
                   .arg(QString::fromStdString(sim), QString::fromStdString(can)),
               "NAME", QString::fromStdString(sim)});
  addCanBackendOptions(p);
  p.addOption({"subject", Cli::tr("Simulated arm: none, A, B or H,M (default: the patient's height and mass)."), "S"});
  p.addOption({"spasticity", Cli::tr("Spastic stretch-reflex gain of the simulated arm, N·m·s/rad (above 0.3 rad/s)."),
               "GAIN"});
  p.addOption(
      {"start-pose", Cli::tr("Where the simulated arm starts, degrees (default: the protocol's rest pose)."), "A,B,C"});
  p.addOption({"realtime", Cli::tr("Wall-clock 1 kHz (SCHED_FIFO and mlockall where permitted).")});
  p.addOption({"lossless", Cli::tr("Store every 1 kHz sample (default: every 10th, 100 Hz).")});
  p.addOption(
      {"float64",
       Cli::tr("Store samples as float64, bit-exact (default float32: ~1e-7 relative, finer than the encoders).")});
  p.addOption({"seed", Cli::tr("Seed of the simulated plant."), "N", "1"});
  p.addOption(
      {"spasm",
       Cli::tr("Simulate a spasm (repeatable, up to 8): AT_S:JOINT:TORQUE_NM[:DURATION_S], JOINT shoulder, elbow or "
               "wrist, duration 1 s by default; the torque opposes the joint's motion at onset."),
       "SPEC"});
  p.addOption({"config", Cli::tr("Device configuration file (JSON)."), "FILE"});
  p.addOption({"json", Cli::tr("Print the session's results as JSON.")});
  addLoginOptions(p);
  parseArguments(p, QStringList{"ulel session run"} + args);
  if (!p.isSet("patient") || !p.isSet("protocol"))
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--patient and --protocol are required"));
  const std::string backend = p.value("backend").toStdString();
  if (!session::parseBackend(backend))
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "unknown backend '%1' (valid: %2)"),
                     {p.value("backend"), QString::fromStdString(session::backendNameList())});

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
      throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--spasm: %1"), {QString::fromUtf8(e.what())});
    }
  }
  const long long seed = parseInteger(p.value("seed"), "seed");
  if (seed < 0) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--seed must not be negative"));
  arm.seed = static_cast<std::uint64_t>(seed);
  request.backend = arm;
  const bool on_can = backend == can;
  try {  // the service names the field of the request; the command line names its option
    if (on_can) applyCanBackendOptions(p, request);
    auto db = openDatabase(p, DatabaseAccess::Write);
    requireSoundDatabase(*db);
    // The service checks the actor's permissions (RunSessions; ManageDeviceConfig with --config).
    const Actor actor = authenticate(p, *db);
    return runSessionAndReport(*db, actor, request, p.isSet("json"));
  } catch (const SessionRequestError& e) {
    throw sessionUsageError(e, on_can);
  }
}

int note(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(
      Cli::tr("Write the therapist's note on an ended session; the progress report prints it with the session.\n"
              "Writing again replaces the note shown; every version is kept (and audited)."));
  p.addHelpOption();
  addDatabaseOption(p);
  p.addOption({"session", Cli::tr("Session id (as 'ulel report' lists it)."), "ID"});
  p.addOption({"text", Cli::tr("The note (up to 4000 characters; \\n for a line break)."), "TEXT"});
  addLoginOptions(p);
  parseArguments(p, QStringList{"ulel session note"} + args);
  if (!p.isSet("session") || !p.isSet("text"))
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--session and --text are required"));
  const long long id = parseInteger(p.value("session"), "session");
  QString text = p.value("text");
  text.replace(QStringLiteral("\\n"), QStringLiteral("\n"));
  auto db = openDatabase(p, DatabaseAccess::Write);
  requireSoundDatabase(*db);
  const Actor actor = authenticate(p, *db);
  AccessControl access(*db);
  std::int64_t note_id = 0;
  try {
    note_id = writeSessionNote(access, *db, actor, id, text.toStdString());
  } catch (const ValidationError& e) {
    throw UsageError(e);
  } catch (const NotFoundError& e) {
    throw UsageError(e);
  }
  printOut(Cli::tr("session %1: note %2 written\n").arg(id).arg(note_id));
  return 0;
}

}  // namespace

int runSessionCommand(const QStringList& args) {
  return dispatchVerb(
      args, QT_TRANSLATE_NOOP("ulel::cli", "usage: ulel session run|note [options] (see 'ulel session run --help')"),
      "session", {{"run", run}, {"note", note}});
}

}  // namespace ulel::app
