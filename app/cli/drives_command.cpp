// `ulel drives simulate`: three simulated EPOS4 drives (CiA 402, CST) on a CAN
// interface, with the simulated plant behind them, until SIGINT/SIGTERM or
// --duration-s. A separate process, so that the master can be killed under it.
#include <QCommandLineParser>
#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>

#include "cli/can_options.hpp"
#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "ulel/hardware/canopen/cob_id.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"
#include "ulel/hardware/device_config_file.hpp"

namespace ulel::app {

namespace {
std::atomic<bool> g_stop{false};  // set by the signal handler of this command only
void onDrivesStopSignal(int) { g_stop.store(true); }
}  // namespace

std::array<std::uint8_t, 3> parseNodes(const QString& text) {
  const QStringList parts = text.split(',');
  if (parts.size() != 3) throw UsageError("--nodes: expected three node ids, e.g. 1,2,3");
  std::array<std::uint8_t, 3> nodes{};
  for (int i = 0; i < 3; ++i) {
    const long long n = parseInteger(parts[i].trimmed(), "--nodes");
    if (n < 1 || n > 127) throw UsageError("--nodes: node id " + std::to_string(n) + " is outside 1..127");
    for (int j = 0; j < i; ++j) {
      if (nodes[j] == n) throw UsageError("--nodes: node id " + std::to_string(n) + " appears twice");
    }
    nodes[i] = static_cast<std::uint8_t>(n);
  }
  return nodes;
}

int runDrivesCommand(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(
      "ulel drives simulate: answer as three maxon EPOS4 drives (CiA 301/402, cyclic synchronous torque)\n"
      "on a CAN interface, with the simulated plant behind them. Each SYNC advances the plant by one\n"
      "period. Runs until SIGINT/SIGTERM or --duration-s.");
  p.addHelpOption();
  p.addPositionalArgument("simulate", "The action (simulate).");
  p.addOption({"interface", "CAN interface (can0, vcan0).", "IF"});
  p.addOption({"nodes", "Node ids of the shoulder, elbow and wrist drives.", "a,b,c", "1,2,3"});
  p.addOption({"period-ms", "The master's SYNC period, ms (the plant's step).", "N", "1"});
  p.addOption({"master-node", "Node id of the master's heartbeat.", "N", "127"});
  p.addOption(
      {"heartbeat-ms", "Heartbeat period 0x1017 after a reset, ms (0: off until the master sets it).", "N", "100"});
  p.addOption({"duration-s", "Stop after this many seconds (0: until a signal).", "S", "0"});
  p.addOption({"device-config", "Device configuration file (JSON).", "FILE"});
  parseArguments(p, QStringList{"ulel drives"} + args);
  if (p.positionalArguments() != QStringList{"simulate"}) throw UsageError("expected: ulel drives simulate ...");
  if (!p.isSet("interface")) throw UsageError("--interface is required");

  hardware::canopen_sim::SimulatedDrivesConfig c;
  c.nodes = parseNodes(p.value("nodes"));
  const long long period_ms = parseInteger(p.value("period-ms"), "--period-ms");
  if (period_ms < 1 || period_ms > 100) throw UsageError("--period-ms must be within 1..100");
  c.plant.control_period_s = static_cast<double>(period_ms) * 1e-3;
  if (p.isSet("device-config")) {
    try {
      c.plant.device = hardware::loadDeviceConfig(p.value("device-config").toStdString());
    } catch (const hardware::DeviceConfigError& e) {
      throw UsageError(e);
    }
  }
  const long long master = parseInteger(p.value("master-node"), "--master-node");
  if (master < 1 || master > 127) throw UsageError("--master-node must be within 1..127");
  const long long heartbeat_ms = parseInteger(p.value("heartbeat-ms"), "--heartbeat-ms");
  if (heartbeat_ms < 0 || heartbeat_ms > 65535) throw UsageError("--heartbeat-ms must be within 0..65535");
  c.default_heartbeat_ms = static_cast<std::uint16_t>(heartbeat_ms);
  const double duration_s = parseDouble(p.value("duration-s"), "--duration-s");
  if (duration_s < 0) throw UsageError("--duration-s must not be negative");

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
  printOut(QStringLiteral("simulated EPOS4 drives on %1: nodes %2,%3,%4, plant period %5 ms\n")
               .arg(p.value("interface"))
               .arg(c.nodes[0])
               .arg(c.nodes[1])
               .arg(c.nodes[2])
               .arg(period_ms));
  drives.start();
  const auto t0 = std::chrono::steady_clock::now();
  while (!g_stop.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (duration_s > 0 && std::chrono::steady_clock::now() - t0 >= std::chrono::duration<double>(duration_s)) break;
  }
  drives.stop();
  const auto k = drives.counters();
  QString states;
  for (int i = 0; i < 3; ++i) {
    states += QStringLiteral(" node %1: %2, %3;")
                  .arg(c.nodes[i])
                  .arg(toString(drives.nmtState(i)))
                  .arg(toString(drives.cia402State(i)));
  }
  printOut(
      QStringLiteral("stopped: %1 SYNC, %2 TPDO, %3 RPDO, %4 heartbeats, %5 EMCY, %6 master heartbeat timeouts;%7\n")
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
