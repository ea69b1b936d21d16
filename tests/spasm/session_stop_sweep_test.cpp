// Stop is always a stop: on every example protocol, with the patient's range set to the
// protocol's own turning points (the reference reaches the range's edge), a Stop pressed at
// any of 20 instants over one whole period of the protocol ends the session Stopped, without
// a safety trip (the ramp to rest never leaves the range). Whole sessions as `ulel session run`
// wires them, in lockstep on the simulated robot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "spasm_session_rig.hpp"
#include "ulel/angles.hpp"
#include "ulel/protocols/trajectory.hpp"

namespace {
using namespace ulel;
using namespace ulel::spasm_testing;

constexpr int kSteps = 20;
// The session's own safety configuration (app::buildSimulatedSession): the measured arm may pass the
// range's edge by app::kRomTrackingTolerance_rad (1°); the reference gets none. The reference reaches the
// edge at each turning point, and the simulated arm tracks it within a fraction of a degree (at 0.3°
// the sequential protocol tripped before any Stop, at 0.5° during the stop).
static_assert(app::kRomTrackingTolerance_rad >= degToRad(0.75));

/// The patient's range on each moving joint: the protocol's turning points. Where the rest pose
/// (the session's start and end) lies on or beyond a turning point, that side leaves it 1° of room
/// (a measured rest pose right on the edge would fail the pre-checks); the top edge is always the
/// protocol's own.
database::Patient patientAtTheProtocolsEdges(const protocols::Prescription& p) {
  constexpr double kRestRoom_rad = degToRad(1.0);
  database::Patient patient = spasm_testing::patient(1.71, 74.0);
  for (int j = 0; j < kJoints; ++j) {
    const auto& m = p.joints[static_cast<std::size_t>(j)];
    if (!m) continue;
    const double rest = p.rest_pose_rad[j];
    const double lo = rest <= m->min_rad + 1e-9 ? rest - kRestRoom_rad : m->min_rad;
    const double hi = rest >= m->max_rad - 1e-9 ? rest + kRestRoom_rad : m->max_rad;
    patient.data.prescribed_range[static_cast<std::size_t>(j)] = database::JointRange{lo, hi};
  }
  return patient;
}

/// One period of the protocol: the moving joint with the longest cycle, centred where that
/// joint first reaches the top of its range (reference time, from the start of the ramp-in).
struct Window {
  int joint = -1;
  double centre_s = 0.0, period_s = 0.0;
};

Window protocolPeriod(const protocols::ProtocolTrajectory& traj, const protocols::Prescription& p) {
  Window best;
  constexpr double dt = 1e-3;
  for (int j = 0; j < kJoints; ++j) {
    const auto& m = p.joints[static_cast<std::size_t>(j)];
    if (!m) continue;
    double first = -1.0, second = -1.0;
    bool left_top = false;
    for (double t = traj.rampInEnd_s(); t < traj.exerciseEnd_s() && second < 0.0; t += dt) {
      const bool at_top = traj.sample(t).q_rad[j] >= m->max_rad - 1e-6;
      if (at_top && first < 0.0) first = t;
      if (!at_top && first >= 0.0) left_top = true;
      if (at_top && left_top) second = t;
    }
    if (first < 0.0 || second < 0.0) continue;
    if (second - first > best.period_s) best = Window{j, first, second - first};
  }
  return best;
}

struct StopRun {
  session::SessionSummary summary;
  std::vector<session::SessionEvent> events;
  bool stop_accepted = false;
  [[nodiscard]] std::string log() const {
    SpasmRun r;
    r.events = events;
    return r.log();
  }
};

/// The session, stopped once its reference time reaches stop_ref_s.
StopRun runAndStop(const protocols::Prescription& prescription, const database::Patient& patient, double stop_ref_s) {
  app::SessionSetup setup = app::buildSimulatedSession(patient, prescription, app::SessionOptions{});
  session::EngineConfig ec;
  session::SessionEngine engine(*setup.robot, *setup.controller, setup.observer.get(), setup.plan, setup.safety, ec);
  Sink sink;
  session::Recorder recorder(engine, sink);
  engine.prepare();
  (void)engine.post(session::SessionCommand::Start);
  const auto stop_after = static_cast<std::uint64_t>(std::llround(stop_ref_s / ec.period_s));
  const auto max_cycles = static_cast<std::uint64_t>((stop_ref_s + 120.0) / ec.period_s);
  std::uint64_t following_from = 0;
  bool following = false, posted = false;
  StopRun run;
  while (engine.stepCycle() && engine.cycles() < max_cycles) {
    const session::Phase ph = engine.phase();
    if (!following && (ph == session::Phase::RampIn || ph == session::Phase::Exercise)) {
      following = true;  // the reference starts on this cycle
      following_from = engine.cycles() - 1;
    }
    if (following && !posted && engine.cycles() - following_from >= stop_after) {
      posted = engine.request(session::SessionCommand::Stop) == session::CommandRefusal::None;
      run.stop_accepted = posted;
      if (!posted) break;
    }
    if ((engine.cycles() & 63u) == 0) {
      recorder.drain();
      sink.samples.clear();
    }
  }
  run.summary = engine.finish();
  recorder.drain();
  run.events = sink.events;
  return run;
}

class StopSweep : public ::testing::TestWithParam<const char*> {};

TEST_P(StopSweep, AStopAnywhereInOnePeriodEndsStoppedWithoutASafetyTrip) {
  const protocols::Prescription prescription = example(GetParam());
  const database::Patient patient = patientAtTheProtocolsEdges(prescription);
  const app::SessionSetup probe = app::buildSimulatedSession(patient, prescription, app::SessionOptions{});
  const Window w = protocolPeriod(*probe.trajectory, prescription);
  ASSERT_GE(w.joint, 0) << "no joint of the protocol reaches the top of its range twice";
  const auto& edge = probe.safety.joints[static_cast<std::size_t>(w.joint)];
  // The patient's range is what the supervisor enforces on the swept joint, and the protocol reaches it.
  ASSERT_DOUBLE_EQ(edge.patient_max_rad, prescription.joints[static_cast<std::size_t>(w.joint)]->max_rad);
  std::printf("%s: %s, period %.2f s around %.2f s\n", GetParam(), protocols::jointName(w.joint), w.period_s,
              w.centre_s);
  std::string failures;
  int failed = 0;
  for (int k = 0; k < kSteps; ++k) {
    const double stop_s = w.centre_s - 0.5 * w.period_s + w.period_s * k / kSteps;
    const StopRun run = runAndStop(prescription, patient, stop_s);
    const auto trip = std::find_if(run.events.begin(), run.events.end(), [](const session::SessionEvent& e) {
      return e.kind == session::EventKind::SafetyTrip;
    });
    const bool ok =
        run.stop_accepted && run.summary.status == session::SessionStatus::Stopped && trip == run.events.end();
    if (ok) continue;
    ++failed;
    failures += "Stop at " + std::to_string(stop_s) + " s: " + session::toString(run.summary.status) +
                (trip != run.events.end() ? std::string(", ") + trip->message.data() : std::string()) + "\n";
    if (failed == 1) failures += run.log();
  }
  EXPECT_EQ(failed, 0) << failures;
}

INSTANTIATE_TEST_SUITE_P(ExampleProtocols, StopSweep, ::testing::ValuesIn(kExamples),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string name = param.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
