#include "ulel/session/recorder.hpp"

#include <cmath>
#include <stdexcept>

namespace ulel::session {

Recorder::Recorder(TelemetryRing& telemetry, EventRing& events, SessionSink& sink, const RecorderConfig& config)
    : telemetry_(telemetry), events_(events), sink_(sink), config_(config) {
  if (!(std::isfinite(config.commit_interval_s) && config.commit_interval_s > 0.0))
    throw std::invalid_argument("RecorderConfig.commit_interval_s must be positive");
  if (!(std::isfinite(config.poll_interval_s) && config.poll_interval_s > 0.0))
    throw std::invalid_argument("RecorderConfig.poll_interval_s must be positive");
  if (config.batch_size == 0) throw std::invalid_argument("RecorderConfig.batch_size must be at least 1");
  batch_.resize(config.batch_size);
  last_commit_wall_ = std::chrono::steady_clock::now();
}

Recorder::~Recorder() {
  if (thread_.joinable()) {
    stop_requested_.store(true, std::memory_order_release);
    thread_.join();
  }
}

void Recorder::commit(double t_s) {
  sink_.commit();
  commits_.fetch_add(1, std::memory_order_relaxed);
  last_commit_t_s_ = t_s;
  have_commit_time_ = true;
  dirty_ = false;
  last_commit_wall_ = std::chrono::steady_clock::now();
}

std::size_t Recorder::drain() {
  SessionEvent e;
  while (events_.tryPop(e)) {
    sink_.writeEvent(e);
    events_written_.fetch_add(1, std::memory_order_relaxed);
    dirty_ = true;
  }
  std::size_t total = 0;
  const double eps = 1e-9;
  while (true) {
    const std::size_t n = telemetry_.popBatch(batch_.data(), batch_.size());
    if (n == 0) break;
    if (!have_commit_time_) {
      last_commit_t_s_ = batch_[0].t_s;
      have_commit_time_ = true;
    }
    std::size_t begin = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (batch_[i].t_s - last_commit_t_s_ >= config_.commit_interval_s - eps) {
        sink_.writeSamples(batch_.data() + begin, i + 1 - begin);
        samples_.fetch_add(i + 1 - begin, std::memory_order_relaxed);
        begin = i + 1;
        commit(batch_[i].t_s);
      }
    }
    if (begin < n) {
      sink_.writeSamples(batch_.data() + begin, n - begin);
      samples_.fetch_add(n - begin, std::memory_order_relaxed);
      dirty_ = true;
    }
    total += n;
  }
  return total;
}

void Recorder::threadMain() noexcept {
  const auto interval = std::chrono::duration<double>(config_.commit_interval_s);
  const auto poll = std::chrono::duration<double>(config_.poll_interval_s);
  try {
    while (!stop_requested_.load(std::memory_order_acquire)) {
      drain();
      if (dirty_ && std::chrono::steady_clock::now() - last_commit_wall_ >= interval) commit(last_commit_t_s_);
      std::this_thread::sleep_for(poll);
    }
    drain();
  } catch (...) {
    thread_error_ = std::current_exception();  // read by stop() after join()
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
  if (thread_error_) {
    std::exception_ptr e = thread_error_;
    thread_error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void Recorder::finish(const SessionSummary& summary) {
  stop();
  drain();
  commit(last_commit_t_s_);
  sink_.finish(summary);
}

}  // namespace ulel::session
