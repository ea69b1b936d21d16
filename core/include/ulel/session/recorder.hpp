#pragma once
// The recorder: the consumer side of the engine's telemetry and event rings.
// It drains both into a SessionSink (storage, the GUI's plot buffer, a test
// fake), commits at least every commit_interval_s of session time (and of wall
// time when its own thread runs), and calls finish() at the end. It runs on its
// own thread (start/stop) or is drained by the caller (drain(), lockstep).
// Never called from the RT thread: it may allocate, and the sink may do I/O.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <thread>
#include <vector>

#include "ulel/session/event_ring.hpp"
#include "ulel/session/session_engine.hpp"
#include "ulel/session/telemetry.hpp"

namespace ulel::session {

struct RecorderConfig {
  double commit_interval_s = 0.2;  ///< at most this much session time between commits
  double poll_interval_s = 0.005;  ///< thread mode: sleep between drains
  std::size_t batch_size = 512;    ///< samples per writeSamples() call at most
};

class Recorder {
 public:
  /// Throws std::invalid_argument for a non-positive interval or batch size.
  Recorder(TelemetryRing& telemetry, EventRing& events, SessionSink& sink, const RecorderConfig& config = {});
  /// Convenience: the engine's rings.
  Recorder(SessionEngine& engine, SessionSink& sink, const RecorderConfig& config = {})
      : Recorder(engine.telemetry(), engine.events(), sink, config) {}
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Drains everything queued now: events first, then samples in batches,
  /// committing whenever commit_interval_s of session time has been written.
  /// Returns the number of samples written. Exceptions from the sink propagate.
  std::size_t drain();
  /// Starts the drain thread (sink exceptions are kept and rethrown by stop()/finish()).
  void start();
  /// Stops the thread (if any) after a last drain; rethrows a sink exception.
  void stop();
  /// stop(), a last drain, commit() and sink.finish(summary).
  void finish(const SessionSummary& summary);

  [[nodiscard]] std::uint64_t samplesWritten() const noexcept { return samples_.load(std::memory_order_relaxed); }
  [[nodiscard]] std::uint64_t eventsWritten() const noexcept { return events_written_.load(std::memory_order_relaxed); }
  [[nodiscard]] std::uint64_t commits() const noexcept { return commits_.load(std::memory_order_relaxed); }

 private:
  void commit(double t_s);
  void threadMain() noexcept;

  TelemetryRing& telemetry_;
  EventRing& events_;
  SessionSink& sink_;
  RecorderConfig config_;
  std::vector<TelemetrySample> batch_;
  bool have_commit_time_ = false;
  double last_commit_t_s_ = 0.0;
  bool dirty_ = false;
  std::chrono::steady_clock::time_point last_commit_wall_{};
  std::atomic<std::uint64_t> samples_{0}, events_written_{0}, commits_{0};
  std::atomic<bool> stop_requested_{false};
  std::exception_ptr thread_error_;
  std::thread thread_;
};

}  // namespace ulel::session
