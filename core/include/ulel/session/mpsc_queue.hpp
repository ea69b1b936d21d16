#pragma once
// A bounded multi-producer / single-consumer queue (Dmitry Vyukov's bounded
// MPMC queue, used with one consumer). Capacity is a compile-time power of two
// and the storage is part of the object. Producers are lock-free (a CAS on the
// enqueue position; a full queue refuses at once); the consumer is wait-free
// and RT-safe. Each producer's elements come out in the order it pushed them.
//
// Every cell carries a sequence number: pos (free for the producer claiming
// position pos), pos + 1 (holds the element of position pos), pos + Capacity
// (free again, for the next lap).
// Memory orders:
//   Producers claim a position with a relaxed CAS on enqueue_pos_ (the CAS only
//   hands out distinct positions; it publishes nothing). A producer's acquire
//   load of the cell's sequence pairs with the consumer's release store that
//   freed the cell, so it never overwrites an element still being read. It then
//   writes the element and publishes it with a release store of seq = pos + 1.
//   The consumer's acquire load of seq pairs with that store: the element is
//   visible. After copying it out, a release store of seq = pos + Capacity hands
//   the cell back to the producers.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "ulel/session/spsc_ring.hpp"

namespace ulel::session {

template <typename T, std::size_t Capacity>
class MpscQueue {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "capacity must be a power of two");
  static_assert(std::is_trivially_copyable_v<T>, "elements are copied with plain assignment");

 public:
  MpscQueue() noexcept {
    for (std::size_t i = 0; i < Capacity; ++i) cells_[i].seq.store(i, std::memory_order_relaxed);
  }
  MpscQueue(const MpscQueue&) = delete;
  MpscQueue& operator=(const MpscQueue&) = delete;

  [[nodiscard]] static constexpr std::size_t capacity() noexcept { return Capacity; }

  /// Any number of producer threads. False (nothing queued) when full. Lock-free.
  bool tryPush(const T& value) noexcept {
    std::size_t pos = enqueue_pos_.load(std::memory_order_relaxed);
    Cell* cell = nullptr;
    while (true) {
      cell = &cells_[pos & kMask];
      const std::size_t seq = cell->seq.load(std::memory_order_acquire);  // pairs with the consumer's release
      const auto diff = static_cast<std::ptrdiff_t>(seq) - static_cast<std::ptrdiff_t>(pos);
      if (diff == 0) {
        if (enqueue_pos_.compare_exchange_weak(pos, pos + 1, std::memory_order_relaxed)) break;
      } else if (diff < 0) {
        return false;  // the cell still holds the element of the previous lap: full
      } else {
        pos = enqueue_pos_.load(std::memory_order_relaxed);  // another producer took pos
      }
    }
    cell->value = value;
    cell->seq.store(pos + 1, std::memory_order_release);  // publishes the element to the consumer
    return true;
  }

  /// The one consumer thread. The oldest published element; false when empty (or
  /// when the oldest claimed position is still being written). Wait-free, RT-safe.
  bool tryPop(T& out) noexcept {
    Cell& cell = cells_[dequeue_pos_ & kMask];
    const std::size_t seq = cell.seq.load(std::memory_order_acquire);  // pairs with the producer's release
    if (seq != dequeue_pos_ + 1) return false;
    out = cell.value;
    cell.seq.store(dequeue_pos_ + Capacity, std::memory_order_release);  // hands the cell back
    ++dequeue_pos_;
    return true;
  }

 private:
  static constexpr std::size_t kMask = Capacity - 1;
  struct alignas(kCacheLine) Cell {
    std::atomic<std::size_t> seq{0};
    T value{};
  };

  alignas(kCacheLine) std::atomic<std::size_t> enqueue_pos_{0};
  alignas(kCacheLine) std::size_t dequeue_pos_ = 0;  ///< consumer only
  std::array<Cell, Capacity> cells_;
};

}  // namespace ulel::session
