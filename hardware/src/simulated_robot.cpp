#include "ulel/hardware/simulated_robot.hpp"

#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>

#include "holding_brake.hpp"

namespace ulel::hardware {

using session::BackendState;
using session::BackendStatus;

const char* toString(FaultKind k) noexcept {
  switch (k) {
    case FaultKind::CommTimeout:
      return "comm-timeout";
    case FaultKind::DriveFault:
      return "drive-fault";
    case FaultKind::EncoderFreeze:
      return "encoder-freeze";
    case FaultKind::EncoderNaN:
      return "encoder-nan";
    case FaultKind::EncoderJump:
      return "encoder-jump";
    case FaultKind::Stall:
      return "stall";
    case FaultKind::LimitSwitch:
      return "limit-switch";
    case FaultKind::ExternalTorque:
      return "external-torque";
  }
  return "unknown";
}

SimulatedRobot::SimulatedRobot(const SimulatedRobotConfig& config) : config_(config) {
  if (!(std::isfinite(config.plant.control_period_s) && config.plant.control_period_s > 0.0))
    throw std::invalid_argument("SimulatedRobotConfig.plant.control_period_s must be positive");
  if (!std::isfinite(config.q0_rad.sum())) throw std::invalid_argument("SimulatedRobotConfig.q0_rad must be finite");
  if (!(std::isfinite(config.brake_bandwidth_radps) && config.brake_bandwidth_radps > 0.0))
    throw std::invalid_argument("SimulatedRobotConfig.brake_bandwidth_radps must be positive");
  for (int j = 0; j < kJoints; ++j) {
    const auto& s = config.plant.device.joints[static_cast<std::size_t>(j)];
    if (config.q0_rad[j] < s.q_min_rad || config.q0_rad[j] > s.q_max_rad)
      throw std::invalid_argument("SimulatedRobotConfig.q0_rad[" + std::to_string(j) +
                                  "] lies beyond the joint's limit switches");
  }
}

BackendStatus SimulatedRobot::configure() {
  if (state_ != BackendState::Unconfigured) {
    last_error_ = std::string("configure() needs the unconfigured state, not ") + session::toString(state_);
    return BackendStatus::NotActive;
  }
  try {
    plant_.emplace(config_.plant);
    plant_->reset(config_.q0_rad);
  } catch (const std::exception& e) {
    last_error_ = std::string("plant construction failed: ") + e.what();
    state_ = BackendState::Error;
    return BackendStatus::Error;
  }
  braked_ = {true, true, true};
  referenced_ = config_.referenced;
  brake_q_rad_ = config_.q0_rad;
  last_command_ = session::JointCommand{};
  writes_ = 0;
  state_ = BackendState::Inactive;
  last_error_.clear();
  return BackendStatus::Ok;
}

BackendStatus SimulatedRobot::activate() {
  if (state_ != BackendState::Inactive) {
    last_error_ = std::string("activate() needs the inactive state, not ") + session::toString(state_);
    return BackendStatus::NotActive;
  }
  if (config_.fail_activation) {
    last_error_ = "the simulated drives did not reach operation enabled (injected activation fault)";
    state_ = BackendState::Error;
    return BackendStatus::Error;
  }
  last_command_ = session::JointCommand{};  // zero torque, brakes engaged
  quick_stop_ = false;
  fault_code_ = {};
  state_ = BackendState::Active;
  return BackendStatus::Ok;
}

BackendStatus SimulatedRobot::deactivate() {
  if (state_ != BackendState::Active) {
    last_error_ = std::string("deactivate() needs the active state, not ") + session::toString(state_);
    return BackendStatus::NotActive;
  }
  last_command_ = session::JointCommand{};
  quick_stop_ = false;
  state_ = BackendState::Inactive;
  return BackendStatus::Ok;
}

BackendStatus SimulatedRobot::referenceAtCurrentPose() {
  if (state_ != BackendState::Inactive) {
    last_error_ = std::string("referencing needs the inactive state, not ") + session::toString(state_);
    return BackendStatus::NotActive;
  }
  referenced_ = {true, true, true};
  last_error_.clear();
  return BackendStatus::Ok;
}

BackendStatus SimulatedRobot::quickStop() noexcept {
  if (state_ != BackendState::Active) return BackendStatus::NotActive;
  quick_stop_ = true;
  return BackendStatus::Ok;
}

BackendStatus SimulatedRobot::recover() {
  if (state_ != BackendState::Error) {
    last_error_ = std::string("recover() needs the error state, not ") + session::toString(state_);
    return BackendStatus::NotActive;
  }
  state_ = plant_ ? BackendState::Inactive : BackendState::Unconfigured;
  last_error_.clear();
  return BackendStatus::Ok;
}

void SimulatedRobot::injectFault(const FaultInjection& f) {
  if (fault_count_ >= kMaxFaults) throw std::invalid_argument("injectFault: at most 8 faults can be scheduled");
  if (f.joint < 0 || f.joint >= kJoints) throw std::invalid_argument("FaultInjection.joint must be 0, 1 or 2");
  if (!std::isfinite(f.start_s) || !(f.duration_s > 0.0))
    throw std::invalid_argument("FaultInjection.start_s must be finite and duration_s positive");
  if (f.kind == FaultKind::Stall && !(f.value >= 0.0 && f.value < 10.0))
    throw std::invalid_argument("FaultInjection.value (stall seconds) must be in [0, 10)");
  if ((f.kind == FaultKind::EncoderJump || f.kind == FaultKind::ExternalTorque) && !std::isfinite(f.value))
    throw std::invalid_argument("FaultInjection.value must be finite");
  faults_[static_cast<std::size_t>(fault_count_++)] = ScheduledFault{f, false};
}

const sim::Plant& SimulatedRobot::plant() const {
  if (!plant_) throw std::logic_error("SimulatedRobot::plant: call configure() first");
  return *plant_;
}

bool SimulatedRobot::active(const FaultInjection& f) const noexcept {
  const double t = plant_ ? plant_->state().t_s : 0.0;
  const double eps = 1e-9;
  return t + eps >= f.start_s && t + eps < f.start_s + f.duration_s;
}

bool SimulatedRobot::anyActive(FaultKind kind, int joint) const noexcept {
  for (int i = 0; i < fault_count_; ++i) {
    const FaultInjection& f = faults_[static_cast<std::size_t>(i)].fault;
    if (f.kind == kind && (joint < 0 || f.joint == joint) && active(f)) return true;
  }
  return false;
}

BackendStatus SimulatedRobot::read(session::JointState& out) noexcept {
  if (state_ != BackendState::Active || !plant_) return BackendStatus::NotActive;
  for (int i = 0; i < fault_count_; ++i) {
    ScheduledFault& sf = faults_[static_cast<std::size_t>(i)];
    if (sf.fault.kind == FaultKind::Stall && !sf.served && active(sf.fault)) {
      sf.served = true;
      std::this_thread::sleep_for(std::chrono::duration<double>(sf.fault.value));
    }
  }
  if (anyActive(FaultKind::CommTimeout, -1)) {
    out = last_state_;  // stale data
    out.comm_timeout = true;
    return BackendStatus::Timeout;
  }
  const sim::PlantMeasurement& m = plant_->measurement();
  const sim::PlantState& truth = plant_->state();
  session::JointState s;
  s.q_rad = m.q_rad;
  s.dq_radps = m.dq_radps;
  for (int j = 0; j < kJoints; ++j) {
    const auto& spec = config_.plant.device.joints[static_cast<std::size_t>(j)];
    session::JointHealth& h = s.joints[static_cast<std::size_t>(j)];
    const bool freeze = anyActive(FaultKind::EncoderFreeze, j);
    if (freeze && !frozen_[static_cast<std::size_t>(j)]) {
      frozen_q_rad_[j] = last_state_.q_rad[j];
      frozen_dq_radps_[j] = last_state_.dq_radps[j];
    }
    frozen_[static_cast<std::size_t>(j)] = freeze;
    if (freeze) {
      s.q_rad[j] = frozen_q_rad_[j];
      s.dq_radps[j] = frozen_dq_radps_[j];
    }
    if (anyActive(FaultKind::EncoderJump, j)) {
      for (int i = 0; i < fault_count_; ++i) {
        const FaultInjection& f = faults_[static_cast<std::size_t>(i)].fault;
        if (f.kind == FaultKind::EncoderJump && f.joint == j && active(f)) s.q_rad[j] += f.value;
      }
    }
    if (anyActive(FaultKind::EncoderNaN, j)) s.q_rad[j] = std::numeric_limits<double>::quiet_NaN();
    h.limit_switch_low = truth.q_rad[j] <= spec.q_min_rad;
    h.limit_switch_high = truth.q_rad[j] >= spec.q_max_rad;
    for (int i = 0; i < fault_count_; ++i) {
      const FaultInjection& f = faults_[static_cast<std::size_t>(i)].fault;
      if (f.kind == FaultKind::LimitSwitch && f.joint == j && active(f)) {
        (f.value >= 0.0 ? h.limit_switch_high : h.limit_switch_low) = true;
      }
    }
    h.drive_fault = anyActive(FaultKind::DriveFault, j);
    h.brake_engaged = braked_[static_cast<std::size_t>(j)];
    if (h.drive_fault) {
      for (int i = 0; i < fault_count_; ++i) {
        const FaultInjection& f = faults_[static_cast<std::size_t>(i)].fault;
        if (f.kind != FaultKind::DriveFault || f.joint != j || !active(f)) continue;
        fault_code_[static_cast<std::size_t>(j)] =
            f.value >= 1.0 && f.value <= 65535.0 ? static_cast<std::uint16_t>(f.value) : std::uint16_t{0x1000};
      }
    }
    h.fault_code = fault_code_[static_cast<std::size_t>(j)];
    h.position_referenced = referenced_[static_cast<std::size_t>(j)];
    h.drive_state = h.drive_fault     ? session::DriveState::Fault
                    : quick_stop_     ? session::DriveState::QuickStopActive
                    : h.brake_engaged ? session::DriveState::SwitchedOn
                                      : session::DriveState::OperationEnabled;
    s.sample_time_ns[static_cast<std::size_t>(j)] = std::llround(truth.t_s * 1e9);
  }
  last_state_ = s;
  out = s;
  return BackendStatus::Ok;
}

BackendStatus SimulatedRobot::write(const session::JointCommand& command) noexcept {
  if (state_ != BackendState::Active || !plant_) return BackendStatus::NotActive;
  const bool timeout = anyActive(FaultKind::CommTimeout, -1);
  if (!timeout && !quick_stop_) last_command_ = command;     // a lost frame does not reach the drives
  if (quick_stop_) last_command_ = session::JointCommand{};  // quick stop: zero torque, brakes
  const sim::PlantState& truth = plant_->state();
  std::array<bool, kJoints> brake{};
  for (int j = 0; j < kJoints; ++j) {
    // The drive's fault reaction (fault or lost bus) engages the brake.
    brake[static_cast<std::size_t>(j)] =
        timeout || last_command_.brake_engaged[static_cast<std::size_t>(j)] || anyActive(FaultKind::DriveFault, j);
    if (brake[static_cast<std::size_t>(j)] && !braked_[static_cast<std::size_t>(j)]) brake_q_rad_[j] = truth.q_rad[j];
  }
  braked_ = brake;

  Vec3 tau = last_command_.torque_Nm;
  if (!std::isfinite(tau.sum())) tau.setZero();  // a drive rejects a non-finite set-point
  bool any_brake = false;
  for (bool b : brake) any_brake = any_brake || b;
  if (any_brake) {
    const HoldingBrake law(*plant_, config_.plant, config_.brake_bandwidth_radps);
    for (int j = 0; j < kJoints; ++j) {
      if (!brake[static_cast<std::size_t>(j)]) continue;
      tau[j] = law.holdTorqueNm(j, brake_q_rad_[j]);
    }
  }
  for (int i = 0; i < fault_count_; ++i) {
    const FaultInjection& f = faults_[static_cast<std::size_t>(i)].fault;
    if (f.kind == FaultKind::ExternalTorque && active(f)) tau[f.joint] += f.value;
  }
  plant_->step(tau);
  ++writes_;
  return timeout ? BackendStatus::Timeout : BackendStatus::Ok;
}

}  // namespace ulel::hardware
