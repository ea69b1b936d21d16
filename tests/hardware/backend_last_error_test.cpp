// RobotBackend::lastError() read from another thread while the backend's own thread keeps setting it
// (robot_backend.hpp, session/error_text.hpp): every text read is one the backend wrote, whole.
#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <string>
#include <thread>

#include "ulel/hardware/simulated_robot.hpp"

namespace ulel::hardware {
namespace {

using session::BackendStatus;

TEST(BackendLastError, AnotherThreadReadsWholeMessagesWhileTheBackendWritesThem) {
  SimulatedRobotConfig c;
  c.q0_rad = Vec3(0.3, 1.0, 0.0);
  SimulatedRobot r(c);
  ASSERT_EQ(r.configure(), BackendStatus::Ok);
  ASSERT_EQ(r.activate(), BackendStatus::Ok);
  const std::set<std::string> written = {"", "configure() needs the unconfigured state, not active",
                                         "activate() needs the inactive state, not active",
                                         "recover() needs the error state, not active"};
  std::atomic<bool> done{false};
  std::atomic<long> torn{0}, reads{0};
  std::atomic<int> distinct{0};  // different texts the reader has seen
  std::thread reader([&] {
    std::set<std::string> seen;  // the reader's own
    while (!done.load()) {
      const std::string got = r.lastError();
      if (written.count(got) == 0) torn.fetch_add(1);
      if (seen.insert(got).second) distinct.store(static_cast<int>(seen.size()));
      reads.fetch_add(1);
    }
  });
  session::JointState s;
  // Wrong-state calls, each setting its own text, until the reader has read 1000 times and seen two
  // different texts (its reads spanned the writes); bounded by a count, not by time.
  for (int k = 0; k < 30000 || reads.load() < 1000 || distinct.load() < 2; ++k) {
    if (k > 5'000'000) break;
    ASSERT_EQ(r.configure(), BackendStatus::NotActive);
    ASSERT_EQ(r.read(s), BackendStatus::Ok);  // the RT calls go on meanwhile
    ASSERT_EQ(r.activate(), BackendStatus::NotActive);
    ASSERT_EQ(r.write(session::JointCommand{}), BackendStatus::Ok);
    ASSERT_EQ(r.recover(), BackendStatus::NotActive);
  }
  done = true;
  reader.join();
  EXPECT_EQ(torn.load(), 0);
  EXPECT_GE(reads.load(), 1000);
  EXPECT_GE(distinct.load(), 2) << "the reads never overlapped the writes";
}

}  // namespace
}  // namespace ulel::hardware
