// Conformance of the simulated EPOS4 drives, independent of the master: every
// request is a hand-built CiA 301 / CiA 402 frame, every expected value a hand
// computation from the specifications or the device data.
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "can_test_frames.hpp"
#include "sim_drives_bench.hpp"

namespace ulel::hardware::canopen_sim {
namespace {

using can::RxFrame;
using can::RxStatus;
using can::SocketCanTransport;
using can_test::frame;
using canopen::NmtState;
using session::DriveState;
using test::Bench;
using test::kMs;
using test::le16;
using test::le32;

TEST(SimulatedDrives, BootUpThenNmtCommandsPerNodeOrBroadcast) {
  Bench b;
  auto f = b.drain();
  ASSERT_EQ(f.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(f[i].can_id, 0x701U + i);
    ASSERT_EQ(f[i].len, 1);
    EXPECT_EQ(f[i].data[0], 0x00);  // boot-up
    EXPECT_EQ(b.drives->nmtState(i), NmtState::PreOperational);
  }
  // Reset communication of node 2 only: one boot-up.
  f = b.exchange(frame(0x000, {0x82, 0x02}));
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].can_id, 0x702U);
  // Start all, stop node 1: node 1 no longer answers SDO, node 2 does.
  EXPECT_TRUE(b.exchange(frame(0x000, {0x01, 0x00})).empty());
  for (int i = 0; i < 3; ++i) EXPECT_EQ(b.drives->nmtState(i), NmtState::Operational);
  (void)b.exchange(frame(0x000, {0x02, 0x01}));
  EXPECT_EQ(b.drives->nmtState(0), NmtState::Stopped);
  EXPECT_TRUE(b.exchange(frame(0x601, {0x40, 0x00, 0x10, 0x00, 0, 0, 0, 0})).empty());
  EXPECT_EQ(b.upload(2, 0x1000, 0), 0x00020192u);  // CiA 402 device type
  // A malformed NMT frame (3 bytes) does nothing.
  EXPECT_TRUE(b.exchange(frame(0x000, {0x82, 0x02, 0x00})).empty());
}

TEST(SimulatedDrives, ObjectDictionaryHoldsIdentityRatedTorqueAndRefusesBadValues) {
  Bench b;
  (void)b.drain();
  (void)b.drives->poll(b.now);  // transition 1 (Not ready to switch on -> Switch on disabled) is automatic
  EXPECT_EQ(b.upload(1, 0x1018, 0), 4u);
  EXPECT_EQ(b.upload(1, 0x1018, 1), 0xFBu);  // maxon motor ag's vendor id
  EXPECT_EQ(b.upload(3, 0x1018, 4), 0x5103u);
  // 0x6076 = tau_nom / N in uN·m (eq. 4.30 with I_nom = tau_nom / (N K_c)), Table 2.1 data.
  EXPECT_EQ(b.upload(1, 0x6076, 0), static_cast<std::uint32_t>(std::lround(85.08 / 251.3 * 1e6)));
  EXPECT_EQ(b.upload(3, 0x6076, 0), static_cast<std::uint32_t>(std::lround(6.72 / 47.1 * 1e6)));
  EXPECT_EQ(b.download(1, 0x6060, 0, 9, 1), 0x06090030u);  // CSV: not in this simulation
  EXPECT_EQ(b.upload(1, 0x6061, 0), 0u);
  EXPECT_EQ(b.download(1, 0x6060, 0, 10, 1), 0u);
  EXPECT_EQ(b.upload(1, 0x6061, 0), 10u);
  EXPECT_EQ(b.download(1, 0x6041, 0, 0, 2), 0x06010002u);   // statusword is read-only
  EXPECT_EQ(b.download(1, 0x6007, 0, 4, 2), 0x06090030u);   // abort connection option 0..3
  EXPECT_EQ(b.download(1, 0x1017, 0, 10, 4), 0x06070012u);  // 4 bytes for an UNSIGNED16: too high
  EXPECT_EQ(b.download(1, 0x6099, 0, 1, 1), 0x06020000u);
  EXPECT_EQ(b.upload(1, 0x6041, 0), 0x0250u);  // switch on disabled | voltage enabled | remote
}

TEST(SimulatedDrives, PdoMappingFollowsTheCiA301Procedure) {
  Bench b;
  (void)b.drain();
  // The PDO is valid by default: its mapping cannot change.
  EXPECT_EQ(b.download(1, 0x1A00, 0, 0, 1), 0x08000022u);
  EXPECT_EQ(b.download(1, 0x1800, 1, 0x80000181U, 4), 0u);
  EXPECT_EQ(b.download(1, 0x1A00, 1, 0x60640020, 4), 0x08000022u);  // sub 0 is not 0 yet
  EXPECT_EQ(b.download(1, 0x1A00, 0, 0, 1), 0u);
  EXPECT_EQ(b.download(1, 0x1A00, 1, 0x60710010, 4), 0x06040041u);  // target torque is not a TPDO object
  EXPECT_EQ(b.download(1, 0x1A00, 1, 0x60640010, 4), 0x06040041u);  // wrong length for 0x6064
  EXPECT_EQ(b.download(1, 0x1A00, 1, 0x60640020, 4), 0u);
  EXPECT_EQ(b.download(1, 0x1A00, 2, 0x606C0020, 4), 0u);
  EXPECT_EQ(b.download(1, 0x1A00, 3, 0x60410010, 4), 0u);
  EXPECT_EQ(b.download(1, 0x1A00, 0, 3, 1), 0x06040042u);  // 80 bits
  EXPECT_EQ(b.download(1, 0x1A00, 0, 9, 1), 0x06090031u);
  EXPECT_EQ(b.download(1, 0x1A00, 0, 2, 1), 0u);
  EXPECT_EQ(b.download(1, 0x1800, 2, 245, 1), 0x06090030u);  // reserved transmission type
  EXPECT_EQ(b.upload(1, 0x1A00, 2), 0x606C0020u);
}

TEST(SimulatedDrives, Cia402WalkThroughRpdoAndSyncWithStatuswordsInTheTpdo) {
  Bench b;
  (void)b.drain();
  b.startCstDrives();
  struct Step {
    std::uint16_t cw;
    std::uint16_t sw;
    DriveState state;
  };
  // Statuswords by hand: bit 9 remote, 4 voltage enabled, 5 quick stop, 6 switch on disabled, 0-2.
  const Step steps[] = {{0x0000, 0x0250, DriveState::SwitchOnDisabled},
                        {0x0006, 0x0231, DriveState::ReadyToSwitchOn},
                        {0x0007, 0x0233, DriveState::SwitchedOn},
                        {0x000F, 0x0237, DriveState::OperationEnabled}};
  for (const auto& s : steps) {
    const auto f = b.cycle(s.cw);
    ASSERT_EQ(f.size(), 3u) << "one TPDO1 per drive";
    for (std::uint8_t n = 1; n <= 3; ++n) {
      const can_frame* t = Bench::find(f, 0x180U + n);
      ASSERT_NE(t, nullptr);
      ASSERT_EQ(t->len, 8);  // 16 + 32 + 16 bits
      EXPECT_EQ(le16(*t, 0), s.sw) << "cw 0x" << std::hex << s.cw;
      EXPECT_EQ(b.drives->cia402State(n - 1), s.state);
    }
  }
  // An RPDO of the wrong length is not processed: EMCY 0x8210.
  b.send(frame(0x201, {0x0F, 0x00}));
  (void)b.drives->poll(b.now);
  const auto e = b.drain();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].can_id, 0x081U);
  EXPECT_EQ(le16(e[0], 0), 0x8210);
}

TEST(SimulatedDrives, TorqueActsFromTheNextSyncAndTheTpdoSamplesBeforeTheStep) {
  SimulatedDrivesConfig c;
  c.plant.current_loop_time_constant_s = 0.0;
  Bench b(c);
  (void)b.drain();
  b.startCstDrives();
  for (const int cw : {0x0006, 0x0007, 0x000F}) (void)b.cycle(static_cast<std::uint16_t>(cw));
  ASSERT_EQ(b.drives->cia402State(2), DriveState::OperationEnabled);
  const Vec3 q_before = b.drives->plant().measurement().q_rad;
  const auto f = b.cycle(0x000F, {0, 0, 500});
  // The TPDO carries the measurement at the SYNC, before the plant stepped: increments = q / (2 pi / (16384 N)).
  for (int j = 0; j < 3; ++j) {
    const double N = model::defaultDeviceConfig().joints[j].transmission_ratio;
    const can_frame* t = Bench::find(f, 0x181U + j);
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(static_cast<std::int32_t>(le32(*t, 2)),
              std::lround(q_before[j] / (2.0 * std::numbers::pi / (16384.0 * N))));
  }
  // 500 per mille of 0x6076 (uN·m) times N: 0.5 x 6.72 N·m at the wrist, within one per mille's rounding.
  const double rated_uNm = static_cast<double>(std::lround(6.72 / 47.1 * 1e6));
  EXPECT_NEAR(b.drives->appliedTorqueNm(2), 0.5 * rated_uNm * 1e-6 * 47.1, 1e-12);
  EXPECT_NEAR(b.drives->appliedTorqueNm(2), 3.36, 1e-4);
  EXPECT_FALSE(b.drives->brakeEngaged(2));
  // The torque actual (0x6077) of the next TPDO reports the delivered motor torque: 500 per mille.
  const auto g = b.cycle(0x000F, {0, 0, 500});
  const can_frame* t3 = Bench::find(g, 0x183U);
  ASSERT_NE(t3, nullptr);
  EXPECT_EQ(static_cast<std::int16_t>(le16(*t3, 6)), 500);
}

TEST(SimulatedDrives, BrakeHoldsTheArmUntilOperationEnabled) {
  Bench b;
  (void)b.drain();
  b.startCstDrives();
  const Vec3 q0 = b.drives->plant().state().q_rad;
  (void)b.cycle(0x0006);
  for (int k = 0; k < 300; ++k) (void)b.cycle(0x0007);  // switched on: brake engaged
  EXPECT_TRUE(b.drives->brakeEngaged(1));
  EXPECT_LT((b.drives->plant().state().q_rad - q0).cwiseAbs().maxCoeff(), 5e-3);
  (void)b.cycle(0x000F);
  for (int k = 0; k < 300; ++k) (void)b.cycle(0x000F);  // enabled with zero torque: gravity wins
  EXPECT_FALSE(b.drives->brakeEngaged(1));
  EXPECT_GT(std::fabs(b.drives->plant().state().q_rad[1] - q0[1]), 0.05);
}

TEST(SimulatedDrives, HeartbeatProducerAtItsPeriod) {
  Bench b;
  (void)b.drain();
  ASSERT_EQ(b.download(2, 0x1017, 0, 10, 2), 0u);
  int beats = 0;
  for (int k = 0; k < 100; ++k) {
    b.now += kMs;
    (void)b.drives->poll(b.now);
    for (const auto& f : b.drain()) {
      ASSERT_EQ(f.can_id, 0x702U);
      EXPECT_EQ(f.data[0], 0x7F);  // pre-operational
      ++beats;
    }
  }
  EXPECT_EQ(beats, 10);
  b.drives->setHeartbeatSilenced(1, true);
  for (int k = 0; k < 50; ++k) {
    b.now += kMs;
    (void)b.drives->poll(b.now);
  }
  EXPECT_TRUE(b.drain().empty());
}

struct ConsumerCase {
  std::uint16_t abort_option;
  DriveState after_timeout;
};
class HeartbeatConsumer : public ::testing::TestWithParam<ConsumerCase> {};

TEST_P(HeartbeatConsumer, MasterSilenceAppliesTheAbortConnectionOption) {
  Bench b;
  (void)b.drain();
  b.startCstDrives();
  ASSERT_EQ(b.download(1, 0x1016, 1, (0x7FU << 16) | 50U, 4), 0u);  // master node 127, 50 ms
  ASSERT_EQ(b.download(1, 0x6007, 0, GetParam().abort_option, 2), 0u);
  for (const int cw : {0x0006, 0x0007, 0x000F}) (void)b.cycle(static_cast<std::uint16_t>(cw));
  // Not armed before the first heartbeat.
  for (int k = 0; k < 80; ++k) (void)b.cycle(0x000F);
  ASSERT_EQ(b.drives->cia402State(0), DriveState::OperationEnabled);
  b.send(frame(0x77F, {0x05}));
  // Received at the first of these SYNCs; 50 ms later it is exactly at the consumer time, not past it.
  for (int k = 0; k < 51; ++k) (void)b.cycle(0x000F);
  EXPECT_EQ(b.drives->cia402State(0), DriveState::OperationEnabled);
  const auto f = b.cycle(0x000F);
  const can_frame* e = Bench::find(f, 0x081U);
  ASSERT_NE(e, nullptr) << "EMCY 0x8130 at the timeout";
  EXPECT_EQ(le16(*e, 0), 0x8130);
  EXPECT_EQ(b.drives->cia402State(0), GetParam().after_timeout);
  EXPECT_EQ(b.drives->cia402State(1), DriveState::OperationEnabled);  // node 2 does not consume
  EXPECT_EQ(b.drives->counters().master_heartbeat_timeouts, 1u);
}

INSTANTIATE_TEST_SUITE_P(Options, HeartbeatConsumer,
                         ::testing::Values(ConsumerCase{2, DriveState::SwitchOnDisabled},
                                           ConsumerCase{3, DriveState::QuickStopActive},
                                           ConsumerCase{1, DriveState::FaultReactionActive}));

TEST(SimulatedDrives, InjectedFaultsMissingAndLateTpdosAndSdoAbort) {
  Bench b;
  (void)b.drain();
  b.startCstDrives();
  b.drives->dropTpdos(1, 2);
  EXPECT_EQ(Bench::find(b.cycle(0), 0x182U), nullptr);
  EXPECT_EQ(Bench::find(b.cycle(0), 0x182U), nullptr);
  EXPECT_NE(Bench::find(b.cycle(0), 0x182U), nullptr);
  b.drives->delayTpdos(2, 1);
  auto f = b.cycle(0);
  EXPECT_EQ(Bench::find(f, 0x183U), nullptr);
  f = b.cycle(0);
  int count = 0;
  for (const auto& x : f) count += x.can_id == 0x183U ? 1 : 0;
  EXPECT_EQ(count, 2) << "the late TPDO, then this SYNC's";

  b.drives->abortSdo(0, 0x6060, 0, 0x06090030);
  EXPECT_EQ(b.download(1, 0x6060, 0, 10, 1), 0x06090030u);
  b.drives->abortSdo(0, 0x6060, 0, 0);
  EXPECT_EQ(b.download(1, 0x6060, 0, 10, 1), 0u);

  for (const int cw : {0x0006, 0x0007, 0x000F}) (void)b.cycle(static_cast<std::uint16_t>(cw));
  b.drives->raiseFault(0, 0x2310, b.now);  // over-current
  f = b.drain();
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].can_id, 0x081U);
  EXPECT_EQ(le16(f[0], 0), 0x2310);
  for (int k = 0; k < 10; ++k) (void)b.cycle(0x000F);  // past the 5 ms fault reaction
  EXPECT_EQ(b.drives->cia402State(0), DriveState::Fault);
  EXPECT_EQ(b.upload(1, 0x603F, 0), 0x2310u);
  EXPECT_EQ(b.upload(1, 0x6041, 0) & 0x004F, 0x0008u);
  (void)b.cycle(0x0080);  // fault reset edge
  EXPECT_EQ(b.drives->cia402State(0), DriveState::SwitchOnDisabled);

  b.drives->forceLimitSwitch(1, true, true);
  f = b.cycle(0x000F);
  EXPECT_EQ(b.upload(2, 0x60FD, 0), 2u);
  const can_frame* e = Bench::find(f, 0x082U);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(le16(*e, 0), 0x8A85);
}

}  // namespace
}  // namespace ulel::hardware::canopen_sim
