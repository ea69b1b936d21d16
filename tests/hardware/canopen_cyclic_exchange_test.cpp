// One cyclic-synchronous-torque cycle for three drives: TPDO1 decoding into
// samples and CiA 402 states, freshness per cycle, RPDO1 bytes with the
// controlword decided from the decoded state and torque only when enabled.
#include "ulel/hardware/canopen/cyclic_exchange.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ulel::hardware::canopen {
namespace {

can_frame tpdo(std::uint8_t node, std::uint16_t sw, std::int32_t pos, std::int16_t torque) {
  can_frame f{};
  f.can_id = 0x180U + node;
  f.len = 8;
  const auto p = static_cast<std::uint32_t>(pos);
  const auto t = static_cast<std::uint16_t>(torque);
  const std::uint8_t bytes[8] = {static_cast<std::uint8_t>(sw),      static_cast<std::uint8_t>(sw >> 8),
                                 static_cast<std::uint8_t>(p),       static_cast<std::uint8_t>(p >> 8),
                                 static_cast<std::uint8_t>(p >> 16), static_cast<std::uint8_t>(p >> 24),
                                 static_cast<std::uint8_t>(t),       static_cast<std::uint8_t>(t >> 8)};
  for (int i = 0; i < 8; ++i) f.data[i] = bytes[i];
  return f;
}

TEST(CyclicExchange, DecodesTpdosAndTracksFreshness) {
  CyclicExchange x({1, 2, 3}, 3);
  x.beginCycle();
  EXPECT_TRUE(x.onFrame(tpdo(1, 0x0637, -40000, -250), 1000));
  EXPECT_TRUE(x.onFrame(tpdo(3, 0x0250, 7, 3), 3000));
  EXPECT_FALSE(x.allFresh()) << "drive 2 has not answered";
  can_frame other = tpdo(4, 0x0637, 0, 0);
  EXPECT_FALSE(x.onFrame(other, 0)) << "node 4 is not ours";
  EXPECT_TRUE(x.onFrame(tpdo(2, 0x0233, 123456789, 1000), 2000));
  EXPECT_TRUE(x.allFresh());
  EXPECT_EQ(x.sample(0).position_inc, -40000);
  EXPECT_EQ(x.sample(0).torque_actual_permille, -250);
  EXPECT_EQ(x.sample(0).rx_time_ns, 1000);
  EXPECT_EQ(x.sample(1).position_inc, 123456789);
  EXPECT_EQ(x.tracker(0).state(), DriveState::OperationEnabled);
  EXPECT_EQ(x.tracker(1).state(), DriveState::SwitchedOn);
  EXPECT_EQ(x.tracker(2).state(), DriveState::SwitchOnDisabled);
  x.beginCycle();
  EXPECT_FALSE(x.allFresh());
  EXPECT_EQ(x.sample(0).position_inc, -40000) << "stale samples keep their last values";
}

TEST(CyclicExchange, ShortTpdoIsCountedNotDecoded) {
  CyclicExchange x({5, 6, 7}, 3);
  x.beginCycle();
  can_frame f = tpdo(5, 0x0637, 1, 1);
  f.len = 6;
  EXPECT_TRUE(x.onFrame(f, 0));
  EXPECT_EQ(x.malformed(), 1U);
  EXPECT_FALSE(x.sample(0).fresh);
  EXPECT_EQ(x.tracker(0).state(), DriveState::Unknown);
}

TEST(CyclicExchange, RpdosCarryTheDecidedControlwordAndGatedTorque) {
  CyclicExchange x({1, 2, 3}, 3);
  x.beginCycle();
  (void)x.onFrame(tpdo(1, 0x0637, 0, 0), 0);  // operation enabled
  (void)x.onFrame(tpdo(2, 0x0231, 0, 0), 0);  // ready to switch on
  (void)x.onFrame(tpdo(3, 0x0218, 0, 0), 0);  // fault
  std::array<can_frame, kMaxDrives> out{};
  x.buildRpdos({-100, 500, 300}, Cia402Goal::OperationEnabled, false, out);
  // Drive 1: enable operation (0x000F), torque -100 = 0xFF9C.
  EXPECT_EQ(out[0].can_id, 0x201U);
  ASSERT_EQ(out[0].len, 4);
  EXPECT_EQ(out[0].data[0], 0x0F);
  EXPECT_EQ(out[0].data[1], 0x00);
  EXPECT_EQ(out[0].data[2], 0x9C);
  EXPECT_EQ(out[0].data[3], 0xFF);
  // Drive 2: switch on (0x0007), no torque yet.
  EXPECT_EQ(out[1].can_id, 0x202U);
  EXPECT_EQ(out[1].data[0], 0x07);
  EXPECT_EQ(out[1].data[2], 0x00);
  EXPECT_EQ(out[1].data[3], 0x00);
  // Drive 3: in fault, not acknowledged: disable voltage, no torque.
  EXPECT_EQ(out[2].data[0], 0x00);
  EXPECT_EQ(out[2].data[2], 0x00);
  // Quick stop: the enabled drive gets 0x0002 and no torque.
  x.buildRpdos({-100, 500, 300}, Cia402Goal::QuickStop, false, out);
  EXPECT_EQ(out[0].data[0], 0x02);
  EXPECT_EQ(out[0].data[2], 0x00);
  EXPECT_EQ(x.lastControlword(0), 0x0002);
}

TEST(CyclicExchange, ConfigurationIsChecked) {
  EXPECT_THROW(CyclicExchange({1, 1, 2}, 3), std::invalid_argument);
  EXPECT_THROW(CyclicExchange({1, 0, 2}, 3), std::invalid_argument);
  EXPECT_THROW(CyclicExchange({1, 2, 3}, 0), std::invalid_argument);
  EXPECT_NO_THROW(CyclicExchange({1, 0, 0}, 1));
}

}  // namespace
}  // namespace ulel::hardware::canopen
