#include "ulel/protocols/trajectory.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "test_prescriptions.hpp"
#include "ulel/protocols/protocol_error.hpp"

namespace ulel::protocols {
namespace {
using test::kDeg;
using test::motionDeg;

const model::DeviceConfig& device() {
  static const model::DeviceConfig d = model::defaultDeviceConfig();
  return d;
}

// Closed-form bounds of a rest-to-rest quintic of height h over T (independent of the
// implementation): |dq| <= 15/8 h/T, |ddq| <= 10/sqrt(3) h/T^2, |jerk| <= 60 h/T^3.
struct Bounds {
  double v = 0.0, a = 0.0, j = 0.0;
  void add(double h, double T) {
    h = std::abs(h);
    v = std::max(v, 15.0 / 8.0 * h / T);
    a = std::max(a, 10.0 / std::sqrt(3.0) * h / (T * T));
    j = std::max(j, 60.0 * h / (T * T * T));
  }
};

Bounds boundsOf(const Prescription& p, const ProtocolTrajectory& traj) {
  Bounds b;
  for (const auto& m : p.joints) {
    if (m) b.add(m->max_rad - m->min_rad, 0.5 * m->effectivePeriod_s());
  }
  for (int i = 0; i < kJoints; ++i) {
    b.add(traj.exerciseStartPose()[i] - traj.startPose()[i], traj.rampInEnd_s());
    b.add(traj.restPose()[i] - traj.sample(traj.exerciseEnd_s()).q_rad[i], traj.duration() - traj.exerciseEnd_s());
  }
  return b;
}

// Checks that q, dq, ddq do not jump across a dt step at time t.
void expectContinuousAt(const ProtocolTrajectory& traj, const Bounds& b, double t, double dt) {
  const auto s0 = traj.sample(t);
  const auto s1 = traj.sample(t + dt);
  const double slack = 1.05, eps = 1e-12;
  for (int i = 0; i < kJoints; ++i) {
    ASSERT_LE(std::abs(s1.q_rad[i] - s0.q_rad[i]), slack * b.v * dt + eps) << "q jump, joint " << i << " t=" << t;
    ASSERT_LE(std::abs(s1.dq_radps[i] - s0.dq_radps[i]), slack * b.a * dt + eps)
        << "dq jump, joint " << i << " t=" << t;
    ASSERT_LE(std::abs(s1.ddq_radps2[i] - s0.ddq_radps2[i]), slack * b.j * dt + eps)
        << "ddq jump, joint " << i << " t=" << t;
  }
}

// Every join time the prescription implies, computed from the prescription alone.
std::vector<double> joinTimes(const Prescription& p, const ProtocolTrajectory& traj) {
  std::vector<double> t = {0.0, traj.rampInEnd_s(), traj.exerciseEnd_s(), traj.duration()};
  double cursor = traj.rampInEnd_s();
  for (int set = 0; set < p.sets; ++set) {
    if (p.ordering == Ordering::Sequential) {
      for (Joint j : p.effectiveOrder()) {
        const double half = 0.5 * p.joints[static_cast<size_t>(j)]->effectivePeriod_s();
        for (int k = 0; k < 2 * p.repetitions; ++k) t.push_back(cursor += half);
      }
    } else {
      double end = cursor;
      for (const auto& m : p.joints) {
        if (!m) continue;
        const double half = 0.5 * m->effectivePeriod_s();
        for (int k = 1; k <= 2 * p.repetitions; ++k) t.push_back(cursor + k * half);
        end = std::max(end, cursor + 2 * p.repetitions * half);
      }
      cursor = end;
    }
    if (set + 1 < p.sets) t.push_back(cursor += p.rest_between_sets_s);
  }
  return t;
}

void expectC2Everywhere(const Prescription& p, const ProtocolTrajectory& traj) {
  const Bounds b = boundsOf(p, traj);
  constexpr double dt = 1e-6;
  for (double t = -0.01; t < traj.duration() + 0.01; t += 1e-3) expectContinuousAt(traj, b, t, dt);
  for (double tj : joinTimes(p, traj)) expectContinuousAt(traj, b, tj - 0.5 * dt, dt);
}

void expectDerivativesMatchFiniteDifferences(const ProtocolTrajectory& traj) {
  constexpr double h = 1e-5;
  for (double t = h; t < traj.duration(); t += 7.3e-3) {
    const auto m = traj.sample(t - h), c = traj.sample(t), pl = traj.sample(t + h);
    for (int i = 0; i < kJoints; ++i) {
      ASSERT_NEAR((pl.q_rad[i] - m.q_rad[i]) / (2 * h), c.dq_radps[i], 1e-6) << "joint " << i << " t=" << t;
      ASSERT_NEAR((pl.dq_radps[i] - m.dq_radps[i]) / (2 * h), c.ddq_radps2[i], 1e-6) << "joint " << i << " t=" << t;
    }
  }
}

TEST(ProtocolTrajectory, ContinuousInPositionVelocityAccelerationEverywhere) {
  const Prescription p = test::sequentialAll();
  const ProtocolTrajectory traj(p, Vec3(3.0 * kDeg, 100.0 * kDeg, -37.0 * kDeg), device());
  expectC2Everywhere(p, traj);
  expectDerivativesMatchFiniteDifferences(traj);
}

TEST(ProtocolTrajectory, ContinuousWithProgressiveRangeSimultaneousAndRests) {
  Prescription p = test::sequentialAll();
  p.ordering = Ordering::Simultaneous;
  p.progressive = ProgressiveRange{0.4, 3};
  p.repetitions = 4;
  const ProtocolTrajectory traj(p, Vec3(45.0 * kDeg, 12.0 * kDeg, 20.0 * kDeg), device());
  expectC2Everywhere(p, traj);
  expectDerivativesMatchFiniteDifferences(traj);
}

TEST(ProtocolTrajectory, RampInStartsWhereTheArmIsAtRest) {
  const Prescription p = test::elbowOnly();
  const Vec3 start(3.0 * kDeg, 100.0 * kDeg, -37.0 * kDeg);  // inside the limit switches, outside the margin
  const ProtocolTrajectory traj(p, start, device());
  const auto s0 = traj.sample(0.0);
  EXPECT_TRUE(s0.q_rad.isApprox(start, 1e-15));
  EXPECT_EQ(s0.dq_radps.norm(), 0.0);
  EXPECT_EQ(s0.ddq_radps2.norm(), 0.0);
  EXPECT_TRUE(traj.sample(-1.0).q_rad.isApprox(start, 1e-15));
  // At the end of the ramp-in: the exercise start, elbow at its minimum, the other joints at the rest pose.
  const auto s1 = traj.sample(traj.rampInEnd_s());
  EXPECT_NEAR(s1.q_rad[1], 30.0 * kDeg, 1e-12);
  EXPECT_NEAR(s1.q_rad[0], p.rest_pose_rad[0], 1e-12);
  EXPECT_NEAR(s1.q_rad[2], p.rest_pose_rad[2], 1e-12);
  EXPECT_LT(s1.dq_radps.norm(), 1e-12);
  // Speed-limited: the elbow travels 70° at <= 0.25 rad/s (quintic: T >= 15/8 * 70° / 0.25 = 9.16 s).
  EXPECT_GE(traj.rampInEnd_s(), 15.0 / 8.0 * 70.0 * kDeg / p.ramp_in.max_speed_radps - 1e-9);
  double vmax = 0.0;
  for (double t = 0.0; t <= traj.rampInEnd_s(); t += 1e-3)
    vmax = std::max(vmax, traj.sample(t).dq_radps.cwiseAbs().maxCoeff());
  EXPECT_LE(vmax, p.ramp_in.max_speed_radps * (1 + 1e-9));
  EXPECT_GT(vmax, 0.99 * p.ramp_in.max_speed_radps);  // and not needlessly slow
}

TEST(ProtocolTrajectory, RampInLastsAtLeastTheMinimumDuration) {
  Prescription p = test::elbowOnly();
  p.ramp_in.min_duration_s = 4.0;
  const ProtocolTrajectory still(p, Vec3(p.rest_pose_rad[0], 30.0 * kDeg, p.rest_pose_rad[2]), device());
  EXPECT_DOUBLE_EQ(still.rampInEnd_s(), 4.0);
  p.ramp_in.min_duration_s = 0.0;
  const ProtocolTrajectory none(p, Vec3(p.rest_pose_rad[0], 30.0 * kDeg, p.rest_pose_rad[2]), device());
  EXPECT_DOUBLE_EQ(none.rampInEnd_s(), 0.0);
  EXPECT_EQ(none.phaseAt(0.0).phase, Phase::Exercise);
}

TEST(ProtocolTrajectory, RampOutEndsAtRestPoseAtRest) {
  const Prescription p = test::sequentialAll();
  const ProtocolTrajectory traj(p, Vec3(0.0, 50.0 * kDeg, 0.0), device());
  for (double t : {traj.duration(), traj.duration() + 10.0}) {
    const auto s = traj.sample(t);
    EXPECT_TRUE(s.q_rad.isApprox(p.rest_pose_rad, 1e-12));
    EXPECT_EQ(s.dq_radps.norm(), 0.0);
    EXPECT_EQ(s.ddq_radps2.norm(), 0.0);
  }
  EXPECT_GE(traj.duration() - traj.exerciseEnd_s(), p.ramp_out.min_duration_s);
}

TEST(ProtocolTrajectory, NeverLeavesTheValidatedRange) {
  Prescription p = test::sequentialAll();
  p.progressive = ProgressiveRange{0.5, 2};
  PatientRange patient;
  patient.joints[1] = JointRange{20.0 * kDeg, 100.0 * kDeg};
  const Vec3 start(2.0 * kDeg, 108.0 * kDeg, 39.0 * kDeg);
  const ProtocolTrajectory traj(p, start, device(), patient);
  for (double t = 0.0; t <= traj.duration(); t += 1e-3) {
    const Vec3 q = traj.sample(t).q_rad;
    for (int i = 0; i < kJoints; ++i) {
      const JointRange band = allowedRange(device(), patient, {}, i);
      // During the ramp-in the reference lies between where the arm is and the band.
      const double lo = t < traj.rampInEnd_s() ? std::min(band.min_rad, start[i]) : band.min_rad;
      const double hi = t < traj.rampInEnd_s() ? std::max(band.max_rad, start[i]) : band.max_rad;
      ASSERT_GE(q[i], lo - 1e-12) << jointName(i) << " t=" << t;
      ASSERT_LE(q[i], hi + 1e-12) << jointName(i) << " t=" << t;
      if (t >= traj.rampInEnd_s() && t <= traj.exerciseEnd_s()) {
        const auto& m = *p.joints[static_cast<size_t>(i)];
        ASSERT_GE(q[i], m.min_rad - 1e-12);
        ASSERT_LE(q[i], m.max_rad + 1e-12);
      }
    }
  }
}

TEST(ProtocolTrajectory, RespectsThePrescribedPeakSpeed) {
  Prescription p = test::elbowOnly();
  p.joints[1]->period_s.reset();
  p.joints[1]->peak_speed_radps = 20.0 * kDeg;
  const ProtocolTrajectory traj(p, Vec3(p.rest_pose_rad[0], 30.0 * kDeg, p.rest_pose_rad[2]), device());
  // Period follows from the peak speed: 3.75 * 60° / 20°/s = 11.25 s per cycle, 3 cycles.
  EXPECT_NEAR(traj.exerciseEnd_s() - traj.rampInEnd_s(), 3 * 11.25, 1e-9);
  double vmax = 0.0;
  for (double t = traj.rampInEnd_s(); t <= traj.exerciseEnd_s(); t += 1e-3)
    vmax = std::max(vmax, std::abs(traj.sample(t).dq_radps[1]));
  EXPECT_LE(vmax, 20.0 * kDeg * (1 + 1e-9));
  EXPECT_GT(vmax, 0.999 * 20.0 * kDeg);
}

TEST(ProtocolTrajectory, SequentialJointsMoveOneAtATimeInOrder) {
  const Prescription p = test::sequentialAll();  // shoulder 10 s, elbow 8 s, wrist 8 s; 2 reps, 2 sets, 5 s rest
  const ProtocolTrajectory traj(p, Vec3(10.0 * kDeg, 20.0 * kDeg, -30.0 * kDeg), device());
  const double t0 = traj.rampInEnd_s();
  struct Slot {
    double begin, end;
    int joint;
  };
  std::vector<Slot> slots;
  double t = t0;
  for (int set = 0; set < 2; ++set) {
    slots.push_back({t, t + 20.0, 0});
    slots.push_back({t + 20.0, t + 36.0, 1});
    slots.push_back({t + 36.0, t + 52.0, 2});
    t += 52.0 + (set == 0 ? 5.0 : 0.0);
  }
  EXPECT_NEAR(traj.exerciseEnd_s(), t0 + 2 * 52.0 + 5.0, 1e-9);
  for (const Slot& s : slots) {
    for (double u = s.begin + 0.01; u < s.end; u += 0.05) {
      const auto r = traj.sample(u);
      for (int i = 0; i < kJoints; ++i) {
        if (i != s.joint) {
          ASSERT_EQ(r.dq_radps[i], 0.0) << jointName(i) << " moves during " << jointName(s.joint);
        }
      }
      const PhaseInfo ph = traj.phaseAt(u);
      ASSERT_EQ(ph.phase, Phase::Exercise);
      ASSERT_EQ(ph.active_joint, s.joint);
    }
    // The active joint reaches its prescribed maximum in the middle of its first cycle.
    const double half = 0.5 * p.joints[static_cast<size_t>(s.joint)]->effectivePeriod_s();
    EXPECT_NEAR(traj.sample(s.begin + half).q_rad[s.joint], p.joints[static_cast<size_t>(s.joint)]->max_rad, 1e-12);
    EXPECT_GT(std::abs(traj.sample(s.begin + 0.5 * half).dq_radps[s.joint]), 0.1);
  }
  // The rest between the sets holds every joint still.
  const double rest_begin = t0 + 52.0;
  for (double u = rest_begin + 0.01; u < rest_begin + 5.0; u += 0.1) {
    EXPECT_EQ(traj.sample(u).dq_radps.norm(), 0.0);
    EXPECT_EQ(traj.phaseAt(u).phase, Phase::SetRest);
    EXPECT_EQ(traj.phaseAt(u).set_index, 0);
  }
  EXPECT_EQ(traj.phaseAt(rest_begin + 5.01).set_index, 1);
}

TEST(ProtocolTrajectory, CustomSequentialOrderIsFollowed) {
  Prescription p = test::sequentialAll();
  p.order = {Joint::Wrist, Joint::Shoulder, Joint::Elbow};
  p.sets = 1;
  const ProtocolTrajectory traj(p, Vec3(10.0 * kDeg, 20.0 * kDeg, -30.0 * kDeg), device());
  const double t0 = traj.rampInEnd_s();
  EXPECT_EQ(traj.phaseAt(t0 + 1.0).active_joint, 2);   // wrist: 16 s
  EXPECT_EQ(traj.phaseAt(t0 + 17.0).active_joint, 0);  // shoulder: 20 s
  EXPECT_EQ(traj.phaseAt(t0 + 37.0).active_joint, 1);  // elbow: 16 s
  EXPECT_NEAR(traj.exerciseEnd_s(), t0 + 52.0, 1e-9);
}

TEST(ProtocolTrajectory, ProgressiveRangeWidensToTheFullRange) {
  Prescription p = test::elbowOnly();  // 30°..90°, 8 s
  p.progressive = ProgressiveRange{0.5, 3};
  p.repetitions = 5;
  const ProtocolTrajectory traj(p, Vec3(p.rest_pose_rad[0], 30.0 * kDeg, p.rest_pose_rad[2]), device());
  const double centre = 60.0 * kDeg, a = 30.0 * kDeg;
  // The first turning point (the exercise start) is at half the excursion.
  EXPECT_NEAR(traj.exerciseStartPose()[1], centre - 0.5 * a, 1e-12);
  // Per cycle: the excursion (max - min over the cycle, sampled densely) grows, then stays full.
  std::vector<double> excursion;
  for (int c = 0; c < p.repetitions; ++c) {
    double lo = 1e9, hi = -1e9;
    for (double u = 0.0; u <= 8.0; u += 1e-3) {
      const double q = traj.sample(traj.rampInEnd_s() + 8.0 * c + u).q_rad[1];
      lo = std::min(lo, q);
      hi = std::max(hi, q);
    }
    excursion.push_back(hi - lo);
  }
  EXPECT_LT(excursion[0], 2.0 * a * 0.8);
  EXPECT_LT(excursion[0], excursion[1]);
  EXPECT_LT(excursion[1], excursion[2]);
  EXPECT_NEAR(excursion[3], 2.0 * a, 1e-9);
  EXPECT_NEAR(excursion[4], 2.0 * a, 1e-9);
}

TEST(ProtocolTrajectory, SimultaneousJointsStartTogetherAndTheLongestEndsTheSet) {
  Prescription p = test::sequentialAll();
  p.ordering = Ordering::Simultaneous;
  p.sets = 1;
  const ProtocolTrajectory traj(p, Vec3(10.0 * kDeg, 20.0 * kDeg, -30.0 * kDeg), device());
  const auto s = traj.sample(traj.rampInEnd_s() + 1.0);
  for (int i = 0; i < kJoints; ++i) EXPECT_GT(std::abs(s.dq_radps[i]), 1e-3) << jointName(i);
  EXPECT_NEAR(traj.exerciseEnd_s() - traj.rampInEnd_s(), 20.0, 1e-9);  // shoulder: 2 x 10 s
  EXPECT_EQ(traj.sample(traj.rampInEnd_s() + 17.0).dq_radps[1], 0.0);  // elbow done after 16 s
  EXPECT_EQ(traj.phaseAt(traj.rampInEnd_s() + 1.0).active_joint, -1);
}

TEST(ProtocolTrajectory, PhasesAndBoundaries) {
  const Prescription p = test::elbowOnly();
  const ProtocolTrajectory traj(p, Vec3(0.2, 0.5, 0.1), device());
  ASSERT_LT(0.0, traj.rampInEnd_s());
  ASSERT_LT(traj.rampInEnd_s(), traj.exerciseEnd_s());
  ASSERT_LT(traj.exerciseEnd_s(), traj.duration());
  EXPECT_NEAR(traj.exerciseEnd_s() - traj.rampInEnd_s(), 3 * 8.0, 1e-9);
  EXPECT_EQ(traj.phaseAt(0.5 * traj.rampInEnd_s()).phase, Phase::RampIn);
  EXPECT_EQ(traj.phaseAt(traj.rampInEnd_s() + 1e-9).phase, Phase::Exercise);
  EXPECT_EQ(traj.phaseAt(traj.rampInEnd_s() + 1e-9).set_index, 0);
  EXPECT_EQ(traj.phaseAt(traj.exerciseEnd_s() + 1e-9).phase, Phase::RampOut);
  EXPECT_EQ(traj.phaseAt(traj.duration()).phase, Phase::Finished);
  EXPECT_STREQ(phaseName(Phase::SetRest), "set-rest");
}

TEST(ProtocolTrajectory, RefusesInvalidPrescriptionsAndStartPosesOutsideTheDevice) {
  Prescription bad = test::elbowOnly();
  bad.joints[1]->min_rad = 5.0 * kDeg;
  EXPECT_THROW(ProtocolTrajectory(bad, Vec3(0.0, 0.5, 0.0), device()), ProtocolError);
  try {
    ProtocolTrajectory traj(test::elbowOnly(), Vec3(0.0, 5.0 * kDeg, 0.0), device());
    FAIL() << "expected ProtocolError";
  } catch (const ProtocolError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("elbow: the arm's start pose 5.0° is outside the device range"));
  }
  EXPECT_THROW(ProtocolTrajectory(test::elbowOnly(), Vec3(0.0, std::nan(""), 0.0), device()), ProtocolError);
}

}  // namespace
}  // namespace ulel::protocols
