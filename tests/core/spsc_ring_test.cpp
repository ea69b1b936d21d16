#include "ulel/session/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

namespace ulel::session {
namespace {

TEST(SpscRing, FifoOrderAndCapacity) {
  SpscRing<int, 8> ring;
  EXPECT_TRUE(ring.emptyApprox());
  for (int i = 0; i < 8; ++i) EXPECT_TRUE(ring.tryPush(i)) << i;
  EXPECT_EQ(ring.sizeApprox(), 8u);
  EXPECT_FALSE(ring.tryPush(99));  // full: dropped, not blocked
  EXPECT_FALSE(ring.tryPush(100));
  EXPECT_EQ(ring.dropped(), 2u);
  int v = -1;
  for (int i = 0; i < 8; ++i) {
    ASSERT_TRUE(ring.tryPop(v));
    EXPECT_EQ(v, i);  // the dropped 99/100 never appear
  }
  EXPECT_FALSE(ring.tryPop(v));
  EXPECT_EQ(v, 7);  // an empty pop leaves the output alone
}

TEST(SpscRing, WrapsAroundManyTimes) {
  SpscRing<std::uint64_t, 4> ring;
  std::uint64_t next_in = 0, next_out = 0, v = 0;
  for (int round = 0; round < 1000; ++round) {
    const int n = 1 + round % 4;
    for (int i = 0; i < n; ++i) ASSERT_TRUE(ring.tryPush(next_in++));
    for (int i = 0; i < n; ++i) {
      ASSERT_TRUE(ring.tryPop(v));
      ASSERT_EQ(v, next_out++);
    }
  }
  EXPECT_EQ(ring.dropped(), 0u);
}

TEST(SpscRing, PopBatchTakesAtMostWhatIsQueued) {
  SpscRing<int, 16> ring;
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(ring.tryPush(i));
  int out[16] = {};
  EXPECT_EQ(ring.popBatch(out, 4), 4u);
  EXPECT_EQ(out[0], 0);
  EXPECT_EQ(out[3], 3);
  EXPECT_EQ(ring.popBatch(out, 16), 6u);
  EXPECT_EQ(out[0], 4);
  EXPECT_EQ(out[5], 9);
  EXPECT_EQ(ring.popBatch(out, 16), 0u);
  // After batches the slots are free again.
  for (int i = 0; i < 16; ++i) EXPECT_TRUE(ring.tryPush(i));
  EXPECT_FALSE(ring.tryPush(16));
}

TEST(SpscRing, IndicesLiveOnSeparateCacheLines) {
  struct Probe {
    SpscRing<int, 2> ring;
  };
  EXPECT_GE(alignof(SpscRing<int, 2>), kCacheLine);
  EXPECT_GE(sizeof(Probe), 3 * kCacheLine);
}

// Two threads: every element that is not counted as dropped arrives, in order.
TEST(SpscRing, TwoThreadStressKeepsOrderAndCountsDrops) {
  constexpr std::uint64_t kCount = 2'000'000;
  auto ring = std::make_unique<SpscRing<std::uint64_t, 1024>>();
  std::uint64_t pushed = 0;
  std::atomic<bool> done{false};
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kCount; ++i) {
      if (ring->tryPush(i)) ++pushed;
      if ((i & 0xFFFF) == 0) std::this_thread::yield();  // let the consumer fall behind sometimes
    }
    done.store(true, std::memory_order_release);
  });
  std::uint64_t received = 0, last = 0, v = 0;
  bool in_order = true, first = true;
  std::vector<std::uint64_t> batch(64);
  auto take = [&](std::uint64_t x) {
    if (!first && x <= last) in_order = false;
    last = x;
    first = false;
    ++received;
  };
  while (true) {
    const bool finished = done.load(std::memory_order_acquire);
    std::size_t n = 0;
    if (received % 3 == 0) {
      n = ring->popBatch(batch.data(), batch.size());
      for (std::size_t i = 0; i < n; ++i) take(batch[i]);
    } else if (ring->tryPop(v)) {
      n = 1;
      take(v);
    }
    if (n == 0 && finished) break;  // producer done and ring drained
  }
  producer.join();
  EXPECT_TRUE(in_order);
  EXPECT_EQ(received, pushed);
  EXPECT_EQ(received + ring->dropped(), kCount);
  EXPECT_GT(received, 0u);
}

}  // namespace
}  // namespace ulel::session
