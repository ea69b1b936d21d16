// The master's referencing (CanopenRobot::referenceAtConfirmedPose, canopen/homing.hpp) against the simulated
// drives over a socketpair: incremental encoders start unreferenced with an arbitrary count, the confirmation
// of the reference pose homes them (method 37) so that they read the reference angles, the reference survives
// a new master's start-up while the drives stay powered, a drive's reboot clears it, a homing error is named.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <memory>
#include <string>

#include "canopen_robot_rig.hpp"
#include "ulel/hardware/canopen/nmt.hpp"
#include "ulel/hardware/canopen_robot.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"

namespace ulel::hardware {
namespace {

using session::BackendState;
using session::BackendStatus;
using test::kQ0;

constexpr std::int32_t kPowerOnCount = 1'000'000;  // ~1.5 rad at the shoulder (251.3:1, 16384 counts per rev)

struct Bus {
  Bus() {
    EXPECT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0);
    canopen_sim::SimulatedDrivesConfig dc;
    dc.q0_rad = kQ0;
    dc.power_on_count_inc = {kPowerOnCount, -kPowerOnCount, kPowerOnCount};
    drives = std::make_unique<canopen_sim::SimulatedDrives>(can::SocketCanTransport::adopt(fds[1]), dc,
                                                            can::monotonicNowNs());
    drives->start();
  }
  ~Bus() {
    drives->stop();
    ::close(fds[0]);
  }
  /// A master on (a duplicate of) the master's end: a later master finds the same drives.
  std::unique_ptr<CanopenRobot> master(const CanopenRobotConfig& c = {}) {
    return std::make_unique<CanopenRobot>(can::SocketCanTransport::adopt(::dup(fds[0])), c);
  }
  int fds[2]{-1, -1};
  std::unique_ptr<canopen_sim::SimulatedDrives> drives;
};

session::JointState readActive(CanopenRobot& r) {
  session::JointState js;
  for (int k = 0; k < 5; ++k) {  // the drives run in their thread: a few cycles until the samples are in
    (void)r.read(js);
    EXPECT_EQ(r.write(session::JointCommand{}), BackendStatus::Ok);
    ::usleep(2000);
  }
  (void)r.read(js);
  return js;
}

TEST(CanopenRobotReferencing, ConfirmedPoseReferencesTheDrivesAndTheyReadTheReferenceAngles) {
  Bus bus;
  auto robot = bus.master();
  ASSERT_EQ(robot->configure(), BackendStatus::Ok) << robot->lastError();
  for (int j = 0; j < kJoints; ++j) EXPECT_FALSE(robot->positionReferenced(j)) << j;
  // Unreferenced: the cyclic exchange says so, and the count is the power-on one (far from the true pose).
  {
    ASSERT_EQ(robot->activate(), BackendStatus::Ok) << robot->lastError();
    const session::JointState js = readActive(*robot);
    for (int j = 0; j < kJoints; ++j) EXPECT_FALSE(js.joints[static_cast<std::size_t>(j)].position_referenced);
    EXPECT_GT(std::fabs(js.q_rad[0] - kQ0[0]), 0.5);
    ASSERT_EQ(robot->deactivate(), BackendStatus::Ok) << robot->lastError();
  }
  ASSERT_EQ(robot->referenceAtConfirmedPose(), BackendStatus::Ok) << robot->lastError();
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_TRUE(robot->positionReferenced(j)) << j;
    EXPECT_TRUE(bus.drives->referenced(j)) << j;
    // maxon's EPOS4 objects: the home position (0x30B0) holds the reference angle in increments, the home offset
    // move distance (0x30B1) is 0: nothing moved.
    const auto& od = bus.drives->dictionary(j);
    EXPECT_EQ(static_cast<std::int32_t>(od.number(0x30B0, 0).value_or(0)),
              bus.drives->scaling()[static_cast<std::size_t>(j)].positionToIncrements(kQ0[j]))
        << j;
    EXPECT_EQ(od.number(0x30B1, 0).value_or(1), 0u) << j;
    // Back in the profile's cyclic mode (CST), disabled.
    EXPECT_EQ(bus.drives->dictionary(j).number(0x6061, 0).value_or(0), 10u) << j;
    EXPECT_EQ(bus.drives->cia402State(j), session::DriveState::SwitchOnDisabled) << j;
  }
  ASSERT_EQ(robot->activate(), BackendStatus::Ok) << robot->lastError();
  const session::JointState js = readActive(*robot);
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_TRUE(js.joints[static_cast<std::size_t>(j)].position_referenced) << j;
    EXPECT_NEAR(js.q_rad[j], kQ0[j], 2e-3) << j;  // the arm is at the reference pose (the default, kQ0)
  }
  ASSERT_EQ(robot->deactivate(), BackendStatus::Ok);
  robot.reset();

  // A new master (the next session) finds the powered drives still referenced (0x2FF0), reading the same pose.
  auto next = bus.master();
  ASSERT_EQ(next->configure(), BackendStatus::Ok) << next->lastError();
  for (int j = 0; j < kJoints; ++j) EXPECT_TRUE(next->positionReferenced(j)) << j;
  ASSERT_EQ(next->activate(), BackendStatus::Ok) << next->lastError();
  const session::JointState again = readActive(*next);
  for (int j = 0; j < kJoints; ++j) EXPECT_NEAR(again.q_rad[j], kQ0[j], 2e-3) << j;

  // The elbow drive reboots (reset node): its boot-up clears its reference at the master, and in the drive.
  auto side = can::SocketCanTransport::adopt(::dup(bus.fds[0]));
  ASSERT_EQ(side.send(canopen::nmtFrame(canopen::NmtCommand::ResetNode, 2)), can::SendStatus::Ok);
  ::usleep(20'000);
  const session::JointState after = readActive(*next);
  EXPECT_FALSE(next->positionReferenced(1));
  EXPECT_FALSE(after.joints[1].position_referenced);
  EXPECT_TRUE(after.joints[0].position_referenced);
  EXPECT_FALSE(bus.drives->referenced(1));
}

TEST(CanopenRobotReferencing, AHomingErrorIsNamedAndLeavesTheDrivesUnreferencedAndDisabled) {
  Bus bus;
  bus.drives->setHomingError(2, true);
  auto robot = bus.master();
  ASSERT_EQ(robot->configure(), BackendStatus::Ok) << robot->lastError();
  EXPECT_EQ(robot->referenceAtConfirmedPose(), BackendStatus::Error);
  const std::string e = robot->lastError();
  EXPECT_NE(e.find("homing error"), std::string::npos) << e;
  EXPECT_NE(e.find("node 3"), std::string::npos) << e;
  EXPECT_EQ(robot->state(), BackendState::Inactive);
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_FALSE(robot->positionReferenced(j)) << j;
    EXPECT_EQ(bus.drives->cia402State(j), session::DriveState::SwitchOnDisabled) << j;
    EXPECT_EQ(bus.drives->dictionary(j).number(0x6061, 0).value_or(0), 10u) << j;
  }
  // Not in Inactive: refused, nothing done.
  auto fresh = bus.master();
  EXPECT_EQ(fresh->referenceAtConfirmedPose(), BackendStatus::NotActive);
}

TEST(CanopenRobotReferencing, AReferencePoseOutsideTheJointRangeIsRefusedNamingIt) {
  int fds[2];
  ASSERT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0);
  CanopenRobotConfig c;
  c.reference_pose_rad[1] = 3.0;  // beyond the elbow's q_max
  try {
    CanopenRobot r(can::SocketCanTransport::adopt(fds[0]), c);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reference_pose_rad[1]"), std::string::npos) << e.what();
  }
  ::close(fds[1]);
}

}  // namespace
}  // namespace ulel::hardware
