#pragma once
// A backend's last error text (RobotBackend::lastError()), shared between the
// thread that owns the backend (the RT thread inside read()/write(), the
// control thread in the lifecycle calls) and any reader thread (a GUI, a
// logger). A fixed buffer behind a Seqlock (seqlock.hpp): the writer never
// waits, locks or allocates; a reader takes a consistent copy, retrying while a
// write overlaps, so it never sees a torn message (half of one text, half of
// another). Texts longer than kCapacity - 1 characters are truncated.
//
// One writer at a time: the backend's calls are made from one thread at a time
// (robot_backend.hpp), and the writes happen inside them.
#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "ulel/session/seqlock.hpp"

namespace ulel::session {

class ErrorText {
 public:
  static constexpr std::size_t kCapacity = 256;  ///< including the terminating NUL
  using Buffer = std::array<char, kCapacity>;

  ErrorText() = default;
  /// Copies the text (a backend held by value is copied or moved before it runs). Not concurrent with a write.
  ErrorText(const ErrorText& other) noexcept { set(other.local_.data()); }
  ErrorText& operator=(const ErrorText& other) noexcept {
    if (this != &other) set(other.local_.data());
    return *this;
  }

  /// Replaces the text. RT-safe (no allocation, lock or wait).
  void set(std::string_view text) noexcept {
    Buffer b{};
    const std::size_t n = std::min(text.size(), kCapacity - 1);
    std::copy_n(text.data(), n, b.data());
    local_ = b;
    published_.write(b);
  }
  ErrorText& operator=(std::string_view text) noexcept {
    set(text);
    return *this;
  }
  ErrorText& operator=(const std::string& text) noexcept { return *this = std::string_view(text); }
  ErrorText& operator=(const char* text) noexcept { return *this = std::string_view(text != nullptr ? text : ""); }
  /// Appends (truncating). Writer thread only. RT-safe.
  ErrorText& operator+=(std::string_view more) noexcept {
    std::size_t n = 0;
    while (n < kCapacity && local_[n] != '\0') ++n;
    Buffer b = local_;
    const std::size_t m = std::min(more.size(), kCapacity - 1 - n);
    std::copy_n(more.data(), m, b.data() + n);
    b[n + m] = '\0';
    local_ = b;
    published_.write(b);
    return *this;
  }
  void clear() noexcept { set({}); }

  /// Writer thread only: the text as last set (no copy through the seqlock).
  [[nodiscard]] bool empty() const noexcept { return local_[0] == '\0'; }
  [[nodiscard]] std::string str() const { return std::string(local_.data()); }

  /// Any thread: a consistent copy of the text. Lock-free.
  [[nodiscard]] Buffer copy() const noexcept { return published_.read(); }
  /// Any thread: the text copied into a buffer of the calling thread, valid on that thread until its next
  /// c_str() (of any ErrorText). Lock-free. Not for the RT thread (the thread-local buffer).
  [[nodiscard]] const char* c_str() const noexcept {
    thread_local Buffer out{};
    out = copy();
    return out.data();
  }

 private:
  Buffer local_{};  ///< the writer's own copy (for empty(), str(), +=)
  Seqlock<Buffer> published_;
};

}  // namespace ulel::session
