// Conformance of the simulated drives' CiA 402 homing mode (canopen/homing.hpp), independent of the
// master: hand-built SDO, RPDO and SYNC frames; the expected counts computed from the drive's scaling.
#include <gtest/gtest.h>

#include <cstdint>

#include "can_test_frames.hpp"
#include "sim_drives_bench.hpp"
#include "ulel/hardware/canopen_sim/failure_injection.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"

namespace ulel::hardware::canopen_sim {
namespace {

using can_test::frame;
using test::Bench;

constexpr std::int32_t kPowerOnCount = 123'456;  // an incremental encoder's arbitrary count at power-on

SimulatedDrivesConfig incremental() {
  SimulatedDrivesConfig c;
  c.power_on_count_inc = {kPowerOnCount, -kPowerOnCount, 7};
  return c;
}

constexpr std::uint16_t kEpos4HomePosition = 0x30B0;      // maxon EPOS4 "home position"
constexpr std::uint16_t kEpos4HomeMoveDistance = 0x30B1;  // maxon EPOS4 "home offset move distance"

std::int32_t position(const Bench& b, int drive) {
  return static_cast<std::int32_t>(b.drives->dictionary(drive).number(0x6064, 0).value_or(0));
}

// Drive 1 into homing mode, Operation enabled, with home offset `home` (the others stay disabled).
void enableHoming(Bench& b, std::int32_t home) {
  b.startCstDrives();
  ASSERT_EQ(b.download(1, kEpos4HomePosition, 0, static_cast<std::uint32_t>(home), 4), 0u);
  ASSERT_EQ(b.download(1, 0x6098, 0, 37, 1), 0u);
  ASSERT_EQ(b.download(1, 0x6060, 0, 6, 1), 0u);
  EXPECT_EQ(b.upload(1, 0x6061, 0), 6u);
  for (const int cw : {0x0006, 0x0007, 0x000F}) {
    b.send(b.rpdo(1, static_cast<std::uint16_t>(cw), 0));
    b.now += test::kMs;
    (void)b.exchange(frame(0x080, {}));
  }
  ASSERT_EQ(b.drives->cia402State(0), session::DriveState::OperationEnabled);
}

std::uint16_t statusword(const std::vector<can_frame>& fs) {
  const can_frame* t = Bench::find(fs, 0x181);
  EXPECT_NE(t, nullptr);
  return t == nullptr ? 0 : static_cast<std::uint16_t>(t->data[0] | (t->data[1] << 8));
}

std::vector<can_frame> syncWith(Bench& b, std::uint16_t cw) {
  b.send(b.rpdo(1, cw, 0));
  b.now += test::kMs;
  return b.exchange(frame(0x080, {}));
}

TEST(SimulatedDrivesHoming, PowerOnIsUnreferencedWithAnArbitraryCount) {
  Bench b(incremental());
  (void)b.drain();
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(b.drives->referenced(i));
  EXPECT_EQ(b.upload(1, kReferencedObject, 0), 0u);
  const auto& s = b.drives->scaling()[0];
  const std::int32_t absolute = s.positionToIncrements(b.drives->plant().measurement().q_rad[0]);
  EXPECT_EQ(position(b, 0), absolute + kPowerOnCount);
  // Only methods 37 and 35 (homing on the current position) exist; 0x6060 takes 6 (homing) besides 10.
  EXPECT_EQ(b.download(1, 0x6098, 0, 17, 1), 0x06090030u);
  EXPECT_EQ(b.download(1, 0x6098, 0, 35, 1), 0u);
  EXPECT_EQ(b.download(1, 0x6060, 0, 6, 1), 0u);
  EXPECT_EQ(b.download(1, 0x6060, 0, 7, 1), 0x06090030u);
  EXPECT_EQ(b.download(1, kReferencedObject, 0, 1, 1), 0x06010002u);  // read-only
}

TEST(SimulatedDrivesHoming, Method37MakesTheCurrentPositionReadTheHomeOffsetAndSetsBit12) {
  Bench b(incremental());
  (void)b.drain();
  const std::int32_t home = 54'321;
  enableHoming(b, home);
  // Bit 4 not yet set: no homing, bit 12 clear, still unreferenced.
  std::uint16_t sw = statusword(syncWith(b, 0x000F));
  EXPECT_EQ(sw & 0x3000, 0);
  EXPECT_FALSE(b.drives->referenced(0));
  // The rising edge of bit 4: homing attained (bit 12) and target reached (bit 10), no error (bit 13).
  const auto f = syncWith(b, 0x001F);
  sw = statusword(f);
  EXPECT_EQ(sw & 0x1000, 0x1000) << std::hex << sw;
  EXPECT_EQ(sw & 0x0400, 0x0400) << std::hex << sw;
  EXPECT_EQ(sw & 0x2000, 0) << std::hex << sw;
  EXPECT_TRUE(b.drives->referenced(0));
  EXPECT_FALSE(b.drives->referenced(1));  // per drive
  const can_frame* t = Bench::find(f, 0x181);
  ASSERT_NE(t, nullptr);
  const auto tpdo_position = static_cast<std::int32_t>(t->data[2] | (t->data[3] << 8) | (t->data[4] << 16) |
                                                       (static_cast<std::uint32_t>(t->data[5]) << 24));
  EXPECT_NEAR(tpdo_position, home, 2);  // the arm is held: it moved at most a count or two
  EXPECT_EQ(b.upload(1, kReferencedObject, 0), 1u);
  // Back to CST (disabled first): bits 12/13 are homing-mode bits only; the reference and the shift stay.
  (void)syncWith(b, 0x0000);
  ASSERT_EQ(b.download(1, 0x6060, 0, 10, 1), 0u);
  sw = statusword(syncWith(b, 0x0000));
  EXPECT_EQ(sw & 0x3000, 0);
  EXPECT_TRUE(b.drives->referenced(0));
  EXPECT_NEAR(position(b, 0), home, 2);
  // A communication reset keeps it (application state); reset node clears it, with the power-on count again.
  (void)b.exchange(frame(0x000, {0x82, 0x01}));
  EXPECT_TRUE(b.drives->referenced(0));
  EXPECT_EQ(b.upload(1, kReferencedObject, 0), 1u);
  (void)b.exchange(frame(0x000, {0x81, 0x01}));
  EXPECT_FALSE(b.drives->referenced(0));
  EXPECT_EQ(b.upload(1, kReferencedObject, 0), 0u);
  const auto& s = b.drives->scaling()[0];
  EXPECT_EQ(position(b, 0), s.positionToIncrements(b.drives->plant().measurement().q_rad[0]) + kPowerOnCount);
}

// maxon's home offset is a move after the home is found (0x30B1 "home offset move distance" on the EPOS4): these
// drives never move to a home, so a non-zero distance is a homing error, and the drive stays unreferenced.
TEST(SimulatedDrivesHoming, ANonZeroHomeMoveDistanceIsAHomingError) {
  Bench b(incremental());
  (void)b.drain();
  enableHoming(b, 1000);
  ASSERT_EQ(b.download(1, kEpos4HomeMoveDistance, 0, 500, 4), 0u);
  (void)syncWith(b, 0x000F);
  const std::uint16_t sw = statusword(syncWith(b, 0x001F));
  EXPECT_EQ(sw & 0x2000, 0x2000) << std::hex << sw;
  EXPECT_EQ(sw & 0x1000, 0) << std::hex << sw;
  EXPECT_FALSE(b.drives->referenced(0));
  // The EPOS2 profile has its own objects (0x2081 home position, 0x607C move distance); not the EPOS4's.
  EXPECT_EQ(b.download(1, 0x2081, 0, 1000, 4), 0x06020000u);  // "object does not exist in the dictionary"
}

TEST(SimulatedDrivesHoming, NoHomingOutsideOperationEnabledOrWithoutTheEdge) {
  Bench b(incremental());
  (void)b.drain();
  b.startCstDrives();
  ASSERT_EQ(b.download(1, 0x6060, 0, 6, 1), 0u);
  // Bit 4 in Switch on disabled / Switched on: ignored.
  for (const int cw : {0x0016, 0x0017}) (void)syncWith(b, static_cast<std::uint16_t>(cw));
  EXPECT_FALSE(b.drives->referenced(0));
  // Bit 4 already high when the drive reaches Operation enabled: no rising edge there, no homing.
  (void)syncWith(b, 0x001F);
  (void)syncWith(b, 0x001F);
  EXPECT_FALSE(b.drives->referenced(0));
  (void)syncWith(b, 0x000F);
  (void)syncWith(b, 0x001F);
  EXPECT_TRUE(b.drives->referenced(0));
}

TEST(SimulatedDrivesHoming, AnInjectedHomingErrorSetsBit13AndLeavesTheDriveUnreferenced) {
  Bench b(incremental());
  (void)b.drain();
  inject(*b.drives, parseFailure("homing-error:1", b.drives->config().nodes), b.now);
  enableHoming(b, 1000);
  const std::uint16_t sw = statusword(syncWith(b, 0x001F));
  EXPECT_EQ(sw & 0x2000, 0x2000) << std::hex << sw;
  EXPECT_EQ(sw & 0x1000, 0) << std::hex << sw;
  EXPECT_FALSE(b.drives->referenced(0));
  EXPECT_EQ(b.upload(1, kReferencedObject, 0), 0u);
  // Healed: the next homing (a new edge) succeeds.
  b.drives->clearInjections();
  (void)syncWith(b, 0x000F);
  EXPECT_EQ(statusword(syncWith(b, 0x001F)) & 0x3000, 0x1000);
  EXPECT_TRUE(b.drives->referenced(0));
}

}  // namespace
}  // namespace ulel::hardware::canopen_sim
