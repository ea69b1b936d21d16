// The bounded MPSC queue and the command mailbox under several concurrent
// producers: every element delivered exactly once, each producer's in order.
#include "ulel/session/mpsc_queue.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

#include "ulel/session/command_mailbox.hpp"

namespace ulel::session {
namespace {

struct Item {
  std::uint32_t producer = 0;
  std::uint32_t seq = 0;
};

TEST(SessionMpscQueue, RefusesWhenFullAndKeepsFifoOrder) {
  MpscQueue<Item, 4> q;
  for (std::uint32_t i = 0; i < 4; ++i) EXPECT_TRUE(q.tryPush({0, i}));
  EXPECT_FALSE(q.tryPush({0, 4}));
  Item out;
  for (std::uint32_t i = 0; i < 4; ++i) {
    ASSERT_TRUE(q.tryPop(out));
    EXPECT_EQ(out.seq, i);
  }
  EXPECT_FALSE(q.tryPop(out));
  // Wraps around: the freed cells are reused in the next lap.
  for (std::uint32_t lap = 0; lap < 10; ++lap) {
    EXPECT_TRUE(q.tryPush({1, lap}));
    ASSERT_TRUE(q.tryPop(out));
    EXPECT_EQ(out.seq, lap);
  }
}

TEST(SessionMpscQueue, ConcurrentProducersDeliverEveryItemExactlyOnceInPerProducerOrder) {
  constexpr std::uint32_t kProducers = 4;
  constexpr std::uint32_t kPerProducer = 50000;
  MpscQueue<Item, 16> q;  // small, so producers often find it full and race for cells
  std::atomic<bool> go{false};
  std::vector<std::thread> producers;
  for (std::uint32_t p = 0; p < kProducers; ++p) {
    producers.emplace_back([&, p] {
      while (!go.load(std::memory_order_acquire)) std::this_thread::yield();
      for (std::uint32_t i = 0; i < kPerProducer; ++i) {
        while (!q.tryPush({p, i})) std::this_thread::yield();
      }
    });
  }
  std::array<std::uint32_t, kProducers> next{};
  std::uint64_t received = 0, out_of_order = 0;
  go.store(true, std::memory_order_release);
  Item out;
  while (received < std::uint64_t{kProducers} * kPerProducer) {
    if (!q.tryPop(out)) continue;
    ++received;
    ASSERT_LT(out.producer, kProducers);
    if (out.seq != next[out.producer]) ++out_of_order;
    next[out.producer] = out.seq + 1;
  }
  for (auto& t : producers) t.join();
  EXPECT_EQ(out_of_order, 0u);
  for (std::uint32_t p = 0; p < kProducers; ++p) EXPECT_EQ(next[p], kPerProducer) << p;
  EXPECT_FALSE(q.tryPop(out));  // nothing delivered twice
}

TEST(SessionCommandMailbox, ConcurrentPostersLoseNoCommandAndTheEmergencyStopArrives) {
  constexpr int kPosters = 3;
  constexpr int kPerPoster = 20000;
  CommandMailbox box;
  std::atomic<bool> go{false};
  std::vector<std::thread> posters;
  const std::array<SessionCommand, kPosters> kinds = {SessionCommand::Pause, SessionCommand::Resume,
                                                      SessionCommand::Stop};
  for (int p = 0; p < kPosters; ++p) {
    posters.emplace_back([&, p] {
      while (!go.load(std::memory_order_acquire)) std::this_thread::yield();
      for (int i = 0; i < kPerPoster; ++i) {
        while (!box.post(kinds[static_cast<std::size_t>(p)])) std::this_thread::yield();
      }
    });
  }
  std::thread estop([&] {
    while (!go.load(std::memory_order_acquire)) std::this_thread::yield();
    box.post(SessionCommand::EmergencyStop);
  });
  go.store(true, std::memory_order_release);
  std::array<int, 5> counts{};
  const auto total = [&] { return counts[1] + counts[2] + counts[3]; };
  SessionCommand c{};
  while (total() < kPosters * kPerPoster || counts[4] == 0) {
    if (box.poll(c)) ++counts[static_cast<std::size_t>(c)];
  }
  for (auto& t : posters) t.join();
  estop.join();
  while (box.poll(c)) ++counts[static_cast<std::size_t>(c)];
  EXPECT_EQ(counts[1], kPerPoster);
  EXPECT_EQ(counts[2], kPerPoster);
  EXPECT_EQ(counts[3], kPerPoster);
  EXPECT_EQ(counts[4], 1);  // delivered once, through the flag or its queue entry
  EXPECT_EQ(counts[0], 0);
}

}  // namespace
}  // namespace ulel::session
