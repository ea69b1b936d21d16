#pragma once
// SessionEvents from the RT thread to the recorder: a small SPSC ring plus an
// allocation-free builder for the fixed message buffer. A full ring drops the
// event and counts it (SpscRing::dropped(); TimingStatistics::dropped_events).
#include <cstddef>

#include "ulel/session/spsc_ring.hpp"
#include "ulel/session/telemetry.hpp"

namespace ulel::session {

using EventRing = SpscRing<SessionEvent, 256>;

/// Appends NUL-terminated text to the event's message, truncating at the
/// buffer's end. RT-safe (no allocation, no formatting library).
inline void appendMessage(SessionEvent& e, const char* text) noexcept {
  std::size_t n = 0;
  while (n < e.message.size() && e.message[n] != '\0') ++n;
  for (const char* p = text; p != nullptr && *p != '\0' && n + 1 < e.message.size(); ++p) e.message[n++] = *p;
  e.message[n < e.message.size() ? n : e.message.size() - 1] = '\0';
}

/// An event with its stable code and up to three message parts concatenated. RT-safe.
[[nodiscard]] inline SessionEvent makeEvent(double t_s, EventKind kind, EventCode code, const char* a,
                                            const char* b = nullptr, const char* c = nullptr) noexcept {
  SessionEvent e;
  e.t_s = t_s;
  e.kind = kind;
  e.code = code;
  appendMessage(e, a);
  appendMessage(e, b);
  appendMessage(e, c);
  return e;
}

}  // namespace ulel::session
