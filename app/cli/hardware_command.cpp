// `ulel hardware check`: what a clinical engineer runs first. Lists the drives
// found on a CAN interface (SDO reads only; nothing is started, reset or moved):
// node, identity (0x1018), device name (0x1008), NMT state (from the heartbeat),
// CiA 402 state (0x6041), fault code (0x603F), limit switches (0x60FD),
// referencing, and the bus load of the cyclic exchange at the chosen period.
#include <QCommandLineParser>
#include <cstdio>

#include "cli/can_options.hpp"
#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "session/robot_check.hpp"
#include "ulel/hardware/canopen/bus_load.hpp"
#include "ulel/hardware/canopen/cia402.hpp"
#include "ulel/hardware/canopen/emcy.hpp"
#include "ulel/hardware/canopen/nmt.hpp"

namespace ulel::app {

namespace {
QString hex(std::uint64_t v, int width) {
  return QStringLiteral("0x%1").arg(v, width, 16, QLatin1Char('0')).toUpper().replace("0X", "0x");
}
}  // namespace

int runHardwareCommand(const QStringList& args) {
  if (!args.isEmpty() && args.first() == QLatin1String("reference")) return runHardwareReference(args.mid(1));
  QCommandLineParser p;
  p.setApplicationDescription(
      Cli::tr("ulel hardware check: list the CANopen drives on a CAN interface (identity, NMT and CiA 402 state,\n"
              "fault, limit switches, referencing) and the bus load of the cyclic exchange. Reads only.\n"
              "ulel hardware reference --confirm-pose: reference the drives at the device's reference pose\n"
              "(see `ulel hardware reference --help`)."));
  p.addHelpOption();
  p.addPositionalArgument("check", Cli::tr("The action (check)."));
  p.addOption({"interface", Cli::tr("CAN interface (can0, vcan0)."), "IF"});
  p.addOption({"nodes", Cli::tr("Node ids of the shoulder, elbow and wrist drives."), "a,b,c", "1,2,3"});
  p.addOption({"period-ms", Cli::tr("Control period for the bus-load figure, ms."), "N", "1"});
  p.addOption({"bitrate", Cli::tr("Bit rate, bit/s."), "N", "1000000"});
  p.addOption({"timeout-ms", Cli::tr("SDO timeout per transfer, ms."), "N", "200"});
  parseArguments(p, QStringList{"ulel hardware"} + args);
  if (p.positionalArguments() != QStringList{"check"})
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "expected: ulel hardware check ..."));
  if (!p.isSet("interface")) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--interface is required"));
  const auto nodes = parseNodes(p.value("nodes"));
  const long long period_ms = parseInteger(p.value("period-ms"), "--period-ms");
  if (period_ms < 1 || period_ms > 100)
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--period-ms must be within 1..100"));
  const long long bitrate = parseInteger(p.value("bitrate"), "--bitrate");
  if (bitrate < 10'000 || bitrate > 1'000'000)
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--bitrate must be within 10000..1000000"));
  const long long timeout_ms = parseInteger(p.value("timeout-ms"), "--timeout-ms");
  if (timeout_ms < 1 || timeout_ms > 10'000)
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--timeout-ms must be within 1..10000"));

  using namespace hardware::canopen;
  hardware::can::OpenOptions o;
  o.cob_ids = probeCobIds(nodes);
  auto bus = hardware::can::SocketCanTransport::open(p.value("interface").toStdString(), o);
  const auto drives = probeDrives(bus, nodes, timeout_ms * 1'000'000);  // the GUI's robot pre-check reads the same
  int found = 0;
  QString out;
  for (const DriveReport& d : drives) {
    const int node = d.node;
    if (!d.found) {
      out += Cli::tr("node %1: not found (%2)\n").arg(node).arg(QString::fromStdString(d.not_found));
      continue;
    }
    ++found;
    out += Cli::tr("node %1: %2\n")
               .arg(node)
               .arg(d.device_name ? QString::fromStdString(*d.device_name) : Cli::tr("(no 0x1008)"));
    out += Cli::tr("  device type %1 (%2)\n")
               .arg(hex(d.device_type, 8))
               .arg(d.isCia402Drive() ? Cli::tr("CiA 402 drive") : Cli::tr("not a CiA 402 drive"));
    out += Cli::tr("  identity: vendor %1, product %2, revision (firmware) %3, serial %4\n")
               .arg(hex(d.vendor_id, 8), hex(d.product_code, 8), hex(d.revision, 8), hex(d.serial, 8));
    out += Cli::tr("  NMT state: %1\n")
               .arg(d.nmt ? QString::fromLatin1(toString(*d.nmt))
                          : (d.heartbeat_off ? Cli::tr("unknown (heartbeat off, 0x1017 = 0)")
                                             : Cli::tr("unknown (no heartbeat)")));
    out += Cli::tr("  CiA 402 state: %1 (statusword %2)\n")
               .arg(d.statusword ? QString::fromLatin1(toString(d.cia402State())) : Cli::tr("unknown"))
               .arg(d.statusword ? hex(*d.statusword, 4) : QStringLiteral("-"));
    if (d.fault_code != 0) {
      out += Cli::tr("  fault: %1 %2\n").arg(hex(d.fault_code, 4)).arg(describeEmcyErrorCode(d.fault_code));
    }
    const auto sw = [](const std::optional<bool>& pressed) {
      return pressed ? (*pressed ? Cli::tr("pressed", "switch") : Cli::tr("released", "switch")) : Cli::tr("unknown");
    };
    out += Cli::tr("  limit switches: negative %1, positive %2\n").arg(sw(d.negative_limit), sw(d.positive_limit));
    out +=
        d.referenced && *d.referenced
            ? Cli::tr("  position: referenced\n")
            : Cli::tr("  position: not referenced (incremental encoder: `ulel hardware reference --confirm-pose`)\n");
  }
  BusLoadConfig bl;
  bl.bitrate_bps = static_cast<double>(bitrate);
  bl.period_s = static_cast<double>(period_ms) * 1e-3;
  bl.heartbeat_period_s = 0.02;
  const BusLoad load = computeBusLoad(bl);
  const std::string budget = checkBusBudget(bl);
  out += Cli::tr("bus load at %1 ms, %2 bit/s: %3 % worst case (%4 bits per cycle)%5\n")
             .arg(period_ms)
             .arg(bitrate)
             .arg(100.0 * load.load, 0, 'f', 1)
             .arg(load.cycle_bits)
             .arg(budget.empty() ? QString() : QStringLiteral(": ") + QString::fromStdString(budget));
  out += Cli::tr("%1 of 3 drives found\n").arg(found);
  printOut(out);
  return found == 3 ? 0 : 1;
}

}  // namespace ulel::app
