#include "ulel/session/recorder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ulel::session {

namespace {

/// An event with a message built here (not on the RT thread, so std::string is fine); truncated to fit.
SessionEvent textEvent(double t_s, EventKind kind, EventCode code, const std::string& text) {
  return makeEvent(t_s, kind, code, text.c_str());
}

std::string fixed(double v, int decimals) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

Recorder::Recorder(TelemetryRing& telemetry, EventRing& events, SessionSink& sink, const RecorderConfig& config,
                   SessionEngine* engine)
    : telemetry_(telemetry),
      events_(events),
      sink_(sink),
      config_(config),
      engine_(engine),
      hold_producer_(engine != nullptr && engine->clockMode() == ClockMode::Lockstep) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(config.commit_interval_s))
    throw std::invalid_argument("RecorderConfig.commit_interval_s must be positive");
  if (!positive(config.poll_interval_s)) throw std::invalid_argument("RecorderConfig.poll_interval_s must be positive");
  if (config.batch_size == 0) throw std::invalid_argument("RecorderConfig.batch_size must be at least 1");
  if (!positive(config.retry_min_s) || !positive(config.retry_max_s) || config.retry_max_s < config.retry_min_s)
    throw std::invalid_argument("RecorderConfig.retry_min_s/retry_max_s must be positive, min <= max");
  if (!positive(config.fault_stop_after_s))
    throw std::invalid_argument("RecorderConfig.fault_stop_after_s must be positive");
  if (!positive(config.max_buffered_s) || config.max_buffered_s < config.fault_stop_after_s)
    throw std::invalid_argument("RecorderConfig.max_buffered_s must be at least fault_stop_after_s");
  if (!(std::isfinite(config.finish_retry_s) && config.finish_retry_s >= 0.0))
    throw std::invalid_argument("RecorderConfig.finish_retry_s must be finite and >= 0");
  batch_.resize(config.batch_size);
  last_commit_wall_ = Clock::now();
}

Recorder::~Recorder() {
  if (thread_.joinable()) {
    stop_requested_.store(true, std::memory_order_release);
    thread_.join();
  }
}

double Recorder::uncommittedSessionTime() const { return dirty_ ? newest_t_s_ - last_commit_t_s_ : 0.0; }

bool Recorder::retryDue() const { return !faulting_.load(std::memory_order_relaxed) || Clock::now() >= next_retry_; }

void Recorder::waitForRetry() {
  const auto now = Clock::now();
  if (now < next_retry_) std::this_thread::sleep_for(next_retry_ - now);
}

bool Recorder::tryCommit(double t_s) {
  bool failed = true;
  std::string error = "unknown exception";
  try {
    sink_.commit();
    failed = false;
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
  }
  if (failed) {
    failed_commits_.fetch_add(1, std::memory_order_relaxed);
    const auto now = Clock::now();
    if (!faulting_.load(std::memory_order_relaxed)) {
      faulting_.store(true, std::memory_order_relaxed);
      fault_since_ = now;
      fault_reason_ = error;
      retry_delay_s_ = config_.retry_min_s;
      writeEventSafely(textEvent(newest_t_s_, EventKind::Alarm, EventCode::StorageRetry,
                                 "storage: commit failed, retrying: " + fault_reason_));
    } else {
      retry_delay_s_ = std::min(2.0 * retry_delay_s_, config_.retry_max_s);
    }
    next_retry_ = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(retry_delay_s_));
    checkFaultBound();
    return false;
  }
  commits_.fetch_add(1, std::memory_order_relaxed);
  last_commit_t_s_ = t_s;
  have_commit_time_ = true;
  dirty_ = false;
  last_commit_wall_ = Clock::now();
  if (faulting_.load(std::memory_order_relaxed)) {
    faulting_.store(false, std::memory_order_relaxed);
    // Stored with the next commit.
    const double fault_s = seconds(last_commit_wall_ - fault_since_);
    SessionEvent e =
        textEvent(newest_t_s_, EventKind::Info, EventCode::StorageRecovered,
                  "storage: commits accepted again after " + fixed(fault_s, 1) + " s; nothing buffered was lost");
    e.value = fault_s;
    writeEventSafely(e);
  }
  return true;
}

void Recorder::checkFaultBound() {
  if (!faulting_.load(std::memory_order_relaxed) || tripped_.load(std::memory_order_relaxed)) return;
  const double lasted_s = std::max(seconds(Clock::now() - fault_since_), uncommittedSessionTime());
  if (lasted_s >= config_.fault_stop_after_s) {
    declareRecordingFault("storage fault for " + fixed(lasted_s, 1) + " s: " + fault_reason_, lasted_s,
                          config_.fault_stop_after_s);
  }
}

void Recorder::declareRecordingFault(const std::string& reason, double value, double limit) {
  if (tripped_.exchange(true, std::memory_order_relaxed)) return;
  if (engine_ != nullptr) engine_->reportRecordingFault();
  SessionEvent e = textEvent(newest_t_s_, EventKind::SafetyTrip, EventCode::RecordingFault,
                             "recording fault, controlled stop: " + reason);
  e.value = value;
  e.limit = limit;
  writeEventSafely(e);
}

void Recorder::writeEventSafely(const SessionEvent& e) {
  try {
    sink_.writeEvent(e);
    events_written_.fetch_add(1, std::memory_order_relaxed);
    dirty_ = true;
  } catch (const std::exception& error) {
    declareRecordingFault(std::string("the sink refused an event: ") + error.what(), 0.0, 0.0);
  } catch (...) {
    declareRecordingFault("the sink refused an event (unknown exception)", 0.0, 0.0);
  }
}

void Recorder::writeSamplesSafely(const TelemetrySample* samples, std::size_t count) {
  try {
    sink_.writeSamples(samples, count);
    samples_.fetch_add(count, std::memory_order_relaxed);
  } catch (const std::exception& error) {
    samples_lost_.fetch_add(count, std::memory_order_relaxed);
    declareRecordingFault(std::string("the sink refused samples: ") + error.what(), static_cast<double>(count), 0.0);
  } catch (...) {
    samples_lost_.fetch_add(count, std::memory_order_relaxed);
    declareRecordingFault("the sink refused samples (unknown exception)", static_cast<double>(count), 0.0);
  }
  newest_t_s_ = samples[count - 1].t_s;
  dirty_ = true;
}

std::size_t Recorder::drainRings(bool final) {
  if (faulting_.load(std::memory_order_relaxed)) {
    // A lockstep engine waits for storage (it has no deadline) until the fault clears or trips.
    if (hold_producer_ && !final) {
      while (faulting_.load(std::memory_order_relaxed) && !tripped_.load(std::memory_order_relaxed) &&
             !stop_requested_.load(std::memory_order_acquire)) {
        waitForRetry();
        (void)tryCommit(newest_t_s_);
      }
    } else if (retryDue()) {
      (void)tryCommit(newest_t_s_);
    }
    checkFaultBound();
    if (hold_producer_ && !final && faulting_.load(std::memory_order_relaxed) &&
        !tripped_.load(std::memory_order_relaxed))
      return 0;
  }
  SessionEvent e;
  while (events_.tryPop(e)) writeEventSafely(e);
  std::size_t total = 0;
  const double eps = 1e-9;
  while (final || uncommittedSessionTime() < config_.max_buffered_s) {
    const std::size_t n = telemetry_.popBatch(batch_.data(), batch_.size());
    if (n == 0) break;
    if (!have_commit_time_) {
      last_commit_t_s_ = batch_[0].t_s;
      have_commit_time_ = true;
    }
    std::size_t begin = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (batch_[i].t_s - last_commit_t_s_ >= config_.commit_interval_s - eps && retryDue()) {
        writeSamplesSafely(batch_.data() + begin, i + 1 - begin);
        begin = i + 1;
        (void)tryCommit(batch_[i].t_s);
      }
    }
    if (begin < n) writeSamplesSafely(batch_.data() + begin, n - begin);
    total += n;
    if (hold_producer_ && !final && faulting_.load(std::memory_order_relaxed) &&
        !tripped_.load(std::memory_order_relaxed))
      break;  // the engine waits until storage accepts commits again
  }
  return total;
}

std::size_t Recorder::drain() { return drainRings(false); }

void Recorder::threadMain() noexcept {
  const auto interval = std::chrono::duration<double>(config_.commit_interval_s);
  const auto poll = std::chrono::duration<double>(config_.poll_interval_s);
  try {
    while (!stop_requested_.load(std::memory_order_acquire)) {
      drain();
      if (dirty_ && retryDue() && Clock::now() - last_commit_wall_ >= interval) (void)tryCommit(newest_t_s_);
      std::this_thread::sleep_for(poll);
    }
    drain();
  } catch (const std::exception& e) {
    thread_error_ = std::current_exception();  // read by stop() after join()
    declareRecordingFault(std::string("the recorder thread failed: ") + e.what(), 0.0, 0.0);
  } catch (...) {
    thread_error_ = std::current_exception();
    declareRecordingFault("the recorder thread failed", 0.0, 0.0);
  }
}

void Recorder::start() {
  if (thread_.joinable()) throw std::logic_error("Recorder::start: already running");
  stop_requested_.store(false, std::memory_order_release);
  thread_ = std::thread([this] { threadMain(); });
}

void Recorder::stop() {
  if (thread_.joinable()) {
    stop_requested_.store(true, std::memory_order_release);
    thread_.join();
  }
  stop_requested_.store(false, std::memory_order_release);
  if (thread_error_) {
    std::exception_ptr e = thread_error_;
    thread_error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void Recorder::finish(const SessionSummary& summary) {
  try {
    stop();
  } catch (...) {
    // A failure of the thread itself was declared a recording fault: the engine stopped and the
    // events say why. Store everything that can be stored.
  }
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config_.finish_retry_s));
  std::uint64_t lost_reported = 0;
  // Everything left in the rings, committed; storage faults retried until the deadline.
  while (true) {
    drainRings(true);
    const std::uint64_t lost = samples_lost_.load(std::memory_order_relaxed);
    if (lost != lost_reported) {
      SessionEvent e = textEvent(newest_t_s_, EventKind::Alarm, EventCode::SamplesLost,
                                 "recorder: " + std::to_string(lost) + " samples could not be stored");
      e.value = static_cast<double>(lost);
      writeEventSafely(e);
      lost_reported = samples_lost_.load(std::memory_order_relaxed);
    }
    if (tryCommit(newest_t_s_) && telemetry_.sizeApprox() == 0 && events_.sizeApprox() == 0) break;
    if (Clock::now() >= deadline) {
      throw std::runtime_error("storage: the end of the session could not be stored (" +
                               std::to_string(static_cast<long>(config_.finish_retry_s)) +
                               " s of retries): " + fault_reason_);
    }
    waitForRetry();
  }
  while (true) {
    try {
      sink_.finish(summary);
      break;
    } catch (const std::exception& e) {
      if (Clock::now() >= deadline) throw;
      fault_reason_ = e.what();
      std::this_thread::sleep_for(std::chrono::duration<double>(config_.retry_max_s));
    }
  }
}

}  // namespace ulel::session
