// The CANopen master (CanopenRobot, in this process) against `ulel drives
// simulate` as a separate process on vcan0, at a 10 ms period (the VM's CPU is
// ~100x slower; every wait is generous):
//  - each injected failure (a stdin command to the drives) ends in the master's
//    safe stop, and the drives, asked for their `status`, are quick-stopped or
//    disabled with zero target torque;
//  - SIGKILL of the master: the drives' heartbeat consumer (0x1016) expires and
//    0x6007 quick-stops them within their timeout (EMCY 0x8130 from each);
//  - candump's frame counts over a known window against the bus-load
//    computation, and the SYNC period's median and p99 jitter as candump sees
//    them (printed, not asserted).
// Suites named Vcan* carry the label `vcan` and skip without AF_CAN. Run with
//   ../shared/tools/vcan-vm -- build/ci/tests/hardware/hardware_tests --gtest_filter='VcanDrivesProcess*'
#include <fcntl.h>
#include <gtest/gtest.h>
#include <net/if.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "ulel/hardware/canopen/bus_load.hpp"
#include "ulel/hardware/canopen/cob_id.hpp"
#include "ulel/hardware/canopen/emcy.hpp"
#include "ulel/hardware/canopen_robot.hpp"
#include "ulel/hardware/canopen_robot_factory.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"
#include "ulel/model/dynamics.hpp"

namespace ulel::hardware {
namespace {

using session::BackendStatus;
using session::DriveState;

constexpr std::int64_t kPeriodNs = 10'000'000;
constexpr std::uint16_t kDriveConsumerMs = 500;  // 0x1016 on the drives: the master's heartbeat timeout
constexpr std::uint16_t kHeartbeatMs = 50;

std::string vcanUnavailable() {
  const int s = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (s < 0) return std::string("no AF_CAN in this kernel (") + std::strerror(errno) + "); run under vcan-vm";
  ::close(s);
  if (if_nametoindex("vcan0") == 0) return "no interface vcan0";
#ifdef ULEL_CLI_PATH
  if (::access(ULEL_CLI_PATH, X_OK) != 0) return std::string("no ulel binary at ") + ULEL_CLI_PATH + " (build ulel)";
#else
  return "built without the ulel CLI";
#endif
  return {};
}

#define ULEL_REQUIRE_VCAN_AND_ULEL()                                \
  do {                                                              \
    const std::string why = vcanUnavailable();                      \
    if (!why.empty()) GTEST_SKIP() << "vcan test skipped: " << why; \
  } while (0)

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A child process with stdin from a pipe (for commands) and stdout/stderr into a file.
struct Child {
  pid_t pid = -1;
  int stdin_fd = -1;
  std::string out_path;
  Child(const std::vector<std::string>& argv, const std::string& out) : out_path(out) {
    int in[2];
    if (::pipe(in) != 0) return;
    pid = ::fork();
    if (pid == 0) {
      ::dup2(in[0], STDIN_FILENO);
      const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::close(in[1]);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
    ::close(in[0]);
    stdin_fd = in[1];
  }
  ~Child() { stop(SIGTERM); }
  void command(const std::string& line) const {
    const std::string l = line + "\n";
    (void)!::write(stdin_fd, l.data(), l.size());
  }
  void stop(int sig) {
    if (pid <= 0) return;
    ::kill(pid, sig);
    int status = 0;
    ::waitpid(pid, &status, 0);
    pid = -1;
    if (stdin_fd >= 0) ::close(stdin_fd);
    stdin_fd = -1;
  }
  [[nodiscard]] std::string output() const { return readFile(out_path); }
  // Waits (up to timeout_s) until the output holds `text` at least `count` times after `from`.
  bool waitFor(const std::string& text, std::size_t from, double timeout_s) const {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      const std::string o = output();
      if (o.size() > from && o.find(text, from) != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }
};

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()))).string();
}

Child spawnDrives(const std::string& tag) {
#ifdef ULEL_CLI_PATH
  return Child({ULEL_CLI_PATH, "drives", "simulate", "--interface", "vcan0", "--nodes", "1,2,3", "--period-ms", "10",
                "--duration-s", "600"},
               tempPath("ulel-drives-" + tag));
#else
  return Child({"/bin/false"}, tempPath(tag));
#endif
}

CanopenRobotConfig masterConfig() {
  CanopenRobotConfig m;
  m.period_s = 1e-3 * static_cast<double>(kPeriodNs / 1'000'000);
  m.master_heartbeat_ms = kHeartbeatMs;
  m.drive_heartbeat_ms = kHeartbeatMs;
  m.drive_consumer_ms = kDriveConsumerMs;
  m.master_consumer_ms = kDriveConsumerMs;
  m.sdo_timeout_ns = 2'000'000'000;
  m.lifecycle_timeout_ns = 20'000'000'000;
  m.tpdo_wait_ns = 5'000'000;
  m.max_missed_cycles = 10;
  m.max_tx_dropped_cycles = 10;
  return m;
}

std::unique_ptr<CanopenRobot> openMaster(const CanopenRobotConfig& m) { return openCanopenRobot("vcan0", m); }

// configure() until the drives' process answers (it may still be starting), then activate().
bool startMaster(CanopenRobot& robot, std::string& why) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    if (robot.configure() == BackendStatus::Ok) {
      if (robot.activate() == BackendStatus::Ok) return true;
      why = robot.lastError();
      return false;
    }
    why = robot.lastError();
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  return false;
}

session::JointCommand holdPose(const session::JointState& js, const Vec3& q0) {
  const model::DeviceConfig dev = model::defaultDeviceConfig();
  session::JointCommand c;
  c.brake_engaged = {false, false, false};
  const Vec3 kp(200.0, 100.0, 20.0), kd(20.0, 10.0, 1.0);
  c.torque_Nm = model::gravityVector(dev.geometry, dev.chi, js.q_rad) + kp.cwiseProduct(q0 - js.q_rad) -
                kd.cwiseProduct(js.dq_radps);
  return c;
}

// Real-time cycles at the period on CLOCK_MONOTONIC; stops early when done() says so.
template <class Done>
int runCycles(CanopenRobot& robot, int max_cycles, session::JointState& js, Vec3& q0, Done&& done) {
  std::int64_t next = can::monotonicNowNs();
  int k = 0;
  for (; k < max_cycles; ++k) {
    (void)robot.read(js);
    if (k == 0) q0 = js.q_rad;
    if (done()) break;
    (void)robot.write(holdPose(js, q0));
    next += kPeriodNs;
    const std::int64_t wait = next - can::monotonicNowNs();
    if (wait > 0) std::this_thread::sleep_for(std::chrono::nanoseconds(wait));
  }
  return k;
}

bool allStopped(const CanopenRobot& robot) {
  for (int j = 0; j < 3; ++j) {
    const DriveState s = robot.exchange().tracker(j).state();
    if (s != DriveState::QuickStopActive && s != DriveState::SwitchOnDisabled && s != DriveState::Fault) return false;
  }
  return true;
}

struct ProcessCase {
  const char* command;
  std::vector<SafeStopCause> causes;
  bool bus_alive = true;  // the drives still take the master's RPDOs (zero torque) after the failure
};

class VcanDrivesProcess : public ::testing::TestWithParam<ProcessCase> {};

TEST_P(VcanDrivesProcess, InjectedFailureEndsInTheSafeStop) {
  ULEL_REQUIRE_VCAN_AND_ULEL();
  const ProcessCase c = GetParam();
  Child drives = spawnDrives(std::string("inject-") + c.command);
  auto robot = openMaster(masterConfig());
  std::string why;
  ASSERT_TRUE(startMaster(*robot, why)) << why << "\n" << drives.output();
  session::JointState js;
  Vec3 q0 = Vec3::Zero();
  const auto enabled = [&] {
    for (int j = 0; j < 3; ++j) {
      if (robot->exchange().tracker(j).state() != DriveState::OperationEnabled) return false;
    }
    return true;
  };
  runCycles(*robot, 1000, js, q0, enabled);
  ASSERT_TRUE(enabled()) << "the drives did not reach Operation enabled\n" << drives.output();
  ASSERT_FALSE(robot->safeStop().active()) << robot->lastError();

  const std::size_t mark = drives.output().size();
  drives.command(c.command);
  // The master keeps cycling (and sending its heartbeat) while the drives' process takes the command: a
  // master that paused here would have the drives' own heartbeat consumer (0x1016) expire in the VM.
  const auto injected_by = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  int polls = 0;
  runCycles(*robot, 1'000'000, js, q0, [&] {
    if (++polls % 5 != 0) return std::chrono::steady_clock::now() > injected_by;
    const std::string o = drives.output();
    return (o.size() > mark && o.find("injected", mark) != std::string::npos) ||
           std::chrono::steady_clock::now() > injected_by;
  });
  ASSERT_NE(drives.output().find("injected", mark), std::string::npos) << drives.output();
  // Bounded by wall time, not by a cycle count: the VM runs the drives' process at its own pace (heartbeats
  // every kHeartbeatMs of its clock), and the master's consumer needs kDriveConsumerMs of cycles after the last.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const int k = runCycles(*robot, 1'000'000, js, q0,
                          [&] { return robot->safeStop().active() || std::chrono::steady_clock::now() > deadline; });
  ASSERT_TRUE(robot->safeStop().active()) << "no safe stop after " << k << " cycles (60 s)\n" << drives.output();
  EXPECT_NE(std::find(c.causes.begin(), c.causes.end(), robot->safeStop().cause), c.causes.end())
      << toString(robot->safeStop().cause);
  std::cout << "[          ] " << c.command << ": " << robot->lastError() << " after " << k << " cycles\n";
  EXPECT_FALSE(js.healthy());

  // The master keeps cycling (quick stop, zero torque) until the drives report the stop, or the drives stop on
  // their own (0x6007) when they are off the bus; then their own report.
  runCycles(*robot, 300, js, q0, [&] { return allStopped(*robot); });
  std::this_thread::sleep_for(std::chrono::milliseconds(3 * kDriveConsumerMs));
  const std::size_t mark2 = drives.output().size();
  drives.command("status");
  ASSERT_TRUE(drives.waitFor("node 3:", mark2, 20.0)) << drives.output();
  const std::string status = drives.output().substr(mark2);
  std::cout << status;
  std::istringstream lines(status);
  std::string line;
  int checked = 0;
  while (std::getline(lines, line) && checked < 3) {
    if (line.rfind("node ", 0) != 0) continue;
    ++checked;
    const bool stopped = line.find("quick stop active") != std::string::npos ||
                         line.find("switch on disabled") != std::string::npos ||
                         line.find(", fault,") != std::string::npos;
    EXPECT_TRUE(stopped) << line;
    EXPECT_NE(line.find("brake engaged"), std::string::npos) << line;
    if (c.bus_alive) {
      EXPECT_NE(line.find("set-point 0"), std::string::npos) << line;
    }
  }
  EXPECT_EQ(checked, 3) << status;
}

INSTANTIATE_TEST_SUITE_P(Failures, VcanDrivesProcess,
                         ::testing::Values(ProcessCase{"heartbeat-loss:2", {SafeStopCause::CommTimeout}},
                                           ProcessCase{"emcy:2", {SafeStopCause::Emcy}},
                                           ProcessCase{"fault:2", {SafeStopCause::Emcy, SafeStopCause::DriveFault}},
                                           ProcessCase{"bus-off", {SafeStopCause::BusOff}, false},
                                           ProcessCase{"tpdo-missing:3", {SafeStopCause::CommTimeout}},
                                           ProcessCase{"tx-stall", {SafeStopCause::CommTimeout}, false}),
                         [](const ::testing::TestParamInfo<ProcessCase>& i) {
                           std::string n = i.param.command;
                           std::erase_if(n, [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); });
                           return n;
                         });

TEST(VcanDrivesProcessKill, SigkillOfTheMasterQuickStopsTheDrivesWithinTheirHeartbeatTimeout) {
  ULEL_REQUIRE_VCAN_AND_ULEL();
  Child drives = spawnDrives("sigkill");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t master = ::fork();
  if (master == 0) {  // the master: start the drives, release the brakes, then cycle until killed
    ::close(ready[0]);
    auto robot = openMaster(masterConfig());
    std::string why;
    if (!startMaster(*robot, why)) ::_exit(3);
    session::JointState js;
    Vec3 q0 = Vec3::Zero();
    bool told = false;
    for (;;) {
      runCycles(*robot, 10, js, q0, [] { return false; });
      bool enabled = true;
      for (int j = 0; j < 3; ++j)
        enabled = enabled && robot->exchange().tracker(j).state() == DriveState::OperationEnabled;
      if (enabled && !told) {
        (void)!::write(ready[1], "1", 1);
        told = true;
      }
    }
  }
  ::close(ready[1]);
  char b = 0;
  const bool master_ready = ::read(ready[0], &b, 1) == 1;
  ::close(ready[0]);
  if (!master_ready) {
    ::kill(master, SIGKILL);
    ::waitpid(master, nullptr, 0);
    FAIL() << "the master never enabled the drives\n" << drives.output();
  }
  // Listen for the drives' EMCYs, then kill the master.
  can::OpenOptions o;
  o.cob_ids = {canopen::emcyCobId(1), canopen::emcyCobId(2), canopen::emcyCobId(3)};
  auto listen = can::SocketCanTransport::open("vcan0", o);
  const std::int64_t killed_ns = can::monotonicNowNs();
  ASSERT_EQ(::kill(master, SIGKILL), 0);
  ::waitpid(master, nullptr, 0);
  std::array<std::int64_t, 3> emcy_ns{0, 0, 0};
  can::RxFrame rx;
  const std::int64_t deadline = killed_ns + 30'000'000'000;
  while (can::monotonicNowNs() < deadline && (emcy_ns[0] == 0 || emcy_ns[1] == 0 || emcy_ns[2] == 0)) {
    if (listen.receive(rx, 100'000'000) != can::RxStatus::Frame) continue;
    const auto e = canopen::decodeEmcy(rx.frame);
    if (e && e->error_code == canopen::kHeartbeatConsumerError && e->node >= 1 && e->node <= 3)
      emcy_ns[e->node - 1] = rx.rx_time_mono_ns;
  }
  for (int j = 0; j < 3; ++j) {
    ASSERT_NE(emcy_ns[j], 0) << "node " << j + 1 << " sent no heartbeat-consumer EMCY\n" << drives.output();
    const double after_ms = 1e-6 * static_cast<double>(emcy_ns[j] - killed_ns);
    std::cout << "[          ] node " << j + 1 << ": EMCY 0x8130 " << after_ms
              << " ms after SIGKILL (0x1016: " << kDriveConsumerMs << " ms)\n";
    // Not before the consumer time less the master's last heartbeat period; within it plus the VM's slack.
    EXPECT_GE(after_ms, kDriveConsumerMs - kHeartbeatMs - 20);
    EXPECT_LE(after_ms, kDriveConsumerMs + 2000.0);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const std::size_t mark = drives.output().size();
  drives.command("status");
  ASSERT_TRUE(drives.waitFor("node 3:", mark, 20.0)) << drives.output();
  const std::string status = drives.output().substr(mark);
  std::cout << status;
  for (const char* node : {"node 1:", "node 2:", "node 3:"}) {
    const auto at = status.find(node);
    ASSERT_NE(at, std::string::npos) << status;
    const std::string line = status.substr(at, status.find('\n', at) - at);
    EXPECT_TRUE(line.find("quick stop active") != std::string::npos ||
                line.find("switch on disabled") != std::string::npos)
        << line;
    EXPECT_NE(line.find("brake engaged"), std::string::npos) << line;
  }
}

// candump -L lines: "(1700000000.123456) vcan0 080#" -> (time s, COB-ID, bytes).
struct Logged {
  double t_s;
  std::uint32_t id;
  int bytes;
};
std::vector<Logged> parseCandump(const std::string& text) {
  std::vector<Logged> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    double t = 0;
    char ifname[32] = {};
    char frame[64] = {};
    if (std::sscanf(line.c_str(), "(%lf) %31s %63s", &t, ifname, frame) != 3) continue;
    const std::string f = frame;
    const auto hash = f.find('#');
    if (hash == std::string::npos || hash > 3) continue;  // standard 11-bit data frames only
    out.push_back({t, static_cast<std::uint32_t>(std::stoul(f.substr(0, hash), nullptr, 16)),
                   static_cast<int>((f.size() - hash - 1) / 2)});
  }
  return out;
}

TEST(VcanDrivesProcessBus, CandumpFrameCountsMatchTheBusLoadAndSyncJitterIsRecorded) {
  ULEL_REQUIRE_VCAN_AND_ULEL();
  if (::access("/usr/bin/candump", X_OK) != 0) GTEST_SKIP() << "no candump (can-utils)";
  Child drives = spawnDrives("candump");
  const CanopenRobotConfig m = masterConfig();
  auto robot = openMaster(m);
  std::string why;
  ASSERT_TRUE(startMaster(*robot, why)) << why << "\n" << drives.output();
  Child dump({"/usr/bin/candump", "-L", "vcan0"}, tempPath("ulel-candump"));
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));  // candump is listening
  session::JointState js;
  Vec3 q0 = Vec3::Zero();
  const auto wall = [] {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  };
  runCycles(*robot, 20, js, q0, [] { return false; });
  const double t0 = wall();
  constexpr int kCycles = 300;
  runCycles(*robot, kCycles, js, q0, [] { return false; });
  const double t1 = wall();
  runCycles(*robot, 20, js, q0, [] { return false; });
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  dump.stop(SIGINT);
  const auto frames = parseCandump(dump.output());
  ASSERT_FALSE(frames.empty()) << dump.output();

  std::map<std::string, int> count;
  double bits = 0;
  std::vector<double> sync_t;
  for (const auto& f : frames) {
    if (f.t_s < t0 || f.t_s >= t1) continue;
    bits += canopen::worstCaseFrameBits(f.bytes);
    if (f.id == canopen::kSyncCobId) {
      ++count["sync"];
      sync_t.push_back(f.t_s);
    } else if (f.id >= 0x181 && f.id <= 0x183) {
      ++count["tpdo"];
    } else if (f.id >= 0x201 && f.id <= 0x203) {
      ++count["rpdo"];
    } else if (f.id >= 0x701 && f.id <= 0x77F) {
      ++count["heartbeat"];
    } else {
      ++count["other"];
    }
  }
  const double window_s = t1 - t0;
  const double periods = window_s / (1e-9 * kPeriodNs);
  canopen::BusLoadConfig lc;
  lc.period_s = m.period_s;
  lc.heartbeat_period_s = 1e-3 * kHeartbeatMs;
  const canopen::BusLoad expected = canopen::computeBusLoad(lc);
  const double measured_load = bits / window_s / lc.bitrate_bps;
  std::cout << "[          ] candump over " << window_s << " s (" << periods << " periods): " << count["sync"]
            << " SYNC, " << count["rpdo"] << " RPDO, " << count["tpdo"] << " TPDO, " << count["heartbeat"]
            << " heartbeats, " << count["other"] << " other; worst-case load " << 100.0 * measured_load
            << " % at the SYNC rate candump saw (computed at the nominal 10 ms: " << 100.0 * expected.load << " %)\n";
  // The frames on the wire are the ones the computation counts: per SYNC 3 RPDOs and 3 TPDOs, the
  // heartbeats at their periods (the master's every kHeartbeatMs / period cycles), nothing else, and their
  // worst-case bits add up to the computed cycle bits per SYNC plus the heartbeat bits. (The master's pacing
  // in the VM is not the product's: the SYNC rate is what candump saw, printed above.)
  const double syncs = count["sync"];
  EXPECT_GE(syncs, kCycles - 2);
  EXPECT_LE(syncs, kCycles + 2);
  EXPECT_NEAR(count["rpdo"], 3 * syncs, 3);
  EXPECT_NEAR(count["tpdo"], 3 * syncs, 0.05 * 3 * syncs + 3);
  const double master_heartbeats = syncs / (kHeartbeatMs / (1e-6 * kPeriodNs));
  const double heartbeats = master_heartbeats + 3 * window_s / lc.heartbeat_period_s;
  // A producer's timer restarts when it fires, so a late poll (the VM) stretches its period, never shortens it.
  EXPECT_LE(count["heartbeat"], 1.1 * heartbeats + 4);
  EXPECT_GE(count["heartbeat"], 0.5 * heartbeats);
  EXPECT_EQ(count["other"], 0);
  const double predicted_bits = expected.cycle_bits * syncs + count["heartbeat"] * canopen::worstCaseFrameBits(1);
  EXPECT_NEAR(bits, predicted_bits, 0.03 * predicted_bits)
      << "candump's frames do not have the sizes the bus-load computation assumes";

  // The SYNC period as the bus saw it (recorded, not asserted: the VM's timing is not the product's).
  std::vector<double> period_ms, jitter_ms;
  for (std::size_t i = 1; i < sync_t.size(); ++i) {
    period_ms.push_back(1e3 * (sync_t[i] - sync_t[i - 1]));
    jitter_ms.push_back(std::abs(period_ms.back() - 1e-6 * kPeriodNs));
  }
  ASSERT_GT(period_ms.size(), 10u);
  std::sort(period_ms.begin(), period_ms.end());
  std::sort(jitter_ms.begin(), jitter_ms.end());
  const double median = period_ms[period_ms.size() / 2];
  const double p99 = jitter_ms[std::min(jitter_ms.size() - 1, jitter_ms.size() * 99 / 100)];
  std::cout << "[          ] SYNC period median " << median << " ms, p99 jitter " << p99 << " ms (" << period_ms.size()
            << " intervals at a 10 ms period)\n";
  RecordProperty("sync_period_median_ms", std::to_string(median));
  RecordProperty("sync_jitter_p99_ms", std::to_string(p99));
}

}  // namespace
}  // namespace ulel::hardware
