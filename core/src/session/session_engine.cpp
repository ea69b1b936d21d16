// Session engine: construction, lifecycle, the two clock loops and the summary. The OS
// primitives they use are in periodic_clock.cpp and realtime_thread.cpp.
#include "ulel/session/session_engine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>

#include "ulel/session/periodic_clock.hpp"
#include "ulel/session/realtime_thread.hpp"
#include "ulel/session/recorder.hpp"

namespace ulel::session {

SessionEngine::SessionEngine(RobotBackend& backend, control::Controller& controller,
                             observe::InteractionObserver* observer, const SessionPlan& plan,
                             const SafetyConfig& safety, const EngineConfig& config)
    : backend_(backend),
      controller_(controller),
      observer_(observer),
      plan_(plan),
      supervisor_(safety),
      config_(config),
      telemetry_(std::make_unique<TelemetryRing>()),
      events_(std::make_unique<EventRing>()) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(config.period_s)) throw std::invalid_argument("EngineConfig.period_s must be positive");
  if (!(std::isfinite(config.pre_checks_s) && config.pre_checks_s >= 0.0))
    throw std::invalid_argument("EngineConfig.pre_checks_s must be finite and >= 0");
  if (!positive(config.start_tolerance_rad))
    throw std::invalid_argument("EngineConfig.start_tolerance_rad must be positive");
  if (!positive(config.brake_release_timeout_s))
    throw std::invalid_argument("EngineConfig.brake_release_timeout_s must be positive");
  if (!positive(config.brake_engage_timeout_s))
    throw std::invalid_argument("EngineConfig.brake_engage_timeout_s must be positive");
  if (!positive(config.pause_decel_s)) throw std::invalid_argument("EngineConfig.pause_decel_s must be positive");
  if (!positive(config.resume_s)) throw std::invalid_argument("EngineConfig.resume_s must be positive");
  if (!positive(config.stop_min_s)) throw std::invalid_argument("EngineConfig.stop_min_s must be positive");
  if (!positive(config.controlled_stop_s))
    throw std::invalid_argument("EngineConfig.controlled_stop_s must be positive");
  if (!(std::isfinite(config.controlled_stop_hold_s) && config.controlled_stop_hold_s >= 0.0))
    throw std::invalid_argument("EngineConfig.controlled_stop_hold_s must be finite and >= 0");
  if (!(std::isfinite(config.max_session_s) && config.max_session_s >= 0.0))
    throw std::invalid_argument("EngineConfig.max_session_s must be finite and >= 0 (0: unlimited)");
  for (int j = 0; j < kJoints; ++j) {
    if (!positive(config.ramp_speed_radps[j]) || !positive(config.ramp_accel_radps2[j]))
      throw std::invalid_argument("EngineConfig.ramp_speed_radps / ramp_accel_radps2[" + std::to_string(j) +
                                  "] must be positive");
  }
  if (std::fabs(backend.period_s() - config.period_s) > 1e-12)
    throw std::invalid_argument("EngineConfig.period_s differs from the backend's period");
  if (auto error = validate(plan, supervisor_)) throw std::invalid_argument("SessionPlan: " + *error);
  if (safety.spasm.enabled) spasm_.emplace(safety.spasm);
}

SessionEngine::~SessionEngine() {
  if (worker_.joinable()) {
    post(SessionCommand::EmergencyStop);
    worker_.join();
  }
}

CommandRefusal SessionEngine::request(SessionCommand c) noexcept {
  const CommandRefusal r = commandRefusal(c, phase());
  if (r != CommandRefusal::None) return r;
  if (!mailbox_.post(c) && c != SessionCommand::EmergencyStop) return CommandRefusal::MailboxFull;
  return CommandRefusal::None;
}

void SessionEngine::prepare() {
  if (prepared_) return;
  if (backend_.state() == BackendState::Error)
    throw LatchedBackendFault(std::string("the robot reports a latched fault that needs acknowledging first: ") +
                              backend_.lastError());
  if (backend_.state() == BackendState::Unconfigured && backend_.configure() != BackendStatus::Ok)
    throw std::runtime_error(std::string("backend configure failed: ") + backend_.lastError());
  if (backend_.state() == BackendState::Inactive && backend_.activate() != BackendStatus::Ok)
    throw std::runtime_error(std::string("backend activate failed: ") + backend_.lastError());
  JointState s;
  if (backend_.read(s) != BackendStatus::Ok) s = JointState{};  // the pre-checks will fail on health
  measured_ = s;
  last_ref_ = trajectory::ReferenceSample{};
  last_ref_.q_rad = s.q_rad;
  controller_.reset(s.q_rad);
  if (observer_ != nullptr) observer_->reset(s.q_rad, s.dq_radps);
  if (spasm_) spasm_->reset();
  engageBrakes();
  publish(SafetyVerdict{}, 0);
  prepared_ = true;
}

JointCommand SessionEngine::lastCommand() const noexcept {
  const CommandSnapshot c = command_snapshot_.read();
  JointCommand out;
  for (int j = 0; j < kJoints; ++j) out.torque_Nm[j] = c.torque_Nm[static_cast<std::size_t>(j)];
  out.brake_engaged = c.brake_engaged;
  return out;
}

/// RT-safe: two Seqlock writes and one atomic store.
void SessionEngine::publish(const SafetyVerdict& v, std::uint32_t flags) noexcept {
  CommandSnapshot c;
  for (int j = 0; j < kJoints; ++j) c.torque_Nm[static_cast<std::size_t>(j)] = command_.torque_Nm[j];
  c.brake_engaged = command_.brake_engaged;
  command_snapshot_.write(c);
  SupervisorSnapshot sv;
  sv.cycle = cycle_;
  sv.phase = phase_;
  sv.scope = scope();
  sv.action = v.action;
  sv.rule = v.rule;
  sv.joint = v.joint;
  sv.value = v.value;
  sv.limit = v.limit;
  sv.flags = flags;
  supervisor_snapshot_.write(sv);
  // Release: a reader that acquires this count also sees the snapshots above.
  cycles_published_.store(cycle_, std::memory_order_release);
}

std::size_t SessionEngine::lockRtMemory() noexcept {
  // The top of this thread's stack, the engine object and the two rings.
  const LockedRegion regions[] = {stackTop(kRtStackLockBytes),
                                  {this, sizeof(*this)},
                                  {telemetry_.get(), sizeof(TelemetryRing)},
                                  {events_.get(), sizeof(EventRing)}};
  static_assert(std::size(regions) == std::tuple_size_v<decltype(locked_)>);
  std::size_t total = 0;
  int error = 0;
  for (std::size_t i = 0; i < std::size(regions); ++i) {
    if (const int e = lockRegion(regions[i]); e == 0) {  // mlock also faults the pages in
      locked_[i] = regions[i];
      total += regions[i].bytes;
    } else {
      error = e;
    }
  }
  const bool all = error == 0;
  memory_locked_ = all;
  SessionEvent m = all ? makeEvent(0.0, EventKind::Info, EventCode::MemoryLocked,
                                   "realtime: RT thread memory locked (stack, engine, rings)")
                       : makeEvent(0.0, EventKind::Alarm, EventCode::MemlockDenied, "realtime: mlock not permitted");
  m.value = all ? static_cast<double>(total) : static_cast<double>(error);
  emit(m);
  return total;
}

void SessionEngine::unlockRtMemory() noexcept {
  for (LockedRegion& r : locked_) unlockRegion(r);
}

BackendStatus SessionEngine::acknowledgeBackendFault() {
  if (worker_.joinable() || prepared_)
    throw std::logic_error("acknowledgeBackendFault: only before the session starts");
  if (backend_.state() != BackendState::Error) return BackendStatus::Ok;
  return backend_.recover();
}

bool SessionEngine::stepCycle() noexcept {
  if (finished_ || terminal() || interrupted_) return false;
  const double t0 = monotonicSeconds();
  cycle(0.0);
  compute_.record(1e6 * (monotonicSeconds() - t0));
  if (config_.max_cycles != 0 && cycle_ >= config_.max_cycles && !terminal()) interrupted_ = true;
  return !terminal() && !interrupted_;
}

SessionSummary SessionEngine::runLockstep(Recorder* recorder, const std::atomic<bool>* stop_requested) {
  prepare();
  post(SessionCommand::Start);
  bool stop_posted = false;
  while (stepCycle()) {
    if (recorder != nullptr && (cycle_ & 63u) == 0) recorder->drain();
    if (stop_requested != nullptr && !stop_posted && stop_requested->load(std::memory_order_relaxed))
      stop_posted = post(SessionCommand::Stop);
  }
  finish();
  if (recorder != nullptr) recorder->drain();
  return summary_;
}

void SessionEngine::start(bool auto_start) {
  if (worker_.joinable() || finished_) throw std::logic_error("SessionEngine::start: already started");
  prepare();
  if (auto_start) post(SessionCommand::Start);
  running_.store(true, std::memory_order_release);
  if (config_.clock == ClockMode::WallClock) {
    worker_ = std::thread([this] { runWallClock(); });
  } else {
    worker_ = std::thread([this] { runLockstepThread(); });
  }
}

SessionSummary SessionEngine::join() {
  if (worker_.joinable()) worker_.join();
  return finish();
}

void SessionEngine::runLockstepThread() noexcept {
  // Lockstep has no deadline, so the loop may wait for the recorder: it never
  // lets the telemetry ring fill (which would drop samples and make two runs differ).
  while (true) {
    // After a recording fault the recorder may be gone: finish the controlled stop regardless.
    while ((telemetry_->sizeApprox() > TelemetryRing::capacity() * 3 / 4 ||
            events_->sizeApprox() > EventRing::capacity() / 2) &&
           !recording_fault_.load(std::memory_order_acquire)) {
      std::this_thread::yield();
    }
    if (!stepCycle()) break;
    if (phase_ == Phase::Idle) std::this_thread::yield();
  }
  running_.store(false, std::memory_order_release);
}

void SessionEngine::runWallClock() noexcept {
  if (config_.request_realtime) {
    const int rc = requestFifoScheduling(config_.rt_priority);
    realtime_ = rc == 0;
    SessionEvent e = realtime_ ? makeEvent(0.0, EventKind::Info, EventCode::SchedFifo, "realtime: SCHED_FIFO obtained")
                               : makeEvent(0.0, EventKind::Alarm, EventCode::SchedFifoDenied,
                                           "realtime: SCHED_FIFO not permitted, running under SCHED_OTHER");
    e.value = realtime_ ? static_cast<double>(config_.rt_priority) : static_cast<double>(rc);
    emit(e);
    (void)lockRtMemory();
  } else {
    emit(makeEvent(0.0, EventKind::Info, EventCode::RealtimeNotRequested,
                   "realtime: not requested, running under SCHED_OTHER"));
  }
  prefaultStack();

  PeriodicClock clock(config_.period_s);
  double skipped_s = 0.0;
  while (true) {
    const double lateness_s = clock.wait();
    latency_.record(1e6 * lateness_s);
    // The watchdog sees how late this cycle is against the schedule, including
    // the time skipped by a resynchronisation after the previous cycle.
    cycle(lateness_s + skipped_s);
    const PeriodicClock::CycleEnd end = clock.endCycle();
    compute_.record(1e6 * end.busy_s);
    skipped_s = end.skipped_s;
    if (end.overrun_s > 0.0) {
      ++overruns_;
      ++consecutive_overruns_;
    } else {
      consecutive_overruns_ = 0;
    }
    if (config_.max_cycles != 0 && cycle_ >= config_.max_cycles && !terminal()) interrupted_ = true;
    if (terminal() || interrupted_) break;
  }
  unlockRtMemory();
  running_.store(false, std::memory_order_release);
}

void SessionEngine::fillTiming(TimingStatistics& t) const noexcept {
  t.latency_p50_us = latency_.percentile(0.5);
  t.latency_p99_us = latency_.percentile(0.99);
  t.latency_p999_us = latency_.percentile(0.999);
  t.latency_max_us = latency_.max();
  t.compute_p50_us = compute_.percentile(0.5);
  t.compute_p99_us = compute_.percentile(0.99);
  t.compute_max_us = compute_.max();
  t.cycles = cycle_;
  t.overruns = overruns_;
  t.dropped_samples = telemetry_->dropped();
  t.dropped_events = events_->dropped();
  t.realtime_scheduling = realtime_;
  t.memory_locked = memory_locked_;
}

void SessionEngine::engageBrakesBeforeDisable() {
  // The last cycle's sample answers the command before it: read first, then hold until the feedback.
  const JointCommand hold{};  // zero torque, brakes engaged
  const auto max_cycles = static_cast<long>(std::ceil(config_.brake_engage_timeout_s / config_.period_s - 1e-9));
  // A lost link (comm timeout, or samples missing several cycles in a row) cannot bring the feedback: the
  // wait ends at once with the alarm (the drives' own abort-connection option stops them on the bus loss).
  constexpr int kMaxMissingSamples = 3;
  int missing = 0;
  JointState s;
  for (long k = 0;; ++k) {
    const BackendStatus r = backend_.read(s);
    if (r == BackendStatus::NotActive || r == BackendStatus::Error) return;
    missing = r == BackendStatus::Timeout ? missing + 1 : 0;
    const bool link_lost = s.comm_timeout || missing > kMaxMissingSamples;
    int released = -1;
    for (int j = kJoints - 1; j >= 0; --j)
      if (!s.joints[static_cast<std::size_t>(j)].brake_engaged) released = j;
    if (r == BackendStatus::Ok && released < 0) return;
    if (k >= max_cycles || link_lost) {
      SessionEvent e =
          makeEvent(static_cast<double>(cycle_ + static_cast<std::uint64_t>(k)) * config_.period_s, EventKind::Alarm,
                    EventCode::BrakeNotEngaged, "brake not engaged before the drives were disabled");
      e.joint = static_cast<std::int8_t>(released);
      e.value = static_cast<double>(k) * config_.period_s;
      e.limit = config_.brake_engage_timeout_s;
      emit(e);
      return;
    }
    if (backend_.write(hold) != BackendStatus::Ok) return;
    if (config_.clock == ClockMode::WallClock)
      std::this_thread::sleep_for(std::chrono::duration<double>(config_.period_s));  // not RT: paced by sleeping
  }
}

SessionSummary SessionEngine::finish() {
  if (finished_) return summary_;
  finished_ = true;
  if (prepared_ && backend_.state() == BackendState::Active) engageBrakesBeforeDisable();
  if (prepared_ && backend_.state() == BackendState::Active && backend_.deactivate() != BackendStatus::Ok) {
    emit(makeEvent(static_cast<double>(cycle_) * config_.period_s, EventKind::Alarm, EventCode::DeactivateFailed,
                   "backend deactivate failed: ", backend_.lastError()));
  }
  SessionSummary& s = summary_;
  switch (phase_) {
    case Phase::Completed:
      s.status = SessionStatus::Completed;
      break;
    case Phase::Stopped:
      s.status = SessionStatus::Stopped;
      break;
    case Phase::Faulted:
      s.status = terminal() ? SessionStatus::Faulted : SessionStatus::Interrupted;
      break;
    default:
      s.status = SessionStatus::Interrupted;
      break;
  }
  s.duration_s = static_cast<double>(cycle_) * config_.period_s;
  const metrics::TrackingSummary tr = tracking_.summary();
  s.rte_percent = tr.rte_percent;
  s.mcv_Nm = tr.mcv_Nm;
  s.tau_h_rms_Nm = tau_h_.rms();
  s.tau_h_peak_Nm = tau_h_.peak();
  s.samples = cycle_;
  fillTiming(s.timing);
  return summary_;
}

}  // namespace ulel::session
