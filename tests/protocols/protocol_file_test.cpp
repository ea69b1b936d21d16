#include "ulel/protocols/protocol_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "test_prescriptions.hpp"

namespace ulel::protocols {
namespace {
using nlohmann::json;
using test::kDeg;
using ::testing::HasSubstr;

json minimalDoc() {
  return json::parse(R"({
    "format": "ulel-protocol", "version": 1, "id": "p1", "name": "Minimal", "mode": "sequential",
    "joints": {"elbow": {"min_deg": 30, "max_deg": 90, "period_s": 8}},
    "repetitions": 3, "controller": "aitsmc", "observer": "smo", "rest_pose_deg": [10, 45, 0]
  })");
}

std::string errorOf(const std::string& text) {
  try {
    (void)parseProtocol(text);
  } catch (const ProtocolError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(ProtocolFile, MinimalDocumentParsesWithUnitsConverted) {
  const Prescription p = parseProtocol(minimalDoc().dump());
  EXPECT_EQ(p.id, "p1");
  EXPECT_EQ(p.ordering, Ordering::Sequential);
  ASSERT_TRUE(p.joints[1].has_value());
  EXPECT_FALSE(p.joints[0].has_value());
  EXPECT_DOUBLE_EQ(p.joints[1]->min_rad, 30.0 * kDeg);
  EXPECT_DOUBLE_EQ(p.joints[1]->max_rad, 90.0 * kDeg);
  EXPECT_EQ(p.joints[1]->period_s, 8.0);
  EXPECT_DOUBLE_EQ(p.rest_pose_rad[1], 45.0 * kDeg);
  // Defaults of the optional fields.
  EXPECT_EQ(p.sets, 1);
  EXPECT_EQ(p.rest_between_sets_s, 0.0);
  EXPECT_FALSE(p.progressive.has_value());
  EXPECT_EQ(p.ramp_in, RampLimits{});
  EXPECT_EQ(p.notes, "");
}

TEST(ProtocolFile, CentreAmplitudeAndPeakSpeedForms) {
  json doc = minimalDoc();
  doc["joints"]["elbow"] = {{"centre_rad", 1.0}, {"amplitude_deg", 20.0}, {"peak_speed_degps", 15.0}};
  const Prescription p = parseProtocol(doc.dump());
  EXPECT_DOUBLE_EQ(p.joints[1]->min_rad, 1.0 - 20.0 * kDeg);
  EXPECT_DOUBLE_EQ(p.joints[1]->max_rad, 1.0 + 20.0 * kDeg);
  EXPECT_FALSE(p.joints[1]->period_s.has_value());
  EXPECT_DOUBLE_EQ(*p.joints[1]->peak_speed_radps, 15.0 * kDeg);
}

TEST(ProtocolFile, ExportImportRoundTripIsExact) {
  Prescription p = test::sequentialAll();
  p.notes = "line one\nline \"two\" — ünïcode";
  p.order = {Joint::Elbow, Joint::Wrist, Joint::Shoulder};
  p.progressive = ProgressiveRange{0.35, 4};
  p.joints[2]->period_s.reset();
  p.joints[2]->peak_speed_radps = 0.1234567890123456789;
  p.rest_pose_rad = Vec3(0.1 + 1e-16, std::numbers::pi / 7.0, -1.0 / 3.0);
  p.ramp_out = RampLimits{1.25, 0.2, 0.3};
  p.controller = "adaptive-noest";
  p.observer = "momentum";
  const Prescription back = parseProtocol(serializeProtocol(p));
  EXPECT_TRUE(back == p);
  // Simultaneous, no progressive, no order.
  Prescription q = test::elbowOnly();
  q.ordering = Ordering::Simultaneous;
  EXPECT_TRUE(parseProtocol(serializeProtocol(q)) == q);
  // The export writes SI field names only.
  const json doc = json::parse(serializeProtocol(p));
  EXPECT_TRUE(doc.contains("rest_pose_rad"));
  EXPECT_TRUE(doc["joints"]["elbow"].contains("min_rad"));
  EXPECT_EQ(doc["format"], "ulel-protocol");
  EXPECT_EQ(doc["version"], 1);
}

TEST(ProtocolFile, SaveAndLoadThroughAFile) {
  const std::string path = ::testing::TempDir() + "ulel_protocol_roundtrip.json";
  const Prescription p = test::sequentialAll();
  saveProtocol(p, path);
  EXPECT_TRUE(loadProtocol(path) == p);
  std::remove(path.c_str());
  EXPECT_THAT(
      [&] {
        try {
          (void)loadProtocol(path);
        } catch (const ProtocolError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("cannot open"));
}

TEST(ProtocolFile, MalformedAndForeignDocumentsAreRefused) {
  EXPECT_THAT(errorOf("{\"format\": "), HasSubstr("malformed JSON"));
  EXPECT_THAT(errorOf("[1, 2]"), HasSubstr("must be a JSON object"));
  json doc = minimalDoc();
  doc["format"] = "ulel-device-config";
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'format' must be \"ulel-protocol\""));
  doc = minimalDoc();
  doc.erase("format");
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'format' is missing"));
}

TEST(ProtocolFile, UnknownVersionIsRefused) {
  json doc = minimalDoc();
  doc["version"] = 2;
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'version' is 2: unsupported (this build reads version 1)"));
  doc["version"] = "1";
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'version' must be an integer"));
}

TEST(ProtocolFile, MissingFieldsAreNamed) {
  for (const char* key : {"id", "name", "mode", "joints", "repetitions", "controller", "observer"}) {
    json doc = minimalDoc();
    doc.erase(key);
    EXPECT_THAT(errorOf(doc.dump()), HasSubstr(std::string("field '") + key + "' is missing")) << key;
  }
  json doc = minimalDoc();
  doc.erase("rest_pose_deg");
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'rest_pose_rad' is missing"));
  doc = minimalDoc();
  doc["joints"]["elbow"].erase("max_deg");
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'joints.elbow.max_rad' is missing"));
  doc = minimalDoc();
  doc["joints"]["elbow"].erase("period_s");
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'joints.elbow.period_s' or peak_speed"));
  doc = minimalDoc();
  doc["progressive_range"] = {{"start_fraction", 0.5}};
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'progressive_range.cycles' is missing"));
}

TEST(ProtocolFile, UnknownFieldsAreNamed) {
  json doc = minimalDoc();
  doc["repetitons"] = 3;  // typo
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("unknown field 'repetitons'"));
  doc = minimalDoc();
  doc["joints"]["knee"] = doc["joints"]["elbow"];
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("unknown field 'joints.knee'"));
  doc = minimalDoc();
  doc["joints"]["elbow"]["speed"] = 1;
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("unknown field 'joints.elbow.speed'"));
  doc = minimalDoc();
  doc["ramp_in"] = {{"max_speed_rpm", 2}};
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("unknown field 'ramp_in.max_speed_rpm'"));
  doc = minimalDoc();
  doc["order"] = {"elbow", "knee"};
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'order' must list joint names"));
}

TEST(ProtocolFile, WrongTypesAndConflictsAreNamed) {
  json doc = minimalDoc();
  doc["repetitions"] = 2.5;
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'repetitions' must be an integer"));
  doc = minimalDoc();
  doc["name"] = 3;
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'name' must be a string"));
  doc = minimalDoc();
  doc["joints"]["elbow"]["period_s"] = "8";
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'joints.elbow.period_s' must be a number"));
  doc = minimalDoc();
  doc["joints"] = {1, 2};
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'joints' must be an object"));
  doc = minimalDoc();
  doc["rest_pose_deg"] = {10, 45};
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'rest_pose_deg' must hold 3 angles"));
  doc = minimalDoc();
  doc["rest_pose_rad"] = {0, 1, 0};
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'rest_pose_deg' conflicts with 'rest_pose_rad'"));
  doc = minimalDoc();
  doc["joints"]["elbow"]["min_rad"] = 0.5;
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'joints.elbow.min_deg' conflicts with 'joints.elbow.min_rad'"));
  doc = minimalDoc();
  doc["joints"]["elbow"]["centre_deg"] = 60;
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("exclusive"));
  doc = minimalDoc();
  doc["joints"]["elbow"]["peak_speed_radps"] = 0.3;
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("give exactly one"));
  doc = minimalDoc();
  doc["mode"] = "random";
  EXPECT_THAT(errorOf(doc.dump()), HasSubstr("field 'mode' must be \"sequential\" or \"simultaneous\""));
}

}  // namespace
}  // namespace ulel::protocols
