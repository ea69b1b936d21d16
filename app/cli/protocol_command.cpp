// `ulel protocol add|list|show|export|import`. Protocols are checked against the
// device (Table 2.2 range with margin, speed limits) before anything is stored;
// a patient's own range is checked when a session is run.
#include <QCommandLineParser>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/database_option.hpp"
#include "cli/login_option.hpp"
#include "cli/terminal_text.hpp"
#include "protocols/protocol_service.hpp"
#include "text/joint_text.hpp"
#include "ulel/angles.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/protocols/protocol_error.hpp"
#include "ulel/protocols/protocol_file.hpp"
#include "ulel/protocols/validation.hpp"

namespace ulel::app {
namespace {

/// Opens the database for writing, validates against the default device and stores as the
/// command's actor (the GUI's rule too, ProtocolService::add, after ManageProtocols); nothing is
/// written on error. Then prints `done` with the protocol's id for %1.
int store(const QCommandLineParser& p, const protocols::Prescription& pr, ProtocolOrigin origin, const QString& done) {
  auto services = openServices(p, DatabaseAccess::Write);
  const Actor actor = authenticate(p, *services);
  try {
    services->protocols().add(actor, pr, origin);
  } catch (const protocols::ProtocolError& e) {
    throw UsageError(e);
  } catch (const DatabaseError& e) {
    throw UsageError(e);
  }
  printOut(done.arg(escapeForTerminal(pr.id)));
  return 0;
}

QString summary(const protocols::Prescription& pr) {
  const QLocale locale;
  QString t =
      QStringLiteral("%1  %2\n").arg(escapeForTerminal(pr.id), escapeForTerminal(pr.name)) +
      Cli::tr("  %1, %2 repetition(s) x %3 set(s), rest %4 s, controller %5, observer %6\n")
          .arg(pr.ordering == protocols::Ordering::Sequential ? Cli::tr("sequential") : Cli::tr("simultaneous"),
               locale.toString(pr.repetitions), locale.toString(pr.sets), locale.toString(pr.rest_between_sets_s),
               QString::fromStdString(pr.controller), QString::fromStdString(pr.observer));
  for (int j = 0; j < kJoints; ++j) {
    const auto& m = pr.joints[static_cast<size_t>(j)];
    if (!m) continue;
    t += Cli::tr("  %1 %2° to %3°, %4\n")
             .arg(jointLabel(j), -9)
             .arg(locale.toString(m->min_rad * kDegPerRad, 'f', 1), locale.toString(m->max_rad * kDegPerRad, 'f', 1),
                  m->period_s
                      ? Cli::tr("period %1 s").arg(locale.toString(*m->period_s))
                      : Cli::tr("peak speed %1°/s").arg(locale.toString(*m->peak_speed_radps * kDegPerRad, 'f', 1)));
  }
  if (!pr.notes.empty()) t += QStringLiteral("  %1\n").arg(escapeForTerminal(pr.notes));
  return t;
}

protocols::Prescription loadStored(StationServices& services, const Actor& actor, const QString& id) {
  try {
    return services.protocols().get(actor, id.toStdString());
  } catch (const NotFoundError& e) {
    throw UsageError(e);
  }
}

int add(const QStringList& args) {
  QCommandLineParser p;
  addClinicalCommandOptions(p, Cli::tr("Prescribe a passive flexion/extension protocol. Angles in degrees."));
  p.addOption({"id", Cli::tr("Protocol identifier (unique)."), "ID"});
  p.addOption({"name", Cli::tr("Title."), "NAME"});
  p.addOption({"joint",
               Cli::tr("A moving joint, repeatable: NAME:MIN_DEG:MAX_DEG:PERIOD_S (NAME shoulder, elbow or wrist)."),
               "SPEC"});
  p.addOption({"order", Cli::tr("sequential (one joint at a time, in the --joint order) or simultaneous."), "MODE",
               "sequential"});
  p.addOption({"repetitions", Cli::tr("Cycles per joint per set."), "N", "5"});
  p.addOption({"sets", Cli::tr("Sets."), "N", "1"});
  p.addOption({"rest", Cli::tr("Rest between sets, s."), "S", "0"});
  p.addOption({"progressive", Cli::tr("Start at this fraction of the range and widen over 3 cycles."), "FRACTION"});
  const protocols::Prescription defaults;
  p.addOption({"controller", Cli::tr("Controller: %1.").arg(QString::fromStdString(control::controllerNameList())),
               "NAME", QString::fromStdString(defaults.controller)});
  p.addOption(
      {"observer",
       Cli::tr("Observer: %1 (none: the device's default).").arg(QString::fromStdString(observe::observerNameList())),
       "NAME", QString::fromStdString(defaults.observer)});
  p.addOption(
      {"rest-pose", Cli::tr("Pose to rest in before and after, degrees: shoulder,elbow,wrist."), "A,B,C", "10,30,0"});
  p.addOption({"notes", Cli::tr("Free text."), "TEXT"});
  parseArguments(p, QStringList{"ulel protocol add"} + args);
  if (!p.isSet("id") || !p.isSet("name"))
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--id and --name are required"));
  if (!p.isSet("joint"))
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "at least one --joint NAME:MIN_DEG:MAX_DEG:PERIOD_S is required"));

  protocols::Prescription pr;
  pr.id = p.value("id").toStdString();
  pr.name = p.value("name").toStdString();
  pr.notes = p.value("notes").toStdString();
  if (p.value("order") == QLatin1String("simultaneous"))
    pr.ordering = protocols::Ordering::Simultaneous;
  else if (p.value("order") != QLatin1String("sequential"))
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--order expects sequential or simultaneous"));
  for (const QString& spec : p.values("joint")) {
    const QStringList f = spec.split(QLatin1Char(':'));
    if (f.size() != 4)
      throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--joint expects NAME:MIN_DEG:MAX_DEG:PERIOD_S, got '%1'"),
                       {spec});
    const auto joint = protocols::jointFromName(f[0].toStdString());
    if (!joint)
      throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--joint: unknown joint '%1' (shoulder, elbow or wrist)"),
                       {f[0]});
    protocols::JointMotion m;
    m.min_rad = parseDouble(f[1], "joint") * kRadPerDeg;
    m.max_rad = parseDouble(f[2], "joint") * kRadPerDeg;
    m.period_s = parseDouble(f[3], "joint");
    if (pr.moves(*joint)) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--joint: %1 given twice"), {f[0]});
    pr.joints[static_cast<size_t>(*joint)] = m;
    pr.order.push_back(*joint);
  }
  pr.repetitions = static_cast<int>(parseInteger(p.value("repetitions"), "repetitions"));
  pr.sets = static_cast<int>(parseInteger(p.value("sets"), "sets"));
  pr.rest_between_sets_s = parseDouble(p.value("rest"), "rest");
  if (p.isSet("progressive"))
    pr.progressive = protocols::ProgressiveRange{parseDouble(p.value("progressive"), "progressive"), 3};
  pr.controller = p.value("controller").toStdString();
  pr.observer = p.value("observer").toStdString();
  pr.rest_pose_rad = parseVec3(p.value("rest-pose"), "rest-pose") * kRadPerDeg;
  return store(p, pr, ProtocolOrigin::Created, Cli::tr("added protocol %1\n"));
}

int import(const QStringList& args) {
  QCommandLineParser p;
  addClinicalCommandOptions(
      p, Cli::tr("Import a protocol file (JSON, format ulel-protocol version 1; see protocols/README.md)."));
  p.addPositionalArgument("file", Cli::tr("The protocol file."));
  parseArguments(p, QStringList{"ulel protocol import"} + args);
  if (p.positionalArguments().size() != 1)
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "expected exactly one protocol file"));
  protocols::Prescription pr;
  try {
    pr = protocols::loadProtocol(p.positionalArguments().first().toStdString());
  } catch (const protocols::ProtocolError& e) {
    throw UsageError(e);
  }
  return store(p, pr, ProtocolOrigin::Imported, Cli::tr("imported protocol %1\n"));
}

int list(const QStringList& args) {
  QCommandLineParser p;
  parseClinicalCommand(p, "ulel protocol list", args, Cli::tr("List the stored protocols."),
                       {{"json", Cli::tr("Print JSON: a list of objects with \"id\", \"name\", \"created_at\".")}});
  auto services = openServices(p, DatabaseAccess::Read);
  const auto stored = services->protocols().list(authenticate(p, *services));
  printRows(
      p.isSet("json"), stored, Cli::tr("no protocols\n"),
      [](const auto& s) {
        return QJsonObject{{"id", QString::fromStdString(s.id)},
                           {"name", QString::fromStdString(s.name)},
                           {"created_at", QString::fromStdString(s.created_at)}};
      },
      [](const auto& s) {
        return QStringLiteral("%1  %2\n").arg(escapeForTerminal(s.id), -32).arg(escapeForTerminal(s.name));
      });
  return 0;
}

int show(const QStringList& args) {
  QCommandLineParser p;
  parseClinicalCommand(p, "ulel protocol show", args, Cli::tr("Show one protocol."),
                       {{"id", Cli::tr("Protocol identifier."), "ID"}});
  if (!p.isSet("id")) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--id is required"));
  auto services = openServices(p, DatabaseAccess::Read);
  printOut(summary(loadStored(*services, authenticate(p, *services), p.value("id"))));
  return 0;
}

int exportProtocol(const QStringList& args) {
  QCommandLineParser p;
  parseClinicalCommand(p, "ulel protocol export", args,
                       Cli::tr("Export a protocol as a JSON file (to --out, or to standard output)."),
                       {{"id", Cli::tr("Protocol identifier."), "ID"},
                        {"out", Cli::tr("Write to this file instead of standard output."), "FILE"}});
  if (!p.isSet("id")) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--id is required"));
  auto services = openServices(p, DatabaseAccess::Read);
  const Actor actor = authenticate(p, *services);
  const protocols::Prescription pr = loadStored(*services, actor, p.value("id"));
  if (p.isSet("out")) {
    try {
      protocols::saveProtocol(pr, p.value("out").toStdString());
    } catch (const protocols::ProtocolError& e) {
      throw UsageError(e);
    }
  } else {
    printOut(QString::fromStdString(protocols::serializeProtocol(pr)));
  }
  // Not on a read-only file: one is opened only while it has no accounts (setup mode: nobody to attribute it to).
  services->audit().record(actor, audit_action::kProtocolExport, "protocol:" + pr.id,
                           p.isSet("out") ? "to " + p.value("out").toStdString() : "to standard output");
  return 0;
}
}  // namespace

int runProtocolCommand(const QStringList& args) {
  return dispatchVerb(
      args, QT_TRANSLATE_NOOP("ulel::cli", "usage: ulel protocol add|list|show|export|import [options]"), "protocol",
      {{"add", add}, {"import", import}, {"list", list}, {"show", show}, {"export", exportProtocol}});
}

}  // namespace ulel::app
