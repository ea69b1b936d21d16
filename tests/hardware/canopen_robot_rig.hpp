#pragma once
// The CANopen master (CanopenRobot) and the simulated drives on one socketpair:
// start-up with the drives in their thread (real time), then lockstep cycles
// (master read, a control law, master write, the drives at the next SYNC).
#include <gtest/gtest.h>
#include <sys/socket.h>

#include <memory>

#include "ulel/hardware/canopen_robot.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"

namespace ulel::hardware::test {

inline const Vec3 kQ0(0.3, 1.0, 0.0);

struct Rig {
  explicit Rig(CanopenRobotConfig master = {}, canopen_sim::SimulatedDrivesConfig drives_config = {}) {
    int fds[2];
    EXPECT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0);
    drives_config.q0_rad = kQ0;
    drives = std::make_unique<canopen_sim::SimulatedDrives>(can::SocketCanTransport::adopt(fds[1]), drives_config,
                                                            can::monotonicNowNs());
    robot = std::make_unique<CanopenRobot>(can::SocketCanTransport::adopt(fds[0]), master);
  }
  // configure() + activate() with the drives in their thread, then lockstep from the drives' clock.
  void startUp() {
    drives->start();
    ASSERT_EQ(robot->configure(), session::BackendStatus::Ok) << robot->lastError();
    ASSERT_EQ(robot->activate(), session::BackendStatus::Ok) << robot->lastError();
    drives->stop();
    t_ns = drives->now();
    (void)drives->poll(t_ns);
  }
  // One lockstep cycle: master read, the law, master write, the drives at the next SYNC.
  template <class Law>
  session::BackendStatus cycle(Law&& law, session::JointState& js) {
    const session::BackendStatus r = robot->read(js);
    session::JointCommand cmd = law(js);
    EXPECT_EQ(robot->write(cmd), session::BackendStatus::Ok);
    t_ns += 1'000'000;
    (void)drives->poll(t_ns);
    return r;
  }
  std::unique_ptr<canopen_sim::SimulatedDrives> drives;
  std::unique_ptr<CanopenRobot> robot;
  std::int64_t t_ns = 0;
};

}  // namespace ulel::hardware::test
