#pragma once
// What other threads may read of a running session: trivially copyable copies
// the RT thread publishes at the end of every cycle (through a Seqlock), so a
// GUI or service thread never reads the RT thread's own fields.
#include <array>
#include <cstdint>
#include <type_traits>

#include "ulel/session/phase.hpp"
#include "ulel/session/safety_supervisor.hpp"
#include "ulel/types.hpp"

namespace ulel::session {

/// The command the RT thread last wrote to the backend.
struct CommandSnapshot {
  std::array<double, kJoints> torque_Nm{};  ///< after the safety supervisor
  std::array<bool, kJoints> brake_engaged{true, true, true};
};
static_assert(std::is_trivially_copyable_v<CommandSnapshot>);

/// The safety supervisor's verdict of the last cycle, as the engine applied it.
struct SupervisorSnapshot {
  std::uint64_t cycle = 0;  ///< cycles completed when it was published (0: none yet)
  Phase phase = Phase::Idle;
  SupervisionScope scope = SupervisionScope::Passive;
  SafetyAction action = SafetyAction::None;  ///< the supervisor's verdict this cycle
  SafetyRule rule = SafetyRule::None;        ///< the rule behind it (first of the most severe)
  std::int8_t joint = -1;                    ///< its joint, -1 if not joint-specific
  double value = 0.0, limit = 0.0;           ///< the offending value and its bound (SI)
  std::uint32_t flags = 0;  ///< active rules this cycle, incl. the sticky emergency stop and the spasm rule
};
static_assert(std::is_trivially_copyable_v<SupervisorSnapshot>);

}  // namespace ulel::session
