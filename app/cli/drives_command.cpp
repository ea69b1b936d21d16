// `ulel drives simulate`: three simulated EPOS4 drives (CiA 402, CST) on a CAN
// interface, with the simulated plant (and optionally a human arm) behind them,
// until SIGINT/SIGTERM or --duration-s. A separate process, so that the master
// can be killed under it. Failures are injected on a schedule (--fail
// AT_S:KIND[:NODE], repeatable) and on command: one line on stdin, KIND[:NODE]
// (failure_injection.hpp), or `status` (one line per drive: NMT and CiA 402
// state, brake, the torque at the joint from the motor or the brake, and the
// set-point 0x6071 per mille or 0x2030 mA).
#include <poll.h>
#include <unistd.h>

#include <QCommandLineParser>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <string>
#include <vector>

#include "cli/can_options.hpp"
#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "ulel/hardware/canopen/cob_id.hpp"
#include "ulel/hardware/canopen_sim/failure_injection.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"
#include "ulel/hardware/device_config_file.hpp"
#include "ulel/sim/human_arm.hpp"

namespace ulel::app {

namespace {
std::atomic<bool> g_stop{false};  // set by the signal handler of this command only
void onDrivesStopSignal(int) { g_stop.store(true); }

QString driveStatus(const hardware::canopen_sim::SimulatedDrives& drives) {
  QString out;
  for (int i = 0; i < hardware::canopen_sim::kDrives; ++i) {
    const std::int16_t target = drives.targetTorquePermille(i);
    out += Cli::tr("node %1: %2, %3, brake %4, joint torque %5 N·m (motor or brake), set-point %6\n")
               .arg(drives.config().nodes[static_cast<std::size_t>(i)])
               .arg(hardware::canopen::toString(drives.nmtState(i)))
               .arg(session::toString(drives.cia402State(i)))
               .arg(drives.brakeEngaged(i) ? Cli::tr("engaged", "brake") : Cli::tr("released", "brake"))
               .arg(drives.appliedTorqueNm(i), 0, 'f', 3)
               .arg(target);
  }
  return out;
}

// One stdin line: `status`, or a failure. Errors are reported and the drives go on.
void onCommandLine(const std::string& line, hardware::canopen_sim::SimulatedDrives& drives) {
  if (line.empty()) return;
  if (line == "status") {
    printOut(driveStatus(drives));
    return;
  }
  try {
    const auto f = hardware::canopen_sim::parseFailure(line, drives.config().nodes);
    hardware::canopen_sim::inject(drives, f, drives.now());
    printOut(Cli::tr("injected %1 on node %2\n")
                 .arg(hardware::canopen_sim::toString(f.kind))
                 .arg(drives.config().nodes[static_cast<std::size_t>(f.drive)]));
  } catch (const std::invalid_argument& e) {
    printErr(Cli::tr("ulel drives: %1\n").arg(e.what()));
  }
}
}  // namespace

std::array<std::uint8_t, 3> parseNodes(const QString& text) {
  const QStringList parts = text.split(',');
  if (parts.size() != 3)
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--nodes: expected three node ids, e.g. 1,2,3"));
  std::array<std::uint8_t, 3> nodes{};
  for (int i = 0; i < 3; ++i) {
    const long long n = parseInteger(parts[i].trimmed(), "--nodes");
    if (n < 1 || n > 127)
      throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--nodes: node id %1 is outside 1..127"), {QString::number(n)});
    for (int j = 0; j < i; ++j) {
      if (nodes[j] == n)
        throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--nodes: node id %1 appears twice"), {QString::number(n)});
    }
    nodes[i] = static_cast<std::uint8_t>(n);
  }
  return nodes;
}

int runDrivesCommand(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(
      Cli::tr("ulel drives simulate: answer as three maxon EPOS4 (cyclic synchronous torque) or EPOS2 (current mode)\n"
              "drives (CiA 301/402)\n"
              "on a CAN interface, with the simulated plant behind them. Each SYNC advances the plant by one\n"
              "period. Runs until SIGINT/SIGTERM or --duration-s."));
  p.addHelpOption();
  p.addPositionalArgument("simulate", Cli::tr("The action (simulate)."));
  p.addOption({"interface", Cli::tr("CAN interface (can0, vcan0)."), "IF"});
  p.addOption({"nodes", Cli::tr("Node ids of the shoulder, elbow and wrist drives."), "a,b,c", "1,2,3"});
  p.addOption({"period-ms", Cli::tr("The master's SYNC period, ms (the plant's step)."), "N", "1"});
  p.addOption({"master-node", Cli::tr("Node id of the master's heartbeat."), "N", "127"});
  p.addOption({"heartbeat-ms", Cli::tr("Heartbeat period 0x1017 after a reset, ms (0: off until the master sets it)."),
               "N", "100"});
  p.addOption({"duration-s", Cli::tr("Stop after this many seconds (0: until a signal)."), "S", "0"});
  p.addOption({"device-config", Cli::tr("Device configuration file (JSON)."), "FILE"});
  p.addOption(
      {"profile",
       Cli::tr("Drive profile: epos4 (cyclic synchronous torque, 0x6071) or epos2 (maxon current mode -3, 0x2030 "
               "mA), for all three drives or per drive (e.g. epos2,epos2,epos4)."),
       "P", "epos4"});
  p.addOption(
      {"subject", Cli::tr("Simulated arm behind the drives: none, A, B or H,M (height m, mass kg)."), "S", "none"});
  p.addOption({"spasticity", Cli::tr("Spastic stretch-reflex gain of the simulated arm, N·m·s/rad."), "GAIN"});
  p.addOption(
      {"fail",
       Cli::tr(
           "Inject a failure AT_S seconds after the start: heartbeat-loss, emcy, fault, bus-off, tpdo-missing, "
           "tpdo-late, tx-stall, sdo-abort, homing-error or clear, on NODE (default: the first). Repeatable. The same "
           "KIND[:NODE] on a stdin line injects it at once; `status` prints the drives."),
       "AT_S:KIND[:NODE]"});
  p.addOption({"sync-clock",
               Cli::tr("Step on the SYNC clock: one period per SYNC while SYNCs arrive (heartbeats, transitions and "
                       "--fail times then follow the master's cycles: for `ulel session run --backend canopen "
                       "--sync-clock-drives`).")});
  parseArguments(p, QStringList{"ulel drives"} + args);
  if (p.positionalArguments() != QStringList{"simulate"})
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "expected: ulel drives simulate ..."));
  if (!p.isSet("interface")) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--interface is required"));

  hardware::canopen_sim::SimulatedDrivesConfig c;
  c.nodes = parseNodes(p.value("nodes"));
  {
    const QStringList names = p.value("profile").split(',');
    if (names.size() != 1 && names.size() != 3)
      throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--profile: expected epos4, epos2 or three of them"));
    for (int i = 0; i < 3; ++i) {
      const auto profile =
          hardware::canopen::parseDriveProfile(names[names.size() == 1 ? 0 : i].trimmed().toStdString());
      if (!profile)
        throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--profile: '%1' is neither epos4 nor epos2"),
                         {names[names.size() == 1 ? 0 : i]});
      c.profiles[static_cast<std::size_t>(i)] = *profile;
    }
  }
  const long long period_ms = parseInteger(p.value("period-ms"), "--period-ms");
  if (period_ms < 1 || period_ms > 100)
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--period-ms must be within 1..100"));
  c.plant.control_period_s = static_cast<double>(period_ms) * 1e-3;
  if (p.isSet("device-config")) {
    try {
      c.plant.device = hardware::loadDeviceConfig(p.value("device-config").toStdString());
    } catch (const hardware::DeviceConfigError& e) {
      throw UsageError(e);
    }
  }
  try {
    c.plant.arm = sim::parseSubject(p.value("subject").toStdString());
  } catch (const std::invalid_argument& e) {
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--subject: %1"), {QString::fromUtf8(e.what())});
  }
  if (p.isSet("spasticity")) {
    const double gain = parseDouble(p.value("spasticity"), "--spasticity");
    if (!(gain > 0.0))
      throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--spasticity must be a positive gain in N·m·s/rad"));
    if (!c.plant.arm)
      throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--spasticity needs a simulated arm (--subject A, B or H,M)"));
    c.plant.arm->reflex_gain_Nmsprad = Vec3::Constant(gain);
  }
  std::vector<hardware::canopen_sim::ScheduledFailure> schedule;
  for (const QString& f : p.values("fail")) {
    try {
      schedule.push_back(hardware::canopen_sim::parseScheduledFailure(f.toStdString(), c.nodes));
    } catch (const std::invalid_argument& e) {
      throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--fail: %1"), {QString::fromUtf8(e.what())});
    }
  }
  std::stable_sort(schedule.begin(), schedule.end(), [](const auto& a, const auto& b) { return a.at_s < b.at_s; });
  const long long master = parseInteger(p.value("master-node"), "--master-node");
  if (master < 1 || master > 127)
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--master-node must be within 1..127"));
  const long long heartbeat_ms = parseInteger(p.value("heartbeat-ms"), "--heartbeat-ms");
  if (heartbeat_ms < 0 || heartbeat_ms > 65535)
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--heartbeat-ms must be within 0..65535"));
  c.default_heartbeat_ms = static_cast<std::uint16_t>(heartbeat_ms);
  c.sync_clock = p.isSet("sync-clock");
  const double duration_s = parseDouble(p.value("duration-s"), "--duration-s");
  if (duration_s < 0) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--duration-s must not be negative"));

  using namespace hardware::canopen;
  hardware::can::OpenOptions o;
  o.cob_ids = {kNmtCobId, kSyncCobId, heartbeatCobId(static_cast<std::uint8_t>(master))};
  for (auto n : c.nodes) {
    o.cob_ids.push_back(sdoRequestCobId(n));
    o.cob_ids.push_back(rpdoCobId(1, n));
  }
  auto bus = hardware::can::SocketCanTransport::open(p.value("interface").toStdString(), o);
  hardware::canopen_sim::SimulatedDrives drives(std::move(bus), c, hardware::can::monotonicNowNs());
  std::signal(SIGINT, onDrivesStopSignal);
  std::signal(SIGTERM, onDrivesStopSignal);
  printOut(Cli::tr("simulated drives (%6,%7,%8) on %1: nodes %2,%3,%4, plant period %5 ms\n")
               .arg(p.value("interface"))
               .arg(c.nodes[0])
               .arg(c.nodes[1])
               .arg(c.nodes[2])
               .arg(period_ms)
               .arg(toString(c.profiles[0]), toString(c.profiles[1]), toString(c.profiles[2])));
  drives.start();
  const auto t0 = std::chrono::steady_clock::now();
  const std::int64_t t0_ns = drives.now();  // --fail times: on the drives' clock (the SYNC clock with --sync-clock)
  std::size_t next = 0;
  bool stdin_open = true;
  std::string line;
  while (!g_stop.load()) {
    pollfd in{STDIN_FILENO, POLLIN, 0};
    const int ready = ::poll(&in, stdin_open ? 1 : 0, 10);
    if (ready > 0) {
      char buf[256];
      const ssize_t n = ::read(STDIN_FILENO, buf, sizeof buf);
      if (n <= 0) stdin_open = false;  // end of input: the schedule and the signals still work
      for (ssize_t i = 0; i < n; ++i) {
        if (buf[i] != '\n') {
          if (line.size() < 200) line += buf[i];
          continue;
        }
        onCommandLine(line, drives);
        line.clear();
      }
    }
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double drives_s = 1e-9 * static_cast<double>(drives.now() - t0_ns);
    for (; next < schedule.size() && schedule[next].at_s <= drives_s; ++next) {
      const auto& f = schedule[next].failure;
      hardware::canopen_sim::inject(drives, f, drives.now());
      printOut(Cli::tr("t = %1 s: injected %2 on node %3\n")
                   .arg(drives_s, 0, 'f', 3)
                   .arg(hardware::canopen_sim::toString(f.kind))
                   .arg(c.nodes[static_cast<std::size_t>(f.drive)]));
    }
    if (duration_s > 0 && elapsed_s >= duration_s) break;
  }
  drives.stop();
  const auto k = drives.counters();
  QString states;
  for (int i = 0; i < 3; ++i) {
    states += Cli::tr(" node %1: %2, %3;")
                  .arg(c.nodes[i])
                  .arg(toString(drives.nmtState(i)))
                  .arg(toString(drives.cia402State(i)));
  }
  printOut(driveStatus(drives));
  printOut(Cli::tr("stopped: %1 SYNC, %2 TPDO, %3 RPDO, %4 heartbeats, %5 EMCY, %6 master heartbeat timeouts;%7\n")
               .arg(k.syncs)
               .arg(k.tpdos_sent)
               .arg(k.rpdos_received)
               .arg(k.heartbeats_sent)
               .arg(k.emcys_sent)
               .arg(k.master_heartbeat_timeouts)
               .arg(states));
  return 0;
}

}  // namespace ulel::app
