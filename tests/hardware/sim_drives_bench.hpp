#pragma once
// The simulated drives on one end of a socketpair and a tester on the other:
// hand-built CiA 301 / CiA 402 frames in, the drives' answers out, on a clock the
// test advances (the drives' conformance tests, independent of the master).
#include <gtest/gtest.h>
#include <sys/socket.h>

#include <memory>
#include <vector>

#include "can_test_frames.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"

namespace ulel::hardware::canopen_sim::test {

using can::RxFrame;
using can::RxStatus;
using can::SocketCanTransport;
using canopen::NmtState;
using session::DriveState;

inline constexpr std::int64_t kMs = 1'000'000;

using can_test::frame;

inline std::uint32_t le32(const can_frame& f, int at) {
  return static_cast<std::uint32_t>(f.data[at]) | (static_cast<std::uint32_t>(f.data[at + 1]) << 8) |
         (static_cast<std::uint32_t>(f.data[at + 2]) << 16) | (static_cast<std::uint32_t>(f.data[at + 3]) << 24);
}
inline std::uint16_t le16(const can_frame& f, int at) {
  return static_cast<std::uint16_t>(f.data[at] | (f.data[at + 1] << 8));
}

struct Bench {
  explicit Bench(SimulatedDrivesConfig config = {}) {
    int fds[2];
    EXPECT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0);
    tester = std::make_unique<SocketCanTransport>(SocketCanTransport::adopt(fds[0]));
    drives = std::make_unique<SimulatedDrives>(SocketCanTransport::adopt(fds[1]), config, now);
  }
  void send(const can_frame& f) { ASSERT_EQ(tester->send(f), can::SendStatus::Ok); }
  std::vector<can_frame> drain() {
    std::vector<can_frame> out;
    RxFrame rx;
    while (tester->receive(rx, 0) == RxStatus::Frame) out.push_back(rx.frame);
    return out;
  }
  // Sends, lets the drives handle it at `now`, and returns what they sent.
  std::vector<can_frame> exchange(const can_frame& f) {
    send(f);
    (void)drives->poll(now);
    return drain();
  }
  can_frame sdo(std::uint8_t node, std::initializer_list<std::uint8_t> bytes) {
    const auto r = exchange(frame(0x600 + node, bytes));
    EXPECT_EQ(r.size(), 1u);
    if (r.empty()) return can_frame{};
    EXPECT_EQ(r[0].can_id, 0x580U + node);
    return r[0];
  }
  std::uint32_t upload(std::uint8_t node, std::uint16_t index, std::uint8_t sub) {
    const can_frame r =
        sdo(node, {0x40, static_cast<std::uint8_t>(index), static_cast<std::uint8_t>(index >> 8), sub, 0, 0, 0, 0});
    EXPECT_EQ(r.data[0] & 0xE3, 0x43) << "expedited upload response with size, 0x" << std::hex << index;
    return le32(r, 4);
  }
  // Expedited download; returns 0 for the 0x60 confirmation or the abort code.
  std::uint32_t download(std::uint8_t node, std::uint16_t index, std::uint8_t sub, std::uint32_t value, int bytes) {
    const std::uint8_t cs = bytes == 4 ? 0x23 : bytes == 2 ? 0x2B : 0x2F;
    const can_frame r = sdo(node, {cs, static_cast<std::uint8_t>(index), static_cast<std::uint8_t>(index >> 8), sub,
                                   static_cast<std::uint8_t>(value), static_cast<std::uint8_t>(value >> 8),
                                   static_cast<std::uint8_t>(value >> 16), static_cast<std::uint8_t>(value >> 24)});
    if (r.data[0] == 0x60) {
      EXPECT_EQ(le16(r, 1), index);
      return 0;
    }
    EXPECT_EQ(r.data[0], 0x80);
    return le32(r, 4);
  }
  // The CST process data the master installs: RPDO1 = 0x6040 | 0x6071, TPDO1 = 0x6041 | 0x6064 | 0x6077, sync.
  void configureCst(std::uint8_t node) {
    ASSERT_EQ(download(node, 0x1400, 1, 0x80000200U + node, 4), 0u);
    ASSERT_EQ(download(node, 0x1400, 2, 1, 1), 0u);
    ASSERT_EQ(download(node, 0x1600, 0, 0, 1), 0u);
    ASSERT_EQ(download(node, 0x1600, 1, 0x60400010, 4), 0u);
    ASSERT_EQ(download(node, 0x1600, 2, 0x60710010, 4), 0u);
    ASSERT_EQ(download(node, 0x1600, 0, 2, 1), 0u);
    ASSERT_EQ(download(node, 0x1400, 1, 0x200U + node, 4), 0u);
    ASSERT_EQ(download(node, 0x1800, 1, 0x80000180U + node, 4), 0u);
    ASSERT_EQ(download(node, 0x1800, 2, 1, 1), 0u);
    ASSERT_EQ(download(node, 0x1A00, 0, 0, 1), 0u);
    ASSERT_EQ(download(node, 0x1A00, 1, 0x60410010, 4), 0u);
    ASSERT_EQ(download(node, 0x1A00, 2, 0x60640020, 4), 0u);
    ASSERT_EQ(download(node, 0x1A00, 3, 0x60770010, 4), 0u);
    ASSERT_EQ(download(node, 0x1A00, 0, 3, 1), 0u);
    ASSERT_EQ(download(node, 0x1800, 1, 0x180U + node, 4), 0u);
    ASSERT_EQ(download(node, 0x6060, 0, 10, 1), 0u);
  }
  can_frame rpdo(std::uint8_t node, std::uint16_t cw, std::int16_t torque) {
    const auto t = static_cast<std::uint16_t>(torque);
    return frame(0x200 + node, {static_cast<std::uint8_t>(cw), static_cast<std::uint8_t>(cw >> 8),
                                static_cast<std::uint8_t>(t), static_cast<std::uint8_t>(t >> 8)});
  }
  // One cycle: RPDOs to every node, then a SYNC at now += 1 ms; returns the frames sent in answer.
  std::vector<can_frame> cycle(std::uint16_t cw, std::array<std::int16_t, 3> torque = {0, 0, 0}) {
    for (std::uint8_t n = 1; n <= 3; ++n) send(rpdo(n, cw, torque[n - 1]));
    now += kMs;
    return exchange(frame(0x080, {}));
  }
  static const can_frame* find(const std::vector<can_frame>& fs, canid_t id) {
    for (const auto& f : fs) {
      if (f.can_id == id) return &f;
    }
    return nullptr;
  }
  void startCstDrives() {
    for (std::uint8_t n = 1; n <= 3; ++n) configureCst(n);
    (void)exchange(frame(0x000, {0x01, 0x00}));
  }

  std::int64_t now = 1'000 * kMs;
  std::unique_ptr<SocketCanTransport> tester;
  std::unique_ptr<SimulatedDrives> drives;
};

}  // namespace ulel::hardware::canopen_sim::test
