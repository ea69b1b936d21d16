// `ulel demo`: the README's main job. On the database (default: the per-user file) it
// creates a demo patient and a short elbow protocol if they are missing, runs one
// real-time-paced session on the simulated robot, and prints the patient's report.
// It goes through the same commands and the same SessionService a therapist uses.
//
// Accounts: on a database without login accounts (a fresh one) the demo acts as its
// own account 'demo', a system account (role therapist) that can never log in, so the
// first-admin setup stays possible; its session and audit rows name 'demo'. Once the
// database has accounts the demo is a clinical action like any other: it needs
// --user (therapist or admin) and acts as that account.
#include <QCommandLineParser>

#include "access/access_control.hpp"
#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/database_option.hpp"
#include "cli/login_option.hpp"
#include "cli/session_run.hpp"
#include "ulel/session/backend_kind.hpp"

namespace ulel::app {

int runDemoCommand(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(
      Cli::tr("Demo: create the patient DEMO-1 and the protocol demo-elbow if missing, run one simulated session\n"
              "(real-time paced unless --lockstep) and print the progress report."));
  p.addHelpOption();
  addDatabaseOption(p);
  p.addOption({"lockstep", Cli::tr("Run the session as fast as possible instead of in real time.")});
  addLoginOptions(p);
  parseArguments(p, QStringList{"ulel demo"} + args);
  QStringList db;
  if (p.isSet("db")) db = {QStringLiteral("--db"), p.value("db")};

  bool have_patient = false, have_protocol = false;
  {
    auto services = openServices(p, DatabaseAccess::Write);
    AccountService& accounts = services->accounts();
    if (!accounts.loginRequired()) {
      if (p.isSet("user"))
        throw UsageError(QT_TRANSLATE_NOOP(
            "ulel::cli", "this database has no accounts yet: the demo runs as 'demo' without --user"));
      setProcessActor(accounts.systemActor("demo", "Demo therapist (system account, no login)"));
    }
    // The log-in (once for every command below); each service checks its own permission.
    const Actor actor = authenticate(p, *services);
    try {
      (void)services->patients().byIdentifier(actor, QStringLiteral("DEMO-1"));
      have_patient = true;
    } catch (const NotFoundError&) {
    }
    try {
      (void)services->protocols().get(actor, "demo-elbow");
      have_protocol = true;
    } catch (const NotFoundError&) {
    }
  }
  if (!have_patient)
    runPatientCommand(QStringList{"add", "--id", "DEMO-1", "--name", "Demo Patient", "--height", "1.71", "--mass", "74",
                                  "--side", "right", "--range-elbow", "20,105", "--notes",
                                  "Simulated patient (thesis subject A anthropometry)."} +
                      db);
  if (!have_protocol)
    runProtocolCommand(QStringList{"add", "--id", "demo-elbow", "--name", "Demo: elbow flexion/extension 30°–80°",
                                   "--joint", "elbow:30:80:8", "--repetitions", "3", "--progressive", "0.5",
                                   "--controller", "aitsmc", "--observer", "sm-momentum"} +
                       db);
  SessionRequest request;  // the simulated arm from the patient's height and mass, default device
  request.patient_identifier = "DEMO-1";
  request.protocol_id = "demo-elbow";
  request.clock = p.isSet("lockstep") ? session::ClockMode::Lockstep : session::ClockMode::WallClock;
  int status = 0;
  {
    auto handle = openDatabase(p, DatabaseAccess::Write);
    requireSoundDatabase(*handle);
    status = runSessionAndReport(*handle, authenticate(p, *handle), request, /*json=*/false);
  }
  printOut(QStringLiteral("\n"));
  runReportCommand(QStringList{"--patient", "DEMO-1"} + db);
  return status;
}

}  // namespace ulel::app
