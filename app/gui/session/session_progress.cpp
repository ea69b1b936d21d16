#include "gui/session/session_progress.hpp"

#include <algorithm>
#include <cmath>

namespace ulel::app {

namespace {
bool following(session::Phase p) noexcept {
  return p == session::Phase::RampIn || p == session::Phase::Exercise || p == session::Phase::RampOut;
}
bool same(const protocols::PhaseInfo& a, const protocols::PhaseInfo& b) noexcept {
  return a.phase == b.phase && a.set_index == b.set_index && a.active_joint == b.active_joint;
}
}  // namespace

SessionProgressTracker::SessionProgressTracker(const protocols::Prescription& prescription,
                                               const protocols::ProtocolTrajectory& trajectory)
    : prescription_(prescription), trajectory_(trajectory) {}

void SessionProgressTracker::add(const session::TelemetrySample& s) noexcept {
  if (last_t_s_ && following(s.phase) && following(phase_)) reference_s_ += std::max(0.0, s.t_s - *last_t_s_);
  last_t_s_ = s.t_s;
  phase_ = s.phase;
  // The engine's phase anchors the estimate: the exercise starts where the ramp-in ends, the
  // ramp-out where the exercise ends (10 ms samples would otherwise leave it just short).
  if (s.phase == session::Phase::Exercise) reference_s_ = std::max(reference_s_, trajectory_.rampInEnd_s());
  if (s.phase == session::Phase::RampOut) reference_s_ = std::max(reference_s_, trajectory_.exerciseEnd_s());
}

double SessionProgressTracker::blockStart_s(double t_s, const protocols::PhaseInfo& info) const noexcept {
  // The blocks (phase, set, joint) are contiguous and each occurs once: bisect for the first
  // time at which the block holds, to 1 ms.
  double lo = 0.0, hi = t_s;
  if (same(trajectory_.phaseAt(lo), info)) return lo;
  while (hi - lo > 1e-3) {
    const double mid = 0.5 * (lo + hi);
    (same(trajectory_.phaseAt(mid), info) ? hi : lo) = mid;
  }
  return hi;
}

SessionProgress SessionProgressTracker::progress() const noexcept {
  SessionProgress p;
  p.phase = phase_;
  p.sets = prescription_.sets;
  p.repetitions = prescription_.repetitions;
  p.reference_s = std::min(reference_s_, trajectory_.duration());
  p.time_left_s = std::max(0.0, trajectory_.duration() - p.reference_s);
  const protocols::PhaseInfo info = trajectory_.phaseAt(p.reference_s);
  p.protocol_phase = info.phase;
  p.active_joint = info.active_joint;
  if (info.set_index >= 0) p.set = info.set_index + 1;
  if (info.phase != protocols::Phase::Exercise) return p;
  // The period that paces the block: the moving joint's, or the slowest joint's (simultaneous).
  double period_s = 0.0;
  for (int j = 0; j < kJoints; ++j) {
    const auto& m = prescription_.joints[static_cast<std::size_t>(j)];
    if (!m || (info.active_joint >= 0 && info.active_joint != j)) continue;
    period_s = std::max(period_s, m->effectivePeriod_s());
  }
  if (!(period_s > 0.0)) return p;
  const double into = p.reference_s - blockStart_s(p.reference_s, info);
  p.repetition = std::clamp(static_cast<int>(std::floor(into / period_s)) + 1, 1, prescription_.repetitions);
  return p;
}

}  // namespace ulel::app
