// Conformance of the simulated EPOS2 drives (maxon current mode), independent of
// the master: hand-built frames in, hand computations from the device data
// (thesis eq. 4.30, i = tau / (N K_c)) against what the drives answer; then the
// master (CanopenRobot, profile epos2) against them over a socketpair.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "canopen_robot_rig.hpp"
#include "sim_drives_bench.hpp"
#include "ulel/hardware/canopen/drive_profile.hpp"
#include "ulel/hardware/canopen/sdo_abort.hpp"

namespace ulel::hardware::canopen_sim {
namespace {

using canopen::DriveProfile;
using session::DriveState;
using test::Bench;
using test::le16;
using test::le32;

SimulatedDrivesConfig epos2Config() {
  SimulatedDrivesConfig c;
  c.profiles = {DriveProfile::Epos2Current, DriveProfile::Epos2Current, DriveProfile::Epos2Current};
  c.plant.current_loop_time_constant_s = 0.0;
  return c;
}

std::uint32_t abortOf(Bench& b, std::uint8_t node, std::uint16_t index) {
  const can_frame r =
      b.sdo(node, {0x40, static_cast<std::uint8_t>(index), static_cast<std::uint8_t>(index >> 8), 0, 0, 0, 0, 0});
  return r.data[0] == 0x80 ? le32(r, 4) : 0;
}

// RPDO1 = 0x6040 | 0x2030, TPDO1 = 0x6041 | 0x6064 | 0x6078, synchronous; mode -3.
void configureCurrentMode(Bench& b, std::uint8_t node) {
  ASSERT_EQ(b.download(node, 0x1400, 1, 0x80000200U + node, 4), 0u);
  ASSERT_EQ(b.download(node, 0x1400, 2, 1, 1), 0u);
  ASSERT_EQ(b.download(node, 0x1600, 0, 0, 1), 0u);
  ASSERT_EQ(b.download(node, 0x1600, 1, 0x60400010, 4), 0u);
  ASSERT_EQ(b.download(node, 0x1600, 2, 0x20300010, 4), 0u);
  ASSERT_EQ(b.download(node, 0x1600, 0, 2, 1), 0u);
  ASSERT_EQ(b.download(node, 0x1400, 1, 0x200U + node, 4), 0u);
  ASSERT_EQ(b.download(node, 0x1800, 1, 0x80000180U + node, 4), 0u);
  ASSERT_EQ(b.download(node, 0x1800, 2, 1, 1), 0u);
  ASSERT_EQ(b.download(node, 0x1A00, 0, 0, 1), 0u);
  ASSERT_EQ(b.download(node, 0x1A00, 1, 0x60410010, 4), 0u);
  ASSERT_EQ(b.download(node, 0x1A00, 2, 0x60640020, 4), 0u);
  ASSERT_EQ(b.download(node, 0x1A00, 3, 0x60780010, 4), 0u);
  ASSERT_EQ(b.download(node, 0x1A00, 0, 3, 1), 0u);
  ASSERT_EQ(b.download(node, 0x1800, 1, 0x180U + node, 4), 0u);
  ASSERT_EQ(b.download(node, 0x6060, 0, 0xFD, 1), 0u);  // -3: current mode
}

TEST(SimulatedEpos2, ObjectDictionaryHasCurrentModeAndNoRatedTorque) {
  Bench b(epos2Config());
  (void)b.drain();
  EXPECT_EQ(b.upload(2, 0x1018, 2), kEpos2ProductCode);
  EXPECT_EQ(b.upload(2, 0x1000, 0), 0x00020192u);  // still a CiA 402 servo drive
  EXPECT_EQ(abortOf(b, 2, 0x6076), canopen::sdo_abort::kObjectDoesNotExist) << "an EPOS2 has no 0x6076";
  EXPECT_EQ(abortOf(b, 2, 0x6071), canopen::sdo_abort::kObjectDoesNotExist);
  EXPECT_EQ(b.download(2, 0x6060, 0, 10, 1), canopen::sdo_abort::kInvalidValue) << "no CST on an EPOS2";
  EXPECT_EQ(b.download(2, 0x6060, 0, 0xFD, 1), 0u);
  EXPECT_EQ(b.upload(2, 0x6061, 0) & 0xFF, 0xFDu);
  // Continuous / output current limits (0x6410:01/02, mA): the joint's nominal and peak torque by eq. 4.30.
  const model::JointSpec elbow = model::defaultDeviceConfig().joints[1];
  EXPECT_EQ(b.upload(2, 0x6410, 1) & 0xFFFF,
            static_cast<std::uint32_t>(
                std::lround(1e3 * elbow.nominal_torque_Nm / (elbow.transmission_ratio * elbow.torque_constant_NmpA))));
  // 0x6071 cannot be mapped (the object is absent); 0x2030 can.
  ASSERT_EQ(b.download(2, 0x1400, 1, 0x80000202U, 4), 0u);
  ASSERT_EQ(b.download(2, 0x1600, 0, 0, 1), 0u);
  EXPECT_EQ(b.download(2, 0x1600, 2, 0x60710010, 4), canopen::sdo_abort::kCannotBeMapped);
  EXPECT_EQ(b.download(2, 0x1600, 2, 0x20300010, 4), 0u);
}

TEST(SimulatedEpos2, CurrentSetpointInMilliampsGivesTheJointTorqueOfEq430) {
  Bench b(epos2Config());
  (void)b.drain();
  for (std::uint8_t n = 1; n <= 3; ++n) configureCurrentMode(b, n);
  (void)b.exchange(can_test::frame(0x000, {0x01, 0x00}));
  for (const int cw : {0x0006, 0x0007, 0x000F}) (void)b.cycle(static_cast<std::uint16_t>(cw));
  ASSERT_EQ(b.drives->cia402State(2), DriveState::OperationEnabled);
  (void)b.cycle(0x000F, {0, 0, 1500});
  // 1500 mA at the wrist: tau = 1.5 A x K_c x N, by hand from the device data.
  const model::JointSpec wrist = model::defaultDeviceConfig().joints[2];
  EXPECT_NEAR(b.drives->appliedTorqueNm(2), 1.5 * wrist.torque_constant_NmpA * wrist.transmission_ratio, 1e-9);
  EXPECT_EQ(b.drives->targetTorquePermille(2), 1500) << "the set-point read back is 0x2030";
  // The current actual (0x6078) of the next TPDO reports the delivered current, mA.
  const auto g = b.cycle(0x000F, {0, 0, 1500});
  const can_frame* t3 = Bench::find(g, 0x183U);
  ASSERT_NE(t3, nullptr);
  EXPECT_EQ(static_cast<std::int16_t>(le16(*t3, 6)), 1500);
}

TEST(CanopenRobotEpos2, MasterInCurrentModeConfiguresTheDrivesAndFollowsTheLaw) {
  CanopenRobotConfig m;
  m.profiles = {DriveProfile::Epos2Current, DriveProfile::Epos2Current, DriveProfile::Epos4Cst};
  SimulatedDrivesConfig d;
  d.profiles = m.profiles;
  hardware::test::Rig rig(m, d);
  rig.startUp();
  EXPECT_EQ(rig.drives->dictionary(0).number(0x6060, 0), 0xFDu);
  EXPECT_EQ(rig.drives->dictionary(2).number(0x6060, 0), 10u);
  EXPECT_EQ(rig.drives->dictionary(1).number(0x1600, 2), 0x20300010u);
  EXPECT_EQ(rig.drives->dictionary(1).number(0x1A00, 3), 0x60780010u);
  session::JointState js;
  const Vec3 tau(20.0, 10.0, 2.0);
  const auto law = [&](const session::JointState&) {
    session::JointCommand c;
    c.brake_engaged = {false, false, false};
    c.torque_Nm = tau;
    return c;
  };
  for (int k = 0; k < 10; ++k) ASSERT_EQ(rig.cycle(law, js), session::BackendStatus::Ok);
  const auto& dev = model::defaultDeviceConfig();
  for (int j = 0; j < 2; ++j) {  // EPOS2: 1 mA resolution
    const double per_mA = 1e-3 * dev.joints[j].torque_constant_NmpA * dev.joints[j].transmission_ratio;
    EXPECT_EQ(rig.drives->targetTorquePermille(j), std::lround(tau[j] / per_mA)) << j;
    EXPECT_NEAR(rig.drives->appliedTorqueNm(j), tau[j], 0.5 * per_mA) << j;
  }
  EXPECT_NEAR(rig.drives->appliedTorqueNm(2), tau[2], 0.01);  // EPOS4: one per mille of the rated torque
}

TEST(CanopenRobotEpos2, ADriveInTheWrongProfileIsNamed) {
  CanopenRobotConfig m;
  m.profiles = {DriveProfile::Epos4Cst, DriveProfile::Epos2Current, DriveProfile::Epos4Cst};
  hardware::test::Rig rig(m);  // the drives are all EPOS4
  rig.drives->start();
  EXPECT_EQ(rig.robot->configure(), session::BackendStatus::Error);
  rig.drives->stop();
  const std::string e = rig.robot->lastError();
  EXPECT_NE(e.find("node 2"), std::string::npos) << e;
  EXPECT_NE(e.find("profile epos2"), std::string::npos) << e;
}

}  // namespace
}  // namespace ulel::hardware::canopen_sim
