// ErrorText (the text behind RobotBackend::lastError()): written by the backend's thread without
// waiting, read from other threads at the same time. TSan is not available here, so the concurrent
// tests assert what a race would break: every text a reader gets is exactly one of the texts written,
// never a torn mix of two (the texts differ in every character and in length).
#include "ulel/session/error_text.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <string>
#include <thread>
#include <vector>

namespace ulel::session {
namespace {

TEST(ErrorText, SetsAppendsClearsAndTruncatesAtTheCapacity) {
  ErrorText e;
  EXPECT_TRUE(e.empty());
  EXPECT_STREQ(e.c_str(), "");
  e = "drive node 2";
  e += ": in Fault";
  EXPECT_STREQ(e.c_str(), "drive node 2: in Fault");
  EXPECT_EQ(e.str(), "drive node 2: in Fault");
  EXPECT_FALSE(e.empty());
  const std::string long_text(1000, 'x');
  e = long_text;
  EXPECT_EQ(std::string(e.c_str()), long_text.substr(0, ErrorText::kCapacity - 1));
  e += "more";  // full: nothing fits, nothing overflows
  EXPECT_EQ(std::string(e.c_str()).size(), ErrorText::kCapacity - 1);
  e.clear();
  EXPECT_TRUE(e.empty());
  EXPECT_STREQ(e.c_str(), "");
  ErrorText copy(e);
  e = "original";
  ErrorText other(e);
  EXPECT_STREQ(other.c_str(), "original");
  EXPECT_STREQ(copy.c_str(), "");
}

TEST(ErrorText, ConcurrentReadersNeverSeeATornMessage) {
  // Three texts that differ in every position and in length: a mix of two shows as a wrong character
  // or a wrong length.
  const std::string texts[3] = {std::string(200, 'A'), std::string(37, 'b'),
                                std::string(ErrorText::kCapacity - 1, '7')};
  ErrorText e;
  e = texts[0];
  std::atomic<bool> stop{false};
  std::atomic<long> writes{0};
  std::thread writer([&] {  // the RT side: wait-free writes, as fast as it can
    long k = 0;
    while (!stop.load(std::memory_order_relaxed)) {
      e = texts[k % 3];
      ++k;
      writes.store(k, std::memory_order_relaxed);
    }
  });
  std::vector<std::thread> readers;
  std::atomic<long> torn{0}, reads{0};
  std::array<std::atomic<long>, 3> seen{};
  for (int r = 0; r < 2; ++r) {
    readers.emplace_back([&] {
      // At least 20000 reads, and on until this reader has seen two different texts (so its reads span
      // writes, however the threads are scheduled); bounded by a count, not by time.
      int kinds_here = 0;
      std::array<bool, 3> here{};
      for (long i = 0; i < 50'000'000 && (i < 20000 || kinds_here < 2); ++i) {
        const std::string got = e.c_str();
        int which = -1;
        for (int t = 0; t < 3; ++t)
          if (got == texts[t]) which = t;
        if (which < 0) {
          torn.fetch_add(1);
        } else {
          seen[static_cast<std::size_t>(which)].fetch_add(1);
          if (!here[static_cast<std::size_t>(which)]) {
            here[static_cast<std::size_t>(which)] = true;
            ++kinds_here;
          }
        }
        reads.fetch_add(1);
      }
    });
  }
  for (auto& t : readers) t.join();
  stop = true;
  writer.join();
  EXPECT_EQ(torn.load(), 0);
  EXPECT_GE(reads.load(), 40000);
  EXPECT_GT(writes.load(), 0);
  // The readers did overlap the writes (more than one text seen), or the test proved nothing.
  int kinds = 0;
  for (const auto& s : seen) kinds += s.load() > 0 ? 1 : 0;
  EXPECT_GE(kinds, 2);
}

}  // namespace
}  // namespace ulel::session
