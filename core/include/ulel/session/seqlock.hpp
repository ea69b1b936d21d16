#pragma once
// A single-writer seqlock: the RT thread publishes a small trivially copyable
// value every cycle without waiting; any number of reader threads take
// consistent copies, retrying while a write is in progress.
//
// The value is kept as 64-bit words in relaxed atomics, so a reader that
// overlaps a write reads stale or torn words without a data race (it then
// retries); no word is ever read non-atomically (Boehm, "Can seqlocks get
// along with programming language memory models?", 2012).
//
// Memory orders:
//   write(): seq_ becomes odd (relaxed), then a release fence orders that store
//     before the word stores, then the words (relaxed), then seq_ becomes even
//     with a release store, which publishes the words.
//   read(): an acquire load of seq_ (pairs with the writer's final release
//     store: the words of that write are visible), the words (relaxed), an
//     acquire fence (orders the word loads before the second seq_ load), then
//     seq_ again; equal and even means no write overlapped the copy (the
//     writer's release fence would otherwise have made the odd value visible).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "ulel/session/spsc_ring.hpp"

namespace ulel::session {

template <typename T>
class Seqlock {
  static_assert(std::is_trivially_copyable_v<T>, "published with memcpy");

 public:
  Seqlock() noexcept { write(T{}); }
  Seqlock(const Seqlock&) = delete;
  Seqlock& operator=(const Seqlock&) = delete;

  /// The one writer thread at a time (the RT thread while it runs). Wait-free, RT-safe.
  void write(const T& value) noexcept {
    std::uint64_t words[kWords] = {};
    std::memcpy(words, &value, sizeof(T));
    const std::uint64_t s = seq_.load(std::memory_order_relaxed);
    seq_.store(s + 1, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);
    for (std::size_t i = 0; i < kWords; ++i) words_[i].store(words[i], std::memory_order_relaxed);
    seq_.store(s + 2, std::memory_order_release);
  }

  /// Any thread. Lock-free: retries only while the writer is mid-write (a few ns).
  [[nodiscard]] T read() const noexcept {
    std::uint64_t words[kWords];
    while (true) {
      const std::uint64_t s0 = seq_.load(std::memory_order_acquire);
      if ((s0 & 1u) != 0) continue;
      for (std::size_t i = 0; i < kWords; ++i) words[i] = words_[i].load(std::memory_order_relaxed);
      std::atomic_thread_fence(std::memory_order_acquire);
      if (seq_.load(std::memory_order_relaxed) == s0) break;
    }
    T out;
    std::memcpy(&out, words, sizeof(T));
    return out;
  }

 private:
  static constexpr std::size_t kWords = (sizeof(T) + sizeof(std::uint64_t) - 1) / sizeof(std::uint64_t);
  alignas(kCacheLine) std::atomic<std::uint64_t> seq_{0};
  std::atomic<std::uint64_t> words_[kWords] = {};
};

}  // namespace ulel::session
