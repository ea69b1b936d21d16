// PDO mapping (entries, size check, the CiA 301 installation sequence, packing)
// and the CiA 402 statusword decoding / controlword transitions, checked against
// the bit tables of CiA 402 and a drive model written independently here.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "ulel/hardware/canopen/cia402.hpp"
#include "ulel/hardware/canopen/pdo_mapping.hpp"

#include "can_test_frames.hpp"

namespace ulel::hardware::canopen {
namespace {

using can_test::frame;

TEST(PdoMapping, EntryEncoding) {
  EXPECT_EQ(encodeMappingEntry({0x6040, 0x00, 16}), 0x60400010U);
  EXPECT_EQ(encodeMappingEntry({0x6064, 0x00, 32}), 0x60640020U);
  EXPECT_EQ(encodeMappingEntry({0x60FD, 0x00, 32}), 0x60FD0020U);
  const PdoEntry e = decodeMappingEntry(0x20300108U);
  EXPECT_EQ(e.index, 0x2030);
  EXPECT_EQ(e.sub, 0x01);
  EXPECT_EQ(e.bits, 8);
}

TEST(PdoMapping, CyclicTorqueMappingsAndTheSizeLimit) {
  const PdoMapping rx = cyclicTorqueRpdo1();
  EXPECT_EQ(rx.totalBits(), 32);
  EXPECT_EQ(rx.bytes(), 4);
  PdoMapping tx = cyclicTorqueTpdo1();
  EXPECT_EQ(tx.totalBits(), 64);
  EXPECT_EQ(tx.bytes(), 8);
  EXPECT_EQ(validatePdoMapping(tx), "");
  try {
    tx.add(0x60FD, 0, 8);
    FAIL() << "a 72-bit PDO was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("72 bits"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("TPDO1"), std::string::npos) << e.what();
  }
  EXPECT_EQ(tx.count, 3) << "a refused entry changes nothing";
  PdoMapping bad = tx;
  bad.entries[3] = {0x60FD, 0, 8};
  bad.count = 4;  // bypassing add(): validate catches it
  EXPECT_NE(validatePdoMapping(bad).find("exceed the 64 bits"), std::string::npos);
  PdoMapping empty;
  EXPECT_NE(validatePdoMapping(empty), "");
  PdoMapping zero;
  zero.entries[0] = {0x6040, 0, 0};
  zero.count = 1;
  EXPECT_NE(validatePdoMapping(zero).find("entry 1"), std::string::npos);
}

TEST(PdoMapping, InstallationSequenceFollowsCia301) {
  const auto w = pdoConfigurationWrites(cyclicTorqueRpdo1(), 1, 1);
  const std::vector<SdoWrite> expected{
      {0x1400, 1, 0x80000201U, 4},  // RPDO1 invalid
      {0x1400, 2, 1, 1},            // synchronous, every SYNC
      {0x1600, 0, 0, 1},            // mapping off
      {0x1600, 1, 0x60400010U, 4},  // controlword
      {0x1600, 2, 0x60710010U, 4},  // target torque
      {0x1600, 0, 2, 1},            // two objects
      {0x1400, 1, 0x00000201U, 4},  // RPDO1 valid
  };
  EXPECT_EQ(w, expected);
  const auto t = pdoConfigurationWrites(cyclicTorqueTpdo1(), 3, 1);
  ASSERT_EQ(t.size(), 8U);
  EXPECT_EQ(t.front(), (SdoWrite{0x1800, 1, 0x80000183U, 4}));
  EXPECT_EQ(t[4], (SdoWrite{0x1A00, 2, 0x60640020U, 4}));
  EXPECT_EQ(t.back(), (SdoWrite{0x1800, 1, 0x183U, 4}));
  EXPECT_THROW((void)pdoConfigurationWrites(cyclicTorqueRpdo1(), 1, 0), std::invalid_argument);
  EXPECT_THROW((void)pdoConfigurationWrites(cyclicTorqueRpdo1(), 1, 241), std::invalid_argument);
  EXPECT_THROW((void)pdoConfigurationWrites(cyclicTorqueRpdo1(), 128, 1), std::invalid_argument);
}

TEST(PdoMapping, PacksAnRpdoLittleEndian) {
  // Enable operation, target torque -100 per mille (INTEGER16 0xFF9C).
  const can_frame f = packPdo(cyclicTorqueRpdo1(), 0x201, {0x000F, static_cast<std::uint16_t>(-100)});
  EXPECT_EQ(f.can_id, 0x201U);
  ASSERT_EQ(f.len, 4);
  EXPECT_EQ(f.data[0], 0x0F);
  EXPECT_EQ(f.data[1], 0x00);
  EXPECT_EQ(f.data[2], 0x9C);
  EXPECT_EQ(f.data[3], 0xFF);
}

TEST(PdoMapping, UnpacksATpdoAndChecksItsLength) {
  const PdoMapping m = cyclicTorqueTpdo1();
  std::array<std::uint64_t, kMaxPdoEntries> raw{};
  // statusword 0x0637, position 123456 = 0x0001E240, torque actual 300 = 0x012C.
  ASSERT_TRUE(unpackPdo(m, frame(0x181, {0x37, 0x06, 0x40, 0xE2, 0x01, 0x00, 0x2C, 0x01}), raw));
  EXPECT_EQ(raw[0], 0x0637U);
  EXPECT_EQ(signExtend(raw[1], 32), 123456);
  EXPECT_EQ(signExtend(raw[2], 16), 300);
  ASSERT_TRUE(unpackPdo(m, frame(0x181, {0x37, 0x06, 0xFF, 0xFF, 0xFF, 0xFF, 0x18, 0xFC}), raw));
  EXPECT_EQ(signExtend(raw[1], 32), -1);
  EXPECT_EQ(signExtend(raw[2], 16), -1000);
  std::array<std::uint64_t, kMaxPdoEntries> untouched{7, 7, 7};
  EXPECT_FALSE(unpackPdo(m, frame(0x181, {0x37, 0x06, 0, 0, 0, 0, 0}), untouched)) << "7 bytes for an 8-byte PDO";
  EXPECT_EQ(untouched[0], 7U);
}

TEST(PdoMapping, BitFieldsPackAcrossByteBoundaries) {
  PdoMapping m;
  m.add(0x2000, 1, 1).add(0x2000, 2, 7).add(0x2000, 3, 12);
  const can_frame f = packPdo(m, 0x301, {1, 0x55, 0xABC});
  ASSERT_EQ(f.len, 3);
  EXPECT_EQ(f.data[0], 0xAB);  // 1 | 0x55 << 1
  EXPECT_EQ(f.data[1], 0xBC);
  EXPECT_EQ(f.data[2], 0x0A);
  std::array<std::uint64_t, kMaxPdoEntries> raw{};
  ASSERT_TRUE(unpackPdo(m, f, raw));
  EXPECT_EQ(raw[0], 1U);
  EXPECT_EQ(raw[1], 0x55U);
  EXPECT_EQ(raw[2], 0xABCU);
  // Values wider than their entry are cut to it, never spilling into the neighbour.
  const can_frame g = packPdo(m, 0x301, {0xFF, 0, 0});
  EXPECT_EQ(g.data[0], 0x01);
}

// ---- CiA 402 ----

TEST(Cia402Decode, StatuswordsOfTheStateTable) {
  EXPECT_EQ(decodeStatusword(0x0000), DriveState::NotReadyToSwitchOn);
  EXPECT_EQ(decodeStatusword(0x0040), DriveState::SwitchOnDisabled);
  EXPECT_EQ(decodeStatusword(0x0250), DriveState::SwitchOnDisabled);  // remote + voltage present
  EXPECT_EQ(decodeStatusword(0x0221), DriveState::ReadyToSwitchOn);
  EXPECT_EQ(decodeStatusword(0x0231), DriveState::ReadyToSwitchOn);
  EXPECT_EQ(decodeStatusword(0x0233), DriveState::SwitchedOn);
  EXPECT_EQ(decodeStatusword(0x0237), DriveState::OperationEnabled);
  EXPECT_EQ(decodeStatusword(0x0637), DriveState::OperationEnabled);  // + target reached
  EXPECT_EQ(decodeStatusword(0x0217), DriveState::QuickStopActive);   // quick stop bit 5 low
  EXPECT_EQ(decodeStatusword(0x021F), DriveState::FaultReactionActive);
  EXPECT_EQ(decodeStatusword(0x0208), DriveState::Fault);
  EXPECT_EQ(decodeStatusword(0x0218), DriveState::Fault);
  EXPECT_EQ(decodeStatusword(0x0041), DriveState::Unknown);
  EXPECT_EQ(decodeStatusword(0x0003), DriveState::Unknown);
  EXPECT_EQ(decodeStatusword(0x0027 | statusword::kWarning), DriveState::OperationEnabled);
}

TEST(Cia402Decode, EveryStatuswordMatchesAtMostOneRowAndDecodesToIt) {
  struct Row {
    std::uint16_t mask, value;
    DriveState state;
  };
  const Row rows[] = {
      {0x4F, 0x00, DriveState::NotReadyToSwitchOn},  {0x4F, 0x40, DriveState::SwitchOnDisabled},
      {0x6F, 0x21, DriveState::ReadyToSwitchOn},     {0x6F, 0x23, DriveState::SwitchedOn},
      {0x6F, 0x27, DriveState::OperationEnabled},    {0x6F, 0x07, DriveState::QuickStopActive},
      {0x4F, 0x0F, DriveState::FaultReactionActive}, {0x4F, 0x08, DriveState::Fault},
  };
  for (std::uint32_t sw = 0; sw <= 0xFFFF; ++sw) {
    int matches = 0;
    DriveState expected = DriveState::Unknown;
    for (const Row& r : rows) {
      if ((sw & r.mask) == r.value) {
        ++matches;
        expected = r.state;
      }
    }
    ASSERT_LE(matches, 1) << std::hex << sw;
    ASSERT_EQ(decodeStatusword(static_cast<std::uint16_t>(sw)), expected) << std::hex << sw;
  }
}

// A CiA 402 drive as the specification's device-side command decoding describes it (IEC 61800-7-201
// table "command coding": bits 7, 3, 2, 1, 0), written here independently of the master's code.
struct DriveModel {
  DriveState state = DriveState::SwitchOnDisabled;
  std::uint16_t last_cw = 0;
  void apply(std::uint16_t cw) {
    const bool fault_reset_edge = (cw & 0x80) && !(last_cw & 0x80);
    last_cw = cw;
    const bool shutdown = (cw & 0x87) == 0x06;
    const bool switch_on = (cw & 0x8F) == 0x07;
    const bool enable_op = (cw & 0x8F) == 0x0F;
    const bool disable_voltage = (cw & 0x82) == 0x00;
    const bool quick_stop = (cw & 0x86) == 0x02;
    switch (state) {
      case DriveState::SwitchOnDisabled:
        if (shutdown) state = DriveState::ReadyToSwitchOn;
        break;
      case DriveState::ReadyToSwitchOn:
        if (switch_on)
          state = DriveState::SwitchedOn;
        else if (enable_op)
          state = DriveState::SwitchedOn;  // 3 then 4 on the next
        else if (disable_voltage || quick_stop)
          state = DriveState::SwitchOnDisabled;
        break;
      case DriveState::SwitchedOn:
        if (enable_op)
          state = DriveState::OperationEnabled;
        else if (shutdown)
          state = DriveState::ReadyToSwitchOn;
        else if (disable_voltage || quick_stop)
          state = DriveState::SwitchOnDisabled;
        break;
      case DriveState::OperationEnabled:
        if (switch_on)
          state = DriveState::SwitchedOn;
        else if (shutdown)
          state = DriveState::ReadyToSwitchOn;
        else if (quick_stop)
          state = DriveState::QuickStopActive;
        else if (disable_voltage)
          state = DriveState::SwitchOnDisabled;
        break;
      case DriveState::QuickStopActive:
        if (disable_voltage)
          state = DriveState::SwitchOnDisabled;
        else if (enable_op)
          state = DriveState::OperationEnabled;  // transition 16 (option code 5..8)
        break;
      case DriveState::Fault:
        if (fault_reset_edge) state = DriveState::SwitchOnDisabled;
        break;
      default:
        break;
    }
  }
  [[nodiscard]] std::uint16_t statusword() const {
    switch (state) {
      case DriveState::SwitchOnDisabled:
        return 0x0250;
      case DriveState::ReadyToSwitchOn:
        return 0x0231;
      case DriveState::SwitchedOn:
        return 0x0233;
      case DriveState::OperationEnabled:
        return 0x0237;
      case DriveState::QuickStopActive:
        return 0x0217;
      case DriveState::Fault:
        return 0x0218;
      default:
        return 0x0000;
    }
  }
};

// Runs the master's decision loop against the drive model: decode, decide, send; returns the commands.
std::vector<std::uint16_t> drive(DriveModel& d, Cia402Goal goal, bool ack, int max_steps = 10) {
  std::vector<std::uint16_t> sent;
  std::uint16_t cw = 0;
  for (int i = 0; i < max_steps; ++i) {
    const DriveState s = decodeStatusword(d.statusword());
    if (reached(s, goal)) break;
    cw = nextControlword(s, goal, cw, ack);
    sent.push_back(cw);
    d.apply(cw);
  }
  return sent;
}

TEST(Cia402Transitions, EnableFromSwitchOnDisabledTakesShutdownSwitchOnEnable) {
  DriveModel d;
  const auto sent = drive(d, Cia402Goal::OperationEnabled, false);
  EXPECT_EQ(sent, (std::vector<std::uint16_t>{0x0006, 0x0007, 0x000F}));
  EXPECT_EQ(d.state, DriveState::OperationEnabled);
}

TEST(Cia402Transitions, QuickStopThenBackOnlyThroughSwitchOnDisabled) {
  DriveModel d;
  (void)drive(d, Cia402Goal::OperationEnabled, false);
  EXPECT_EQ(drive(d, Cia402Goal::QuickStop, false), (std::vector<std::uint16_t>{0x0002}));
  EXPECT_EQ(d.state, DriveState::QuickStopActive);
  // The master does not use transition 16 (quick stop -> operation enabled) even though the drive allows it.
  EXPECT_EQ(drive(d, Cia402Goal::OperationEnabled, false),
            (std::vector<std::uint16_t>{0x0000, 0x0006, 0x0007, 0x000F}));
}

TEST(Cia402Transitions, DisableAndSwitchedOnGoals) {
  DriveModel d;
  (void)drive(d, Cia402Goal::OperationEnabled, false);
  EXPECT_EQ(drive(d, Cia402Goal::SwitchedOn, false), (std::vector<std::uint16_t>{0x0007}));
  EXPECT_EQ(d.state, DriveState::SwitchedOn);
  EXPECT_EQ(drive(d, Cia402Goal::Disabled, false), (std::vector<std::uint16_t>{0x0000}));
  EXPECT_EQ(d.state, DriveState::SwitchOnDisabled);
}

TEST(Cia402Transitions, FaultNeedsAnAcknowledgedRisingEdge) {
  DriveModel d;
  d.state = DriveState::Fault;
  EXPECT_EQ(drive(d, Cia402Goal::OperationEnabled, false, 5),
            (std::vector<std::uint16_t>{0x0000, 0x0000, 0x0000, 0x0000, 0x0000}))
      << "no acknowledgement: the fault stays";
  EXPECT_EQ(d.state, DriveState::Fault);
  const auto sent = drive(d, Cia402Goal::OperationEnabled, true);
  EXPECT_EQ(sent, (std::vector<std::uint16_t>{0x0080, 0x0006, 0x0007, 0x000F}));
  EXPECT_EQ(d.state, DriveState::OperationEnabled);
  // With bit 7 still high from the previous command, the reset must first drop it to make an edge.
  EXPECT_EQ(nextControlword(DriveState::Fault, Cia402Goal::OperationEnabled, 0x0080, true), 0x0000);
  EXPECT_EQ(nextControlword(DriveState::Fault, Cia402Goal::OperationEnabled, 0x0000, true), 0x0080);
}

TEST(Cia402Transitions, StatesTheMasterCannotDriveGetDisableVoltage) {
  for (DriveState s : {DriveState::Unknown, DriveState::NotReadyToSwitchOn, DriveState::FaultReactionActive}) {
    for (Cia402Goal g :
         {Cia402Goal::Disabled, Cia402Goal::SwitchedOn, Cia402Goal::OperationEnabled, Cia402Goal::QuickStop}) {
      EXPECT_EQ(nextControlword(s, g, 0x000F, true), 0x0000) << toString(s) << " / " << toString(g);
    }
  }
}

TEST(Cia402Tracker, ReportsChangesAndFlags) {
  Cia402Tracker t;
  auto u = t.onStatusword(0x0250);
  EXPECT_TRUE(u.changed());
  EXPECT_EQ(u.current, DriveState::SwitchOnDisabled);
  EXPECT_TRUE(t.remote());
  EXPECT_FALSE(t.onStatusword(0x0250).changed());
  u = t.onStatusword(0x0A37 | statusword::kWarning);
  EXPECT_EQ(u.previous, DriveState::SwitchOnDisabled);
  EXPECT_EQ(u.current, DriveState::OperationEnabled);
  EXPECT_TRUE(t.warning());
  EXPECT_TRUE(t.internalLimitActive());
  EXPECT_EQ(t.statuswordsSeen(), 3U);
}

}  // namespace
}  // namespace ulel::hardware::canopen
