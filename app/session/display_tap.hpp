#pragma once
// The live view of a running session for a front end (the GUI's plots and alarm
// list, the CLI's progress): a SessionSink decorator that sits between the
// Recorder and the storage sink. It forwards everything unchanged and, on the
// way, copies every cycle_stride-th telemetry sample (cycle % stride == 0:
// 100 Hz of session time at the 1 kHz cycle with stride 10) and every event into
// two SPSC rings that a front-end thread drains.
//
// Threads: the producer is whichever thread drains the Recorder (its own thread;
// after Recorder::stop() has joined it, the thread calling Recorder::finish():
// the join orders the two, so the ring still has one producer at a time). It is
// never the RT thread, and a full ring drops (counted) instead of waiting, so a
// front end that stops draining slows nothing down. The consumer side is guarded
// by a mutex taken with try_lock: any thread may drain, one at a time; a second
// concurrent drain returns nothing rather than waiting. The mutex also orders
// successive consumers, whose cached ring index is a plain field.
// Memory orders are the ring's (spsc_ring.hpp): the producer's release store of
// the head publishes the copied slot; the consumer's acquire load sees it.
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "ulel/session/spsc_ring.hpp"
#include "ulel/session/telemetry.hpp"

namespace ulel::app {

/// The display's rate of session time, Hz: what a front end plots and counts.
inline constexpr double kDisplayRate_Hz = 100.0;

/// The cycle stride that gives kDisplayRate_Hz at a control period of period_s (10 at 1 ms, 5 at 2 ms,
/// 2 at 5 ms, 1 at 10 ms; never below 1). The session service builds its DisplayTap with it, and a
/// front end counts missed samples against SessionService::displayStride(), never against 1 ms.
[[nodiscard]] std::uint64_t displayStrideFor(double period_s) noexcept;

class DisplayTap final : public session::SessionSink {
 public:
  /// 40 s of 100 Hz display samples; 512 events.
  using SampleRing = session::SpscRing<session::TelemetrySample, 4096>;
  using EventRing = session::SpscRing<session::SessionEvent, 512>;

  /// cycle_stride >= 1 (std::invalid_argument otherwise). The rings are allocated here, once.
  DisplayTap(session::SessionSink& inner, std::uint64_t cycle_stride);

  // ---- SessionSink (producer side: the recorder's draining thread) ----
  /// Copies the display samples first (the view shows the arm even if storage refuses), then forwards.
  void writeSamples(const session::TelemetrySample* samples, std::size_t count) override;
  void writeEvent(const session::SessionEvent& event) override;
  void commit() override { inner_.commit(); }
  void finish(const session::SessionSummary& summary) override { inner_.finish(summary); }

  // ---- Consumer side (any thread, one at a time; never blocks) ----
  /// Appends what is queued (oldest first, cycles increasing) to out; returns how many.
  std::size_t drainTelemetry(std::vector<session::TelemetrySample>& out);
  std::size_t drainEvents(std::vector<session::SessionEvent>& out);

  [[nodiscard]] std::uint64_t cycleStride() const noexcept { return stride_; }
  /// Display samples / events dropped because the front end did not drain in time (any thread).
  [[nodiscard]] std::uint64_t droppedSamples() const noexcept { return samples_->dropped(); }
  [[nodiscard]] std::uint64_t droppedEvents() const noexcept { return events_->dropped(); }

 private:
  session::SessionSink& inner_;
  std::uint64_t stride_;
  std::unique_ptr<SampleRing> samples_;
  std::unique_ptr<EventRing> events_;
  std::mutex sample_consumer_, event_consumer_;
};

}  // namespace ulel::app
