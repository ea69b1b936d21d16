// `ulel model`: evaluates the closed-form dynamics at one state and prints JSON.
#include <QCommandLineParser>
#include <QJsonDocument>
#include <QJsonObject>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "ulel/hardware/device_config_file.hpp"
#include "ulel/model/dynamics.hpp"

namespace ulel::app {

int runModelCommand(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(
      Cli::tr("Evaluate the ULEL dynamic model tau = M(q) ddq + C(q,dq) dq + G(q) + D(dq) at one state.\n"
              "Prints JSON with tau, M, C, G (SI units) and the reflected motor inertia Ia, which is\n"
              "reported separately and not included in M or tau. Angles in rad."));
  p.addHelpOption();
  p.addOption({"q", Cli::tr("Joint positions, rad: shoulder,elbow,wrist."), "a,b,c", "0,0,0"});
  p.addOption({"dq", Cli::tr("Joint velocities, rad/s."), "a,b,c", "0,0,0"});
  p.addOption({"ddq", Cli::tr("Joint accelerations, rad/s^2."), "a,b,c", "0,0,0"});
  p.addOption({"config", Cli::tr("Device configuration file (JSON); default: built-in chi_nom and geometry."), "FILE"});
  parseArguments(p, QStringList{"ulel model"} + args);

  const Vec3 q = parseVec3(p.value("q"), "q");
  const Vec3 dq = parseVec3(p.value("dq"), "dq");
  const Vec3 ddq = parseVec3(p.value("ddq"), "ddq");
  model::DeviceConfig config = model::defaultDeviceConfig();
  if (p.isSet("config")) {
    try {
      config = hardware::loadDeviceConfig(p.value("config").toStdString());
    } catch (const hardware::DeviceConfigError& e) {
      throw UsageError(e);
    }
  }
  const auto& geo = config.geometry;
  QJsonObject out;
  out["tau"] = toJson(model::inverseDynamics(geo, config.chi, q, dq, ddq));
  out["M"] = toJson(model::inertiaMatrix(geo, config.chi, q));
  out["C"] = toJson(model::coriolisMatrix(geo, config.chi, q, dq));
  out["G"] = toJson(model::gravityVector(geo, config.chi, q));
  out["D"] = toJson(model::frictionVector(config.chi, dq));
  out["Ia"] = toJson(config.reflectedInertia());
  printOut(QString::fromUtf8(QJsonDocument(out).toJson(QJsonDocument::Indented)));
  return 0;
}

}  // namespace ulel::app
