#pragma once
// Test-only pieces for the session engine tests in core (which cannot link
// ulel::hardware): a tiny fake robot (nominal forward dynamics, ideal brakes,
// settable faults), a PD + gravity controller, a momentum observer, a cosine
// exercise trajectory and a recording sink.
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <thread>
#include <vector>

#include "ulel/control/controller.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/model/dynamics.hpp"
#include "ulel/observe/observer.hpp"
#include "ulel/session/robot_backend.hpp"
#include "ulel/session/telemetry.hpp"
#include "ulel/trajectory/reference.hpp"

namespace ulel::session::testing {

/// A fake robot: semi-implicit Euler on model::forwardDynamics with chi_nom,
/// ideal brakes (lock q, dq = 0), and fault switches the test sets between cycles.
class FakeBackend final : public RobotBackend {
 public:
  explicit FakeBackend(const Vec3& q0 = Vec3(0.3, 1.0, 0.0)) : q_(q0) {}

  // Faults (set by the test between cycles).
  bool comm_timeout = false;
  int drive_fault_joint = -1;
  std::uint16_t drive_fault_code = 0;  ///< the faulted drive's error code (JointHealth::fault_code)
  int limit_switch_joint = -1;
  int unreferenced_joint = -1;  ///< this joint reports position_referenced false (incremental encoder not homed)
  int nan_joint = -1;
  int jump_joint = -1;
  double jump_rad = 0.0;
  Vec3 external_Nm = Vec3::Zero();
  std::atomic<double> stall_s{0.0};  ///< the next read() blocks this long (once); settable from any thread
  /// The next late_reads reads are late: Timeout without comm_timeout, and garbage (NaN) in the
  /// sample, which the engine must not use.
  int late_reads = 0;
  /// A fault the backend latched (e.g. a drive fault before this session): state Error until recover().
  void latchFault() { state_ = BackendState::Error; }
  int recovers = 0;  ///< recover() calls
  /// Brake feedback: each joint's brake_engaged follows its command this many writes late (0: at once).
  int brake_delay_writes = 0;
  int brake_never_releases_joint = -1;  ///< this joint's brake always reports engaged
  int brake_never_engages_joint = -1;   ///< this joint's brake always reports released
  /// The brake feedback when deactivate() came (all engaged = true; unset = no deactivate()).
  std::optional<bool> feedback_engaged_at_deactivate;
  int quick_stops = 0;      ///< quickStop() calls
  long quick_stop_at = -1;  ///< writes() when the first quickStop() came (-1: none)

  BackendStatus configure() override { return to(BackendState::Unconfigured, BackendState::Inactive); }
  BackendStatus activate() override { return to(BackendState::Inactive, BackendState::Active); }
  BackendStatus deactivate() override {
    if (state_ == BackendState::Active) {
      bool all = true;
      for (int j = 0; j < kJoints; ++j) all = all && feedbackEngaged(j);
      feedback_engaged_at_deactivate = all;
    }
    return to(BackendState::Active, BackendState::Inactive);
  }
  BackendStatus recover() override {
    ++recovers;
    return to(BackendState::Error, BackendState::Inactive);
  }
  BackendStatus quickStop() noexcept override {
    if (state_ != BackendState::Active) return BackendStatus::NotActive;
    if (quick_stops++ == 0) quick_stop_at = writes_;
    return BackendStatus::Ok;
  }
  BackendState state() const noexcept override { return state_; }
  const char* lastError() const noexcept override { return ""; }
  double period_s() const noexcept override { return 1e-3; }
  const char* name() const noexcept override { return "fake"; }

  BackendStatus read(JointState& out) noexcept override {
    if (state_ != BackendState::Active) return BackendStatus::NotActive;
    if (late_reads > 0) {
      --late_reads;
      out.q_rad = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
      out.dq_radps = out.q_rad;
      out.comm_timeout = false;
      return BackendStatus::Timeout;
    }
    if (const double stall = stall_s.exchange(0.0); stall > 0.0) {
      std::this_thread::sleep_for(std::chrono::duration<double>(stall));
    }
    out = JointState{};
    out.q_rad = q_;
    out.dq_radps = dq_;
    if (nan_joint >= 0) out.q_rad[nan_joint] = std::numeric_limits<double>::quiet_NaN();
    if (jump_joint >= 0) out.q_rad[jump_joint] += jump_rad;
    for (int j = 0; j < kJoints; ++j) {
      out.joints[static_cast<std::size_t>(j)].position_referenced = j != unreferenced_joint;
      out.joints[static_cast<std::size_t>(j)].drive_state =
          quick_stops > 0 ? DriveState::QuickStopActive
                          : (last_.brake_engaged[j] ? DriveState::SwitchedOn : DriveState::OperationEnabled);
    }
    if (drive_fault_joint >= 0) {
      JointHealth& h = out.joints[static_cast<std::size_t>(drive_fault_joint)];
      h.drive_fault = true;
      h.drive_state = DriveState::Fault;
      h.fault_code = drive_fault_code;
    }
    if (limit_switch_joint >= 0) out.joints[static_cast<std::size_t>(limit_switch_joint)].limit_switch_high = true;
    for (int j = 0; j < kJoints; ++j) out.joints[static_cast<std::size_t>(j)].brake_engaged = feedbackEngaged(j);
    out.comm_timeout = comm_timeout;
    return comm_timeout ? BackendStatus::Timeout : BackendStatus::Ok;
  }

  BackendStatus write(const JointCommand& command) noexcept override {
    if (state_ != BackendState::Active) return BackendStatus::NotActive;
    last_ = command;
    brake_history_[static_cast<std::size_t>(writes_ % kHistory)] = command.brake_engaged;
    ++writes_;
    const double h = 0.25e-3;
    for (int k = 0; k < 4; ++k) {
      const Vec3 ddq = model::forwardDynamics(device_.geometry, device_.chi, device_.reflectedInertia(), q_, dq_,
                                              (quick_stops > 0 ? Vec3::Zero() : command.torque_Nm) + external_Nm);
      dq_ += h * ddq;
      for (int j = 0; j < kJoints; ++j) {
        if (command.brake_engaged[static_cast<std::size_t>(j)]) dq_[j] = 0.0;  // ideal brake
      }
      q_ += h * dq_;
    }
    return BackendStatus::Ok;
  }

  const JointCommand& lastCommand() const noexcept { return last_; }
  const Vec3& trueQ() const noexcept { return q_; }
  long writes() const noexcept { return writes_; }

 private:
  BackendStatus to(BackendState from, BackendState next) {
    if (state_ != from) return BackendStatus::NotActive;
    state_ = next;
    return BackendStatus::Ok;
  }
  /// The brake as it reports itself: the command brake_delay_writes writes ago (engaged before any).
  bool feedbackEngaged(int j) const noexcept {
    if (j == brake_never_releases_joint) return true;
    if (j == brake_never_engages_joint) return false;
    const long n = writes_ - brake_delay_writes;
    if (n <= 0) return true;
    return brake_history_[static_cast<std::size_t>((n - 1) % kHistory)][static_cast<std::size_t>(j)];
  }
  static constexpr long kHistory = 64;
  std::array<std::array<bool, kJoints>, kHistory> brake_history_{};
  model::DeviceConfig device_ = model::defaultDeviceConfig();
  BackendState state_ = BackendState::Unconfigured;
  Vec3 q_, dq_ = Vec3::Zero();
  JointCommand last_{};
  long writes_ = 0;
};

/// u = G_nom(q) + Kp (q_d - q) + Kd (dq_d - dq) + M_nom ddq_d.
class TestPdController final : public control::Controller {
 public:
  void reset(const Vec3&) noexcept override {}
  Vec3 update(const control::ControlInput& in) noexcept override {
    const Vec3 e = in.ref.q_rad - in.q_rad;
    const Vec3 de = in.ref.dq_radps - in.dq_radps;
    const Mat3 M = model::addReflectedInertia(model::inertiaMatrix(device_.geometry, device_.chi, in.q_rad),
                                              device_.reflectedInertia());
    return model::gravityVector(device_.geometry, device_.chi, in.q_rad) + M * in.ref.ddq_radps2 + kp_.cwiseProduct(e) +
           kd_.cwiseProduct(de);
  }
  const char* name() const noexcept override { return "test-pd"; }
  /// Without integral action the arm settles within Coulomb friction Fc / Kp of a held
  /// pose (chi_nom Fc = 3.1, 1.81, 0.33 N·m): the bound for position checks, +1 mrad.
  static Vec3 restOffsetBound() {
    const Chi chi = model::nominalChi();
    return Vec3(chi[13] / 600.0, chi[14] / 300.0, chi[15] / 40.0) + Vec3::Constant(1e-3);
  }

 private:
  model::DeviceConfig device_ = model::defaultDeviceConfig();
  Vec3 kp_ = Vec3(600.0, 300.0, 40.0), kd_ = Vec3(120.0, 50.0, 4.0);
};

/// Generalised-momentum observer (De Luca): r = K (p - int(tau + C^T dq - G - D + r)),
/// p = (M + Ia) dq, with the nominal model. Test-only reference implementation.
class TestMomentumObserver final : public observe::InteractionObserver {
 public:
  void reset(const Vec3& q0, const Vec3& dq0) noexcept override {
    est_ = observe::ObserverEstimate{};
    est_.q_rad = q0;
    est_.dq_radps = dq0;
    integral_ = momentum(q0, dq0);
  }
  const observe::ObserverEstimate& update(const observe::ObserverInput& in) noexcept override {
    const auto& geo = device_.geometry;
    const Mat3 C = model::coriolisMatrix(geo, device_.chi, in.q_rad, in.dq_radps);
    const Vec3 beta = model::gravityVector(geo, device_.chi, in.q_rad) +
                      model::frictionVector(device_.chi, in.dq_radps) - C.transpose() * in.dq_radps;
    integral_ += in.dt_s * (in.tau_cmd_Nm - beta + est_.tau_h_Nm);
    est_.tau_h_Nm = gain_ * (momentum(in.q_rad, in.dq_radps) - integral_);
    est_.q_rad = in.q_rad;
    est_.dq_radps = in.dq_radps;
    return est_;
  }
  const observe::ObserverEstimate& estimate() const noexcept override { return est_; }
  const char* name() const noexcept override { return "momentum-test"; }

 private:
  Vec3 momentum(const Vec3& q, const Vec3& dq) const noexcept {
    return model::addReflectedInertia(model::inertiaMatrix(device_.geometry, device_.chi, q),
                                      device_.reflectedInertia()) *
           dq;
  }
  model::DeviceConfig device_ = model::defaultDeviceConfig();
  observe::ObserverEstimate est_{};
  Vec3 integral_ = Vec3::Zero();
  double gain_ = 50.0;
};

/// q_d(t) = q0 + a (1 - cos(w t)) / 2 for t in [0, duration] (whole periods: ends at q0, at rest).
class CosineExercise final : public trajectory::ReferenceTrajectory {
 public:
  CosineExercise(const Vec3& q0, const Vec3& amplitude, double period_s, int periods)
      : q0_(q0), a_(amplitude), w_(2.0 * std::numbers::pi / period_s), duration_(period_s * periods) {}
  trajectory::ReferenceSample sample(double t) const noexcept override {
    if (t < 0.0) t = 0.0;
    if (t > duration_) t = duration_;
    trajectory::ReferenceSample s;
    s.q_rad = q0_ + 0.5 * a_ * (1.0 - std::cos(w_ * t));
    s.dq_radps = 0.5 * a_ * w_ * std::sin(w_ * t);
    s.ddq_radps2 = 0.5 * a_ * w_ * w_ * std::cos(w_ * t);
    return s;
  }
  double duration() const noexcept override { return duration_; }

 private:
  Vec3 q0_, a_;
  double w_, duration_;
};

/// Records everything; remembers the last sample time at each commit.
class RecordingSink final : public SessionSink {
 public:
  void writeSamples(const TelemetrySample* s, std::size_t n) override { samples.insert(samples.end(), s, s + n); }
  void writeEvent(const SessionEvent& e) override { events.push_back(e); }
  void commit() override {
    commit_times_s.push_back(samples.empty() ? 0.0 : samples.back().t_s);
    committed_samples.push_back(samples.size());
  }
  void finish(const SessionSummary& s) override {
    summary = s;
    finished = true;
  }
  std::vector<TelemetrySample> samples;
  std::vector<SessionEvent> events;
  std::vector<double> commit_times_s;
  std::vector<std::size_t> committed_samples;
  SessionSummary summary{};
  bool finished = false;
};

}  // namespace ulel::session::testing
