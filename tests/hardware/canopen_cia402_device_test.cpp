// The drive-side CiA 402 state machine (for the simulated drives): its
// statuswords decode to its own state, the master's decisions bring it to
// Operation enabled, quick stop and abort-connection options behave as
// 0x605A / 0x6007 specify, faults go through fault reaction and need a reset edge.
#include "ulel/hardware/canopen/cia402_device.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace ulel::hardware::canopen {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// The master's loop (decode the statusword, decide, send) against the device.
// `cw` is the master's previous controlword.
std::vector<std::uint16_t> masterDrives(Cia402Device& d, Cia402Goal goal, bool ack, std::int64_t& now,
                                        std::uint16_t cw = 0) {
  std::vector<std::uint16_t> sent;
  for (int i = 0; i < 10; ++i) {
    d.step(now);
    const DriveState s = decodeStatusword(d.statusword());
    EXPECT_EQ(s, d.state()) << "the statusword does not say the device's state";
    if (reached(s, goal)) break;
    cw = nextControlword(s, goal, cw, ack);
    sent.push_back(cw);
    d.onControlword(cw, now);
    now += kMs;
  }
  return sent;
}

TEST(Cia402Device, StatuswordDecodesToItsOwnStateInEveryState) {
  Cia402Device d;
  EXPECT_EQ(decodeStatusword(d.statusword()), DriveState::NotReadyToSwitchOn);
  d.step(0);
  EXPECT_EQ(d.state(), DriveState::SwitchOnDisabled);
  EXPECT_EQ(d.statusword(), 0x0250);
  const std::uint16_t path[] = {0x0006, 0x0007, 0x000F};
  const DriveState states[] = {DriveState::ReadyToSwitchOn, DriveState::SwitchedOn, DriveState::OperationEnabled};
  for (int i = 0; i < 3; ++i) {
    d.onControlword(path[i], 0);
    EXPECT_EQ(d.state(), states[i]);
    EXPECT_EQ(decodeStatusword(d.statusword()), states[i]);
  }
  EXPECT_TRUE(d.torqueEnabled());
  d.onControlword(0x0002, 0);
  EXPECT_EQ(decodeStatusword(d.statusword()), DriveState::QuickStopActive);
  EXPECT_FALSE(d.torqueEnabled());
  d.raiseFault(0x2310, 0);
  EXPECT_EQ(decodeStatusword(d.statusword()), DriveState::FaultReactionActive);
  d.step(10 * kMs);
  EXPECT_EQ(decodeStatusword(d.statusword()), DriveState::Fault);
  EXPECT_EQ(d.errorCode(), 0x2310);
}

TEST(Cia402Device, MasterBringsItUpAndTakesItDown) {
  Cia402Device d;
  std::int64_t now = 0;
  EXPECT_EQ(masterDrives(d, Cia402Goal::OperationEnabled, false, now),
            (std::vector<std::uint16_t>{0x0006, 0x0007, 0x000F}));
  EXPECT_TRUE(d.torqueEnabled());
  EXPECT_EQ(masterDrives(d, Cia402Goal::Disabled, false, now), (std::vector<std::uint16_t>{0x0000}));
  EXPECT_EQ(d.state(), DriveState::SwitchOnDisabled);
}

TEST(Cia402Device, QuickStopOptionDecidesWhereTheRampEnds) {
  Cia402DeviceConfig to_disabled;
  to_disabled.quick_stop_option = 2;
  to_disabled.quick_stop_ramp_ns = 20 * kMs;
  Cia402Device a(to_disabled);
  std::int64_t now = 0;
  (void)masterDrives(a, Cia402Goal::OperationEnabled, false, now);
  a.onControlword(0x0002, now);
  EXPECT_EQ(a.state(), DriveState::QuickStopActive);
  a.step(now + 19 * kMs);
  EXPECT_EQ(a.state(), DriveState::QuickStopActive) << "still ramping";
  a.step(now + 20 * kMs);
  EXPECT_EQ(a.state(), DriveState::SwitchOnDisabled);

  Cia402DeviceConfig stay = to_disabled;
  stay.quick_stop_option = 6;
  Cia402Device b(stay);
  now = 0;
  (void)masterDrives(b, Cia402Goal::OperationEnabled, false, now);
  b.onControlword(0x0002, now);
  b.step(now + 1000 * kMs);
  EXPECT_EQ(b.state(), DriveState::QuickStopActive) << "option 6 stays in quick stop";
  b.onControlword(0x000F, now);
  EXPECT_EQ(b.state(), DriveState::OperationEnabled) << "transition 16 with option 5..8";

  Cia402Device c(to_disabled);  // option 2: no transition 16
  now = 0;
  (void)masterDrives(c, Cia402Goal::OperationEnabled, false, now);
  c.onControlword(0x0002, now);
  c.onControlword(0x000F, now);
  EXPECT_EQ(c.state(), DriveState::QuickStopActive);
}

TEST(Cia402Device, LossOfTheMasterAppliesTheAbortConnectionOption) {
  struct Case {
    std::int16_t option;
    DriveState after;
  };
  for (const Case k : {Case{0, DriveState::OperationEnabled}, Case{1, DriveState::FaultReactionActive},
                       Case{2, DriveState::SwitchOnDisabled}, Case{3, DriveState::QuickStopActive}}) {
    Cia402DeviceConfig cfg;
    cfg.abort_connection_option = k.option;
    Cia402Device d(cfg);
    std::int64_t now = 0;
    (void)masterDrives(d, Cia402Goal::OperationEnabled, false, now);
    d.onCommunicationLoss(now);
    EXPECT_EQ(d.state(), k.after) << "0x6007 = " << k.option;
    if (k.option == 1) {
      EXPECT_EQ(d.errorCode(), 0x8130) << "heartbeat error";
    }
  }
}

TEST(Cia402Device, FaultNeedsAResetEdgeAndClearsTheErrorCode) {
  Cia402Device d;
  std::int64_t now = 0;
  (void)masterDrives(d, Cia402Goal::OperationEnabled, false, now);
  d.raiseFault(0x8611, now);
  EXPECT_FALSE(d.torqueEnabled()) << "torque off from the start of the fault reaction";
  d.onControlword(0x0080, now);
  EXPECT_EQ(d.state(), DriveState::FaultReactionActive) << "commands are ignored during the reaction";
  d.step(now + 5 * kMs);
  EXPECT_EQ(d.state(), DriveState::Fault);
  d.onControlword(0x0080, now);  // bit 7 was already high: no edge
  EXPECT_EQ(d.state(), DriveState::Fault);
  // The master last sent 0x0080 too: it drops bit 7 first to make the edge.
  EXPECT_EQ(masterDrives(d, Cia402Goal::OperationEnabled, true, now, 0x0080),
            (std::vector<std::uint16_t>{0x0000, 0x0080, 0x0006, 0x0007, 0x000F}));
  EXPECT_EQ(d.errorCode(), 0);
  EXPECT_TRUE(d.torqueEnabled());
}

}  // namespace
}  // namespace ulel::hardware::canopen
