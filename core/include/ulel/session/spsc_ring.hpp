#pragma once
// A wait-free single-producer / single-consumer ring buffer (Mixxx's FIFO
// idea, Lamport/Vyukov indices). Capacity is a compile-time power of two and
// the storage is part of the object (allocate the ring once, outside the RT
// thread). A full ring never blocks: tryPush() drops the element and counts it.
//
// Memory orders: head_ is written only by the producer, tail_ only by the
// consumer. The producer writes the slot, then publishes it with a release
// store of head_; the consumer's acquire load of head_ makes the slot's
// contents visible. Symmetrically the consumer releases a slot with a release
// store of tail_ after copying it out, and the producer's acquire load of tail_
// guarantees it never overwrites a slot still being read. Each side caches the
// other side's index so the common case touches only its own cache line.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace ulel::session {

/// Cache-line size used for padding (fixed, not std::hardware_destructive_interference_size,
/// whose value may change between compilers and would change the layout).
inline constexpr std::size_t kCacheLine = 64;

template <typename T, std::size_t Capacity>
class SpscRing {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "capacity must be a power of two");
  static_assert(std::is_trivially_copyable_v<T>, "ring elements are copied with plain assignment");

 public:
  SpscRing() = default;
  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  [[nodiscard]] static constexpr std::size_t capacity() noexcept { return Capacity; }

  /// Producer side. Copies `value` in, or drops it (counted) when full. Wait-free, RT-safe.
  bool tryPush(const T& value) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);  // own index
    if (head - cached_tail_ >= Capacity) {
      cached_tail_ = tail_.load(std::memory_order_acquire);  // pairs with the consumer's release of tail_
      if (head - cached_tail_ >= Capacity) {
        dropped_.fetch_add(1, std::memory_order_relaxed);  // statistic only, no ordering needed
        return false;
      }
    }
    slots_[head & kMask] = value;
    head_.store(head + 1, std::memory_order_release);  // publishes the slot to the consumer
    return true;
  }

  /// Consumer side. Copies the oldest element out; false when empty. Wait-free.
  bool tryPop(T& out) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);  // own index
    if (tail == cached_head_) {
      cached_head_ = head_.load(std::memory_order_acquire);  // pairs with the producer's release of head_
      if (tail == cached_head_) return false;
    }
    out = slots_[tail & kMask];
    tail_.store(tail + 1, std::memory_order_release);  // hands the slot back to the producer
    return true;
  }

  /// Consumer side. Pops up to max_count elements into out[]; returns how many. Wait-free.
  std::size_t popBatch(T* out, std::size_t max_count) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    cached_head_ = head_.load(std::memory_order_acquire);  // pairs with the producer's release of head_
    std::size_t n = cached_head_ - tail;
    if (n > max_count) n = max_count;
    for (std::size_t i = 0; i < n; ++i) out[i] = slots_[(tail + i) & kMask];
    tail_.store(tail + n, std::memory_order_release);  // hands the slots back to the producer
    return n;
  }

  /// Elements currently queued. Exact from either side's own thread, approximate elsewhere.
  [[nodiscard]] std::size_t sizeApprox() const noexcept {
    const std::size_t tail = tail_.load(std::memory_order_acquire);
    const std::size_t head = head_.load(std::memory_order_acquire);
    return head >= tail ? head - tail : 0;
  }
  [[nodiscard]] bool emptyApprox() const noexcept { return sizeApprox() == 0; }
  /// Elements the producer had to drop because the ring was full (any thread).
  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::size_t kMask = Capacity - 1;

  // Producer's line: its own index and its cache of the consumer's index.
  alignas(kCacheLine) std::atomic<std::size_t> head_{0};
  std::size_t cached_tail_ = 0;
  // Consumer's line.
  alignas(kCacheLine) std::atomic<std::size_t> tail_{0};
  std::size_t cached_head_ = 0;
  alignas(kCacheLine) std::atomic<std::uint64_t> dropped_{0};
  alignas(kCacheLine) std::array<T, Capacity> slots_{};
};

}  // namespace ulel::session
