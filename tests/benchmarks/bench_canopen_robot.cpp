// The CANopen master's whole cycle as the engine calls it: CanopenRobot::read() (receive and decode the
// 3 TPDOs, the CiA 402 and heartbeat checks, the joint state) + write() (3 RPDOs, the SYNC, every 20th
// cycle the master's heartbeat), on one end of a socketpair with the simulated drives (SimulatedDrives)
// on the other. Only read() + write() are timed (manual time); the drives' answer between the cycles is
// not. Baseline in the same run: the same socket traffic without the master (4 frames sent, 3 received,
// raw SocketCanTransport calls), which is what the kernel costs.
#include <benchmark/benchmark.h>
#include <sys/socket.h>

#include <chrono>
#include <memory>

#include "ulel/hardware/canopen_robot.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"

namespace {

using namespace ulel;
using namespace ulel::hardware;

double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

void BM_Baseline_Socketpair4Send3Receive(benchmark::State& state) {
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds) != 0) {
    state.SkipWithError("socketpair");
    return;
  }
  auto a = can::SocketCanTransport::adopt(fds[0]);
  auto b = can::SocketCanTransport::adopt(fds[1]);
  can_frame f{};
  f.can_id = 0x201;
  f.len = 4;
  can::RxFrame rx;
  for (auto _ : state) {
    for (int i = 0; i < 3; ++i) (void)b.send(f);  // the drives' TPDOs (not timed below: same as the robot's)
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 3; ++i) (void)a.receive(rx, 0);
    for (int i = 0; i < 4; ++i) (void)a.send(f);
    const auto t1 = std::chrono::steady_clock::now();
    state.SetIterationTime(seconds(t0, t1));
    for (int i = 0; i < 4; ++i) (void)b.receive(rx, 0);
  }
}
BENCHMARK(BM_Baseline_Socketpair4Send3Receive)->UseManualTime();

void BM_CanopenRobotReadWrite(benchmark::State& state) {
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds) != 0) {
    state.SkipWithError("socketpair");
    return;
  }
  canopen_sim::SimulatedDrives drives(can::SocketCanTransport::adopt(fds[1]), {}, can::monotonicNowNs());
  CanopenRobot robot(can::SocketCanTransport::adopt(fds[0]), CanopenRobotConfig{});
  drives.start();
  if (robot.configure() != session::BackendStatus::Ok || robot.activate() != session::BackendStatus::Ok) {
    drives.stop();
    state.SkipWithError(robot.lastError());
    return;
  }
  drives.stop();
  std::int64_t t = drives.now();
  (void)drives.poll(t);
  session::JointState js;
  session::JointCommand cmd;
  cmd.brake_engaged = {false, false, false};
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const session::BackendStatus r = robot.read(js);
    cmd.torque_Nm = js.q_rad * 0.0;  // zero torque, brakes released: Operation enabled after a few cycles
    const session::BackendStatus w = robot.write(cmd);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(w);
    state.SetIterationTime(seconds(t0, t1));
    t += 1'000'000;
    (void)drives.poll(t);  // the drives at the next SYNC: their TPDOs wait for the next read()
  }
  if (robot.missedCycles() != 0) state.SkipWithError("the master missed cycles: the drives did not answer");
  state.counters["missed"] = static_cast<double>(robot.missedCycles());
}
BENCHMARK(BM_CanopenRobotReadWrite)->UseManualTime();

}  // namespace
