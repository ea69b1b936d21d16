#pragma once
// Small helpers the engine's RT files share (session_cycle, session_motion, session_commands).
#include "ulel/session/phase.hpp"
#include "ulel/trajectory/reference.hpp"

namespace ulel::session::detail {

/// At rest at q.
inline trajectory::ReferenceSample atRest(const Vec3& q) noexcept {
  trajectory::ReferenceSample s;
  s.q_rad = q;
  return s;
}

/// Faster than this (any joint) counts as moving: a move to rest decelerates first.
inline constexpr double kMovingThreshold_radps = 1e-3;

/// The phases that follow the plan's reference.
inline bool following(Phase p) noexcept { return p == Phase::RampIn || p == Phase::Exercise || p == Phase::RampOut; }

}  // namespace ulel::session::detail
