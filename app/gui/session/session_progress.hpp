#pragma once
// Where a running session is in its protocol, for the session screen: the protocol phase, the
// set and the repetition, and the time left, from the display telemetry and the session's
// reference trajectory (protocols/trajectory.hpp).
//
// The reference's own clock runs only while the arm follows it (ramp-in, exercise, ramp-out);
// the tracker estimates it as the session time spent in those phases. A spasm hold inside the
// exercise moves the arm back and holds while this estimate keeps running, so during and after a
// spasm the repetition and the time left are estimates ("about"); a pause is exact.
// GUI thread only; no allocation per sample.
#include <optional>

#include "ulel/protocols/prescription.hpp"
#include "ulel/protocols/trajectory.hpp"
#include "ulel/session/phase.hpp"
#include "ulel/session/telemetry.hpp"

namespace ulel::app {

struct SessionProgress {
  session::Phase phase = session::Phase::Idle;
  protocols::Phase protocol_phase = protocols::Phase::RampIn;
  int set = 0;         ///< 1-based set during the exercise and rests between sets, 0 otherwise
  int sets = 0;        ///< the protocol's sets
  int repetition = 0;  ///< 1-based repetition of the moving joint (sequential) or set (simultaneous); 0 outside
  int repetitions = 0;
  int active_joint = -1;     ///< the joint moving alone (sequential), -1 otherwise
  double reference_s = 0.0;  ///< estimated time along the reference
  double time_left_s = 0.0;  ///< estimated, >= 0
};

class SessionProgressTracker {
 public:
  /// Both must outlive the tracker (the SessionService owns them).
  SessionProgressTracker(const protocols::Prescription& prescription, const protocols::ProtocolTrajectory& trajectory);

  /// One display sample (t_s increasing).
  void add(const session::TelemetrySample& s) noexcept;
  [[nodiscard]] SessionProgress progress() const noexcept;

 private:
  [[nodiscard]] double blockStart_s(double t_s, const protocols::PhaseInfo& info) const noexcept;

  const protocols::Prescription& prescription_;
  const protocols::ProtocolTrajectory& trajectory_;
  std::optional<double> last_t_s_;
  session::Phase phase_ = session::Phase::Idle;
  double reference_s_ = 0.0;
};

}  // namespace ulel::app
