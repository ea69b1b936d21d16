#include "ulel/protocols/validation.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "test_prescriptions.hpp"
#include "ulel/protocols/protocol_error.hpp"

namespace ulel::protocols {
namespace {
using test::kDeg;
using test::motionDeg;
using ::testing::HasSubstr;

const model::DeviceConfig& device() {
  static const model::DeviceConfig d = model::defaultDeviceConfig();
  return d;
}

std::vector<std::string> messages(const std::vector<ValidationIssue>& issues) {
  std::vector<std::string> out;
  for (const auto& i : issues) out.push_back(i.message);
  return out;
}

TEST(ProtocolValidation, WellFormedPrescriptionsPass) {
  EXPECT_THAT(messages(validate(test::elbowOnly(), device())), ::testing::IsEmpty());
  EXPECT_THAT(messages(validate(test::sequentialAll(), device())), ::testing::IsEmpty());
}

TEST(ProtocolValidation, ThesisElbowBelowLimitSwitchIsRefusedNamingJointAndBound) {
  // Erratum 7: eq. 4.29 sends the elbow down to pi/6 - pi/10 = 12° (the model card says ~6°; either way
  // it is inside the 5° margin of the 10° limit switch) and a 6° minimum is below the switch itself.
  Prescription p = test::elbowOnly();
  p.joints[1]->min_rad = std::numbers::pi / 6.0 - std::numbers::pi / 10.0;
  auto issues = validate(p, device());
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].message, "elbow: minimum 12.0° is below the device limit 15.0° (10.0° + 5.0° margin)");
  EXPECT_EQ(issues[0].field, "joints.elbow.min_rad");
  p.joints[1]->min_rad = 6.0 * kDeg;
  issues = validate(p, device());
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].message, "elbow: minimum 6.0° is below the device limit 15.0° (10.0° + 5.0° margin)");
  EXPECT_EQ(issues[0].field, "joints.elbow.min_rad");
}

TEST(ProtocolValidation, MarginIsConfigurable) {
  Prescription p = test::elbowOnly();
  p.joints[1]->min_rad = 12.0 * kDeg;  // inside 10°..110° but within the default 5° margin
  EXPECT_EQ(validate(p, device()).size(), 1u);
  ValidationLimits two_degrees;
  two_degrees.range_margin_rad = 2.0 * kDeg;
  EXPECT_TRUE(validate(p, device(), {}, two_degrees).empty());
}

TEST(ProtocolValidation, OneIssuePerViolationNamingEachJoint) {
  Prescription p = test::sequentialAll();
  p.joints[0]->max_rad = 95.0 * kDeg;   // shoulder above 90° - 5°
  p.joints[2]->min_rad = -45.0 * kDeg;  // wrist below -40° + 5°
  p.joints[2]->max_rad = 38.0 * kDeg;   // wrist above 40° - 5°
  const auto m = messages(validate(p, device()));
  EXPECT_THAT(m, ::testing::UnorderedElementsAre(
                     "shoulder: maximum 95.0° is above the device limit 85.0° (90.0° - 5.0° margin)",
                     "wrist: minimum -45.0° is below the device limit -35.0° (-40.0° + 5.0° margin)",
                     "wrist: maximum 38.0° is above the device limit 35.0° (40.0° - 5.0° margin)"));
}

TEST(ProtocolValidation, PatientRangeNarrowerThanDeviceIsEnforced) {
  Prescription p = test::elbowOnly();  // elbow 30°..90°: inside the device band 15°..105°
  PatientRange patient;
  patient.joints[1] = JointRange{40.0 * kDeg, 80.0 * kDeg};
  p.rest_pose_rad[1] = 60.0 * kDeg;
  const auto m = messages(validate(p, device(), patient));
  EXPECT_THAT(m,
              ::testing::UnorderedElementsAre("elbow: minimum 30.0° is below the patient's prescribed minimum 40.0°",
                                              "elbow: maximum 90.0° is above the patient's prescribed maximum 80.0°"));
  // The same range within the patient's limits passes.
  p.joints[1] = motionDeg(40.0, 80.0, 8.0);
  EXPECT_TRUE(validate(p, device(), patient).empty());
  // The rest pose (held by the arm after ramp-out) is checked too.
  p.rest_pose_rad[1] = 20.0 * kDeg;
  EXPECT_THAT(messages(validate(p, device(), patient)),
              ::testing::ElementsAre("elbow: rest pose 20.0° is below the patient's prescribed minimum 40.0°"));
}

TEST(ProtocolValidation, APatientRecordsRangesBecomeThePatientRangeJointByJoint) {
  struct StoredRange {  // as a patient record holds them (database::JointRange)
    double min_rad, max_rad;
  };
  std::array<std::optional<StoredRange>, kJoints> stored{};
  stored[1] = StoredRange{40.0 * kDeg, 80.0 * kDeg};
  const PatientRange r = patientRangeFrom(stored);
  EXPECT_FALSE(r.joints[0].has_value());
  ASSERT_TRUE(r.joints[1].has_value());
  EXPECT_EQ(r.joints[1]->min_rad, 40.0 * kDeg);
  EXPECT_EQ(r.joints[1]->max_rad, 80.0 * kDeg);
  EXPECT_FALSE(r.joints[2].has_value());
}

TEST(ProtocolValidation, SpeedCapsClinicalAndNominal) {
  Prescription p = test::elbowOnly();  // 60° excursion
  // Peak speed of a quintic half cycle: 3.75 * 60° / T. T = 4.5 s -> 50°/s > 45°/s cap.
  p.joints[1]->period_s = 4.5;
  EXPECT_THAT(messages(validate(p, device())),
              ::testing::ElementsAre("elbow: peak speed 50.0°/s exceeds the clinical cap 45.0°/s"));
  // A lenient clinical cap above the device's nominal speed: the nominal speed binds.
  ValidationLimits lenient;
  lenient.clinical_speed_cap_radps = 1000.0 * kDeg;
  p.joints[0] = motionDeg(10.0, 80.0, 1.0);  // 3.75 * 70 / 1 = 262.5°/s > 18.39 rpm = 110.3°/s
  EXPECT_THAT(messages(validate(p, device(), {}, lenient)),
              ::testing::ElementsAre("shoulder: peak speed 262.5°/s exceeds the device nominal speed 110.3°/s"));
  // Prescribing the peak speed directly is checked the same way.
  Prescription q = test::elbowOnly();
  q.joints[1]->period_s.reset();
  q.joints[1]->peak_speed_radps = 50.0 * kDeg;
  EXPECT_THAT(messages(validate(q, device())),
              ::testing::ElementsAre("elbow: peak speed 50.0°/s exceeds the clinical cap 45.0°/s"));
  q.joints[1]->peak_speed_radps = 30.0 * kDeg;
  EXPECT_TRUE(validate(q, device()).empty());
}

TEST(ProtocolValidation, NonsenseIsRefusedAndAllProblemsReported) {
  Prescription p = test::elbowOnly();
  p.joints[1]->period_s = 0.0;
  p.repetitions = 0;
  p.sets = 0;
  p.controller = "magic";
  p.observer = "crystal-ball";
  p.rest_between_sets_s = std::numeric_limits<double>::quiet_NaN();
  const auto issues = validate(p, device());
  std::vector<std::string> fields;
  for (const auto& i : issues) fields.push_back(i.field);
  EXPECT_THAT(fields, ::testing::UnorderedElementsAre("joints.elbow.period_s", "repetitions", "sets", "controller",
                                                      "observer", "rest_between_sets_s"));
  for (const auto& i : issues) {
    if (i.field == "controller") {
      EXPECT_THAT(i.message, HasSubstr("\"magic\""));
    }
    if (i.field == "joints.elbow.period_s") {
      EXPECT_THAT(i.message, HasSubstr("elbow"));
    }
  }
}

TEST(ProtocolValidation, AbsurdSessionLengthsAreRefused) {
  Prescription p = test::elbowOnly();
  p.repetitions = 1001;
  p.sets = 101;
  EXPECT_THAT(messages(validate(p, device())),
              ::testing::UnorderedElementsAre("repetitions must be between 1 and 1000 (got 1001)",
                                              "sets must be between 1 and 100 (got 101)"));
}

TEST(ProtocolValidation, ZeroAmplitudeNoJointNonFiniteAndPaceAmbiguity) {
  Prescription p = test::elbowOnly();
  p.joints[1]->max_rad = p.joints[1]->min_rad;
  EXPECT_THAT(messages(validate(p, device())), ::testing::ElementsAre(HasSubstr("elbow: amplitude is 0")));

  Prescription none = test::elbowOnly();
  none.joints[1].reset();
  EXPECT_THAT(messages(validate(none, device())), ::testing::ElementsAre(HasSubstr("no joint moves")));

  Prescription nan = test::elbowOnly();
  nan.joints[1]->max_rad = std::numeric_limits<double>::infinity();
  EXPECT_THAT(messages(validate(nan, device())),
              ::testing::ElementsAre(HasSubstr("elbow: minimum and maximum must be finite")));

  Prescription both = test::elbowOnly();
  both.joints[1]->peak_speed_radps = 0.3;
  EXPECT_THAT(messages(validate(both, device())), ::testing::ElementsAre(HasSubstr("exactly one")));

  Prescription inverted = test::elbowOnly();
  std::swap(inverted.joints[1]->min_rad, inverted.joints[1]->max_rad);
  EXPECT_THAT(messages(validate(inverted, device())),
              ::testing::ElementsAre("elbow: maximum 30.0° is below minimum 90.0°"));
}

TEST(ProtocolValidation, SequentialOrderMustListEachMovingJointOnce) {
  Prescription p = test::sequentialAll();
  p.order = {Joint::Wrist, Joint::Wrist, Joint::Shoulder};
  EXPECT_THAT(
      messages(validate(p, device())),
      ::testing::UnorderedElementsAre("wrist: listed twice in order", "elbow: moves but is missing from order"));
  p.order = {Joint::Wrist, Joint::Elbow, Joint::Shoulder};
  EXPECT_TRUE(validate(p, device()).empty());
}

TEST(ProtocolValidation, ProgressiveRangeAndRampLimitsAreChecked) {
  Prescription p = test::elbowOnly();
  p.progressive = ProgressiveRange{1.5, 0};
  p.ramp_in.max_speed_radps = -1.0;
  p.ramp_out.max_accel_radps2 = 0.0;
  std::vector<std::string> fields;
  for (const auto& i : validate(p, device())) fields.push_back(i.field);
  EXPECT_THAT(fields, ::testing::UnorderedElementsAre("progressive_range.start_fraction", "progressive_range.cycles",
                                                      "ramp_in.max_speed_radps", "ramp_out.max_accel_radps2"));
  // A ramp speed above the clinical cap is refused for every joint it would exceed.
  Prescription fast = test::elbowOnly();
  fast.ramp_out.max_speed_radps = 60.0 * kDeg;
  EXPECT_EQ(validate(fast, device()).size(), 3u);
}

TEST(ProtocolValidation, ThrowingConvenienceListsEveryIssue) {
  Prescription p = test::elbowOnly();
  p.joints[1]->min_rad = 5.0 * kDeg;
  p.controller = "nope";
  try {
    validateOrThrow(p, device());
    FAIL() << "expected ProtocolError";
  } catch (const ProtocolError& e) {
    EXPECT_THAT(e.what(), HasSubstr("elbow: minimum 5.0° is below the device limit 15.0°"));
    EXPECT_THAT(e.what(), HasSubstr("unknown controller \"nope\""));
  }
  EXPECT_NO_THROW(validateOrThrow(test::elbowOnly(), device()));
}

}  // namespace
}  // namespace ulel::protocols
