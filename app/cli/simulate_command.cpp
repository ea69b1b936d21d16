// `ulel simulate`: closed-loop lockstep simulation on the simulated plant.
#include <QCommandLineParser>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <memory>
#include <numbers>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "session/controller_factory.hpp"
#include "session/session_request_error.hpp"
#include "text/joint_text.hpp"
#include "ulel/angles.hpp"
#include "ulel/control/controller_kind.hpp"
#include "ulel/hardware/device_config_file.hpp"
#include "ulel/observe/observer_kind.hpp"
#include "ulel/sim/closed_loop.hpp"
#include "ulel/sim/plant.hpp"
#include "ulel/trajectory/thesis_trajectories.hpp"

namespace ulel::app {
namespace {

QString formatTable(const sim::ClosedLoopResult& r, const QString& header, bool with_observer) {
  QString t = header + QStringLiteral("\n\n%1 %2 %3 %4 %5\n")
                           .arg(QStringLiteral("joint"), -10)
                           .arg(Cli::tr("RTE (%)"), 10)
                           .arg(Cli::tr("MCV (N·m)"), 11)
                           .arg(Cli::tr("max |e| (°)"), 12)
                           .arg(Cli::tr("RMS e (°)"), 10);
  for (int i = 0; i < kJoints; ++i) {
    t += QStringLiteral("%1 %2 %3 %4 %5\n")
             .arg(jointKey(i), -10)
             .arg(r.tracking.rte_percent[i], 10, 'f', 3)
             .arg(r.tracking.mcv_Nm[i], 11, 'f', 2)
             .arg(r.tracking.max_abs_error_rad[i] * kDegPerRad, 12, 'f', 3)
             .arg(r.tracking.rms_error_rad[i] * kDegPerRad, 10, 'f', 3);
  }
  if (with_observer) {
    t += Cli::tr("\ninteraction-torque estimate vs the plant's true tau_h (N·m): RMS error / peak error\n");
    for (int i = 0; i < kJoints; ++i)
      t += QStringLiteral("%1 %2 / %3\n")
               .arg(jointKey(i), -10)
               .arg(r.tau_h_rms_error_Nm[i], 8, 'f', 4)
               .arg(r.tau_h_peak_error_Nm[i], 8, 'f', 4);
  }
  return t;
}
}  // namespace

int runSimulateCommand(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(
      Cli::tr("Run the simulated exoskeleton-plus-arm plant closed-loop in lockstep (1 ms control period,\n"
              "deterministic) and print per-joint tracking figures: RTE and MCV as thesis Table 4.1 defines\n"
              "them, over the metrics window."));
  p.addHelpOption();
  p.addOption({"duration", Cli::tr("Simulated duration, s."), "S", "60"});
  p.addOption(
      {"trajectory", Cli::tr("Reference: thesis-4.29 (eq. 4.29, from q(0) = [0, 90°, 0])."), "NAME", "thesis-4.29"});
  QString controllers;
  for (const auto& c : control::kControllers)
    controllers +=
        QStringLiteral("\n  %1: %2").arg(QString::fromLatin1(c.name.data()), QString::fromLatin1(c.description.data()));
  p.addOption({"controller", Cli::tr("Controller:%1").arg(controllers), "NAME",
               QString::fromLatin1(control::toString(control::ControllerKind::Pd).data())});
  p.addOption(
      {"subject", Cli::tr("Simulated arm: none, A (1.71 m, 74 kg), B (1.69 m, 70 kg) or H,M (m, kg)."), "S", "none"});
  p.addOption({"seed", Cli::tr("Random seed of the plant (noise, parameter perturbation)."), "N", "1"});
  p.addOption(
      {"snr-db", Cli::tr("Additive white noise on the measured positions at this SNR, dB (default: none)."), "DB"});
  p.addOption(
      {"perturbation", Cli::tr("Relative 1-sigma perturbation of the plant's true parameters."), "FRACTION", "0"});
  p.addOption({"metrics-from", Cli::tr("Start of the metrics window, s."), "T0", "10"});
  p.addOption({"metrics-to", Cli::tr("End of the metrics window, s (default: the end)."), "T1"});
  QString observers;
  for (const auto& o : observe::kObservers)
    observers +=
        QStringLiteral("\n  %1: %2").arg(QString::fromLatin1(o.name.data()), QString::fromLatin1(o.description.data()));
  p.addOption({"observer", Cli::tr("Interaction-torque observer:%1").arg(observers), "NAME",
               QString::fromLatin1(observe::toString(observe::ObserverKind::None).data())});
  p.addOption({"external", Cli::tr("External torque on the joints: thesis-5.18 (eq. 5.18, from t = 5 s) or none."),
               "NAME", "none"});
  p.addOption({"observer-velocity", Cli::tr("Feed the observer's velocity estimate to the controller.")});
  p.addOption(
      {"ideal-actuator", Cli::tr("No command delay and no current-loop lag: the plant applies exactly the command (an\n"
                                 "idealisation, to show what the real actuator costs the observers).")});
  p.addOption({"config", Cli::tr("Device configuration file (JSON)."), "FILE"});
  p.addOption({"json", Cli::tr("Print JSON instead of a table.")});
  parseArguments(p, QStringList{"ulel simulate"} + args);

  sim::PlantConfig pc;
  if (p.isSet("config")) {
    try {
      pc.device = hardware::loadDeviceConfig(p.value("config").toStdString());
    } catch (const hardware::DeviceConfigError& e) {
      throw UsageError(e);
    }
  }
  const double duration = parseDouble(p.value("duration"), "duration");
  if (duration <= 0.0 || duration > 24 * 3600.0)
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--duration must be in (0, 86400] s"));
  if (p.value("trajectory") != QLatin1String("thesis-4.29"))
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "unknown trajectory '%1' (valid: thesis-4.29)"),
                     {p.value("trajectory")});
  const long long seed = parseInteger(p.value("seed"), "seed");
  if (seed < 0) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--seed must not be negative"));
  pc.seed = static_cast<std::uint64_t>(seed);
  try {
    pc.arm = sim::parseSubject(p.value("subject").toStdString());
  } catch (const std::invalid_argument& e) {
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--subject: %1"), {QString::fromUtf8(e.what())});
  }
  if (p.isSet("snr-db")) pc.position_snr_db = parseDouble(p.value("snr-db"), "snr-db");
  pc.parameter_perturbation = parseDouble(p.value("perturbation"), "perturbation");
  if (pc.parameter_perturbation < 0.0 || pc.parameter_perturbation > 0.5)
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--perturbation must be in [0, 0.5]"));

  if (p.isSet("ideal-actuator")) {
    pc.command_delay = false;
    pc.current_loop_time_constant_s = 0.0;
  }
  if (p.value("external") == QLatin1String("thesis-5.18"))
    pc.external = sim::ExternalTorque::thesis518();
  else if (p.value("external") != QLatin1String("none"))
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "unknown external torque '%1' (valid: thesis-5.18, none)"),
                     {p.value("external")});

  sim::ClosedLoopOptions opt;
  opt.duration_s = duration;
  opt.metrics_from_s = parseDouble(p.value("metrics-from"), "metrics-from");
  opt.metrics_to_s = p.isSet("metrics-to") ? parseDouble(p.value("metrics-to"), "metrics-to") : duration;
  if (opt.metrics_from_s < 0.0 || opt.metrics_to_s <= opt.metrics_from_s || opt.metrics_from_s >= duration)
    throw UsageError(QT_TRANSLATE_NOOP(
        "ulel::cli", "the metrics window must satisfy 0 <= --metrics-from < --metrics-to and start before the end"));

  const model::NominalModel nominal = model::NominalModel::fromDevice(pc.device);
  std::unique_ptr<control::Controller> controller;
  try {
    controller = makeController(p.value("controller").toStdString(), nominal);
  } catch (const SessionRequestError& e) {  // an unknown name: this command's option
    throw UsageError(UiText(QStringLiteral("--controller: ") + e.text()));
  }
  Vec3 noise_sigma = Vec3::Zero();
  if (pc.position_snr_db) noise_sigma = pc.position_signal_rms_rad * std::pow(10.0, -*pc.position_snr_db / 20.0);
  std::unique_ptr<observe::InteractionObserver> observer;
  try {
    observer = makeObserver(p.value("observer").toStdString(), pc.device, pc.encoder_counts_per_rev, noise_sigma);
  } catch (const SessionRequestError& e) {
    throw UsageError(UiText(QStringLiteral("--observer: ") + e.text()));
  }
  opt.controller_uses_observer_velocity = p.isSet("observer-velocity");
  if (opt.controller_uses_observer_velocity && !observer)
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--observer-velocity needs an --observer"));
  sim::Plant plant(pc);
  plant.reset(Vec3(0.0, std::numbers::pi / 2.0, 0.0));
  controller->reset(plant.measurement().q_rad);
  const trajectory::Thesis429Trajectory reference;
  if (observer) observer->reset(plant.measurement().q_rad, plant.measurement().dq_radps);
  const sim::ClosedLoopResult r = sim::runClosedLoop(plant, *controller, reference, observer.get(), opt);

  if (p.isSet("json")) {
    QJsonObject out;
    out["controller"] = QString::fromLatin1(controller->name());
    out["trajectory"] = p.value("trajectory");
    out["subject"] = p.value("subject");
    out["duration_s"] = duration;
    out["metrics_window_s"] = QJsonArray{opt.metrics_from_s, opt.metrics_to_s};
    out["rte_percent"] = toJson(r.tracking.rte_percent);
    out["mcv_Nm"] = toJson(r.tracking.mcv_Nm);
    out["max_abs_error_rad"] = toJson(r.tracking.max_abs_error_rad);
    out["rms_error_rad"] = toJson(r.tracking.rms_error_rad);
    out["cycles"] = static_cast<double>(r.cycles);
    out["observer"] = p.value("observer");
    out["external"] = p.value("external");
    if (observer) {
      out["tau_h_rms_error_Nm"] = toJson(r.tau_h_rms_error_Nm);
      out["tau_h_peak_error_Nm"] = toJson(r.tau_h_peak_error_Nm);
    }
    printOut(QString::fromUtf8(QJsonDocument(out).toJson(QJsonDocument::Indented)));
  } else {
    printOut(formatTable(r,
                         Cli::tr("Simulated %1 s of %2 with controller %3, subject %4; metrics over %5–%6 s.")
                             .arg(duration)
                             .arg(p.value("trajectory"), QString::fromLatin1(controller->name()), p.value("subject"))
                             .arg(opt.metrics_from_s)
                             .arg(opt.metrics_to_s),
                         observer != nullptr));
  }
  return 0;
}

}  // namespace ulel::app
