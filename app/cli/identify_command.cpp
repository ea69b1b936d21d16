// `ulel identify`: the identification experiment on the simulated plant (thesis §2.6, §3.3).
#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "ulel/experiments/identification.hpp"
#include "ulel/hardware/device_config_file.hpp"
#include "ulel/model/device_config.hpp"

namespace ulel::app {

int runIdentifyCommand(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(
      Cli::tr("Identify the base parameters chi on the simulated plant (true parameters = CAD perturbed by\n"
              "--perturbation): online, the estimator of eq. 3.3; ls, friction from constant-velocity sweeps\n"
              "(eqs. 2.25-2.26) and inertial parameters by bounded least squares around the CAD values.\n"
              "Prints chi-hat, the relative torque error ||tau - W chi-hat|| / ||tau|| and each parameter's error."));
  p.addHelpOption();
  p.addOption({"method", Cli::tr("online or ls."), "METHOD", "online"});
  p.addOption({"subject", Cli::tr("Simulated arm: none, A, B or H,M."), "S", "none"});
  p.addOption({"snr-db", Cli::tr("Position noise SNR, dB; 'none' for no noise."), "DB", "40"});
  p.addOption({"perturbation", Cli::tr("Relative 1-sigma perturbation of the plant's parameters."), "FRACTION", "0.1"});
  p.addOption({"duration", Cli::tr("Exciting run, s."), "S", "120"});
  p.addOption({"seed", Cli::tr("Seed."), "N", "1"});
  p.addOption({"save", Cli::tr("Save the identified device configuration to FILE (refused if not physical)."), "FILE"});
  p.addOption({"json", Cli::tr("Print JSON.")});
  parseArguments(p, QStringList{"ulel identify"} + args);

  experiments::IdentificationOptions o;
  try {
    o.method = experiments::parseIdentificationMethod(p.value("method").toStdString());
    o.subject = sim::parseSubject(p.value("subject").toStdString());
  } catch (const std::invalid_argument& e) {  // the core's English detail
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "%1"), {QString::fromUtf8(e.what())});
  }
  if (p.value("snr-db") == QLatin1String("none"))
    o.position_snr_db.reset();
  else
    o.position_snr_db = parseDouble(p.value("snr-db"), "snr-db");
  o.parameter_perturbation = parseDouble(p.value("perturbation"), "perturbation");
  o.duration_s = parseDouble(p.value("duration"), "duration");
  const long long seed = parseInteger(p.value("seed"), "seed");
  if (seed < 0) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--seed must not be negative"));
  o.seed = static_cast<std::uint64_t>(seed);
  experiments::IdentificationResult r;
  try {
    r = experiments::runIdentification(o);
  } catch (const std::invalid_argument& e) {
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "the identification cannot run: %1"),
                     {QString::fromUtf8(e.what())});
  }
  const auto& names = model::chiNames();

  if (p.isSet("save")) {
    if (!r.identified_device)
      throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "the estimate is not a physical device configuration: %1"),
                       {QString::fromStdString(r.device_problem)});
    try {
      hardware::saveDeviceConfig(*r.identified_device, p.value("save").toStdString());
    } catch (const hardware::DeviceConfigError& e) {
      throw UsageError(e);
    }
  }
  if (p.isSet("json")) {
    QJsonObject chi_hat, chi_true, rel;
    for (int i = 0; i < kParams; ++i) {
      const QString n = QString::fromLatin1(names[static_cast<size_t>(i)]);
      chi_hat[n] = r.chi_estimated[i];
      chi_true[n] = r.chi_true[i];
      rel[n] = std::isfinite(r.rel_error[i]) ? QJsonValue(r.rel_error[i]) : QJsonValue();
    }
    QJsonObject out{{"method", p.value("method")},
                    {"chi", chi_hat},
                    {"chi_true", chi_true},
                    {"relative_parameter_error", rel},
                    {"relative_torque_error", r.relative_torque_error},
                    {"relative_torque_error_true_chi", r.relative_torque_error_true_chi},
                    {"relative_model_error", r.relative_model_error},
                    {"device_configuration_valid", r.identified_device.has_value()}};
    printOut(QString::fromUtf8(QJsonDocument(out).toJson(QJsonDocument::Indented)));
    return 0;
  }
  QString t = Cli::tr("Identification (%1) on the simulated plant, %2 s, SNR %3\n\n%4 %5 %6 %7\n")
                  .arg(p.value("method"))
                  .arg(o.duration_s)
                  .arg(o.position_snr_db ? Cli::tr("%1 dB").arg(*o.position_snr_db) : Cli::tr("none"))
                  .arg(Cli::tr("parameter"), -10)
                  .arg(Cli::tr("estimated"), 12)
                  .arg(Cli::tr("true"), 12)
                  .arg(Cli::tr("error %"), 10);
  for (int i = 0; i < kParams; ++i)
    t += QStringLiteral("%1 %2 %3 %4\n")
             .arg(QString::fromLatin1(names[static_cast<size_t>(i)]), -10)
             .arg(r.chi_estimated[i], 12, 'f', 5)
             .arg(r.chi_true[i], 12, 'f', 5)
             .arg(std::isfinite(r.rel_error[i]) ? QString::number(100.0 * r.rel_error[i], 'f', 2) : QStringLiteral("—"),
                  10);
  t += Cli::tr("\nrelative torque error ||tau - W chi-hat|| / ||tau|| = %1 % (with the true chi: %2 %)\n")
           .arg(100.0 * r.relative_torque_error, 0, 'f', 3)
           .arg(100.0 * r.relative_torque_error_true_chi, 0, 'f', 3);
  t += r.identified_device ? Cli::tr("the estimate is a valid device configuration (--save FILE writes it)\n")
                           : Cli::tr("the estimate is not a valid device configuration: %1\n")
                                 .arg(QString::fromStdString(r.device_problem));
  printOut(t);
  return 0;
}

}  // namespace ulel::app
