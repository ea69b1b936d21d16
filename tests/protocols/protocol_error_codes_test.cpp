// Protocol errors carry stable codes and SI parameters beside their English message: a refused
// prescription lists each problem as a coded detail, a bad file names the field or the path.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <string>

#include "test_prescriptions.hpp"
#include "ulel/angles.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/protocols/protocol_file.hpp"
#include "ulel/protocols/validation.hpp"

namespace {
using namespace ulel;
using namespace ulel::protocols;

const ErrorValue& param(const std::vector<ErrorParam>& params, std::string_view name) {
  const ErrorValue* v = findParam(params, name);
  if (v == nullptr) throw std::runtime_error("no parameter " + std::string(name));
  return *v;
}
double number(const std::vector<ErrorParam>& params, std::string_view name) {
  return std::get<double>(param(params, name));
}
std::string text(const std::vector<ErrorParam>& params, std::string_view name) {
  return std::get<std::string>(param(params, name));
}

ProtocolError refusal(const Prescription& p, const PatientRange& patient = {}) {
  try {
    validateOrThrow(p, model::defaultDeviceConfig(), patient);
  } catch (const ProtocolError& e) {
    return e;
  }
  throw std::runtime_error("not refused");
}

TEST(ProtocolErrorCodes, BelowTheDeviceLimitNamesJointQuantityValueAndLimitInRadians) {
  Prescription p = test::elbowOnly();
  p.joints[1]->min_rad = degToRad(6.0);
  const ProtocolError e = refusal(p);
  EXPECT_EQ(e.code(), "protocol.refused");
  EXPECT_EQ(text(e.params(), "protocol"), "elbow-test");
  ASSERT_EQ(e.details().size(), 1U) << e.what();
  const CodedMessage& d = e.details()[0];
  EXPECT_EQ(d.code, "protocol.range.below_device_limit");
  EXPECT_EQ(text(d.params, "joint"), "elbow");
  EXPECT_EQ(text(d.params, "quantity"), "min");
  // The elbow's limit switch is at 10° (thesis Table 2.2), the default margin 5°.
  EXPECT_DOUBLE_EQ(number(d.params, "value_rad"), degToRad(6.0));
  EXPECT_NEAR(number(d.params, "limit_rad"), degToRad(15.0), 1e-12);
  EXPECT_NEAR(number(d.params, "device_limit_rad"), degToRad(10.0), 1e-12);
  EXPECT_NEAR(number(d.params, "margin_rad"), degToRad(5.0), 1e-12);
  EXPECT_NE(std::string(e.what()).find(d.text), std::string::npos) << "what() still lists the English issue";
}

TEST(ProtocolErrorCodes, EveryIssueHasACodeAndSpeedAndPatientLimitsTheirOwn) {
  Prescription p = test::elbowOnly();
  p.joints[1]->period_s = 1.0;  // 3.75 * 60° / 1 s = 225°/s, above the 45°/s clinical cap
  PatientRange patient;
  patient.joints[1] = JointRange{degToRad(40.0), degToRad(100.0)};
  const ProtocolError e = refusal(p, patient);
  bool speed = false, patient_min = false;
  for (const auto& d : e.details()) {
    EXPECT_FALSE(d.code.empty()) << d.text;
    if (d.code == "protocol.speed.above_clinical_cap") {
      speed = true;
      EXPECT_NEAR(number(d.params, "value_radps"), degToRad(225.0), 1e-9);
      EXPECT_NEAR(number(d.params, "limit_radps"), degToRad(45.0), 1e-12);
      EXPECT_EQ(text(d.params, "quantity"), "peak_speed");
    }
    if (d.code == "protocol.range.below_patient_minimum") {
      patient_min = true;
      EXPECT_NEAR(number(d.params, "value_rad"), degToRad(30.0), 1e-12);
      EXPECT_NEAR(number(d.params, "limit_rad"), degToRad(40.0), 1e-12);
    }
  }
  EXPECT_TRUE(speed) << e.what();
  EXPECT_TRUE(patient_min) << e.what();
}

TEST(ProtocolErrorCodes, UnknownControllerListsTheTable) {
  Prescription p = test::elbowOnly();
  p.controller = "lqr";
  const ProtocolError e = refusal(p);
  ASSERT_EQ(e.details().size(), 1U);
  EXPECT_EQ(e.details()[0].code, "protocol.controller.unknown");
  EXPECT_EQ(text(e.details()[0].params, "name"), "lqr");
  EXPECT_EQ(text(e.details()[0].params, "valid"), "aitsmc, adaptive, adaptive-noest, pd");
}

ProtocolError parseFailure(const std::string& json) {
  try {
    (void)parseProtocol(json);
  } catch (const ProtocolError& e) {
    return e;
  }
  throw std::runtime_error("parsed");
}

TEST(ProtocolErrorCodes, FileStructureErrorsNameTheField) {
  EXPECT_EQ(parseFailure("{\"format\": ").code(), "protocol.file.malformed_json");
  EXPECT_EQ(parseFailure("[1, 2]").code(), "protocol.file.not_an_object");
  std::string doc = serializeProtocol(test::elbowOnly());
  const ProtocolError unknown = parseFailure(doc.replace(doc.find("\"min_rad\""), 9, "\"min_grad\": 1, \"min_rad\""));
  EXPECT_EQ(unknown.code(), "protocol.file.unknown_field");
  EXPECT_EQ(text(unknown.params(), "field"), "joints.elbow.min_grad");
  std::string v2 = serializeProtocol(test::elbowOnly());
  const ProtocolError version = parseFailure(v2.replace(v2.find("\"version\": 1"), 12, "\"version\": 7"));
  EXPECT_EQ(version.code(), "protocol.file.version");
  EXPECT_EQ(std::get<std::int64_t>(param(version.params(), "version")), 7);
  EXPECT_EQ(std::get<std::int64_t>(param(version.params(), "supported")), kProtocolVersion);
}

TEST(ProtocolErrorCodes, ALoadedFilesErrorsCarryThePathAndTooLargeTheLimit) {
  char dir[] = "/tmp/ulel_codes_XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string big = std::string(dir) + "/big.json";
  std::ofstream(big) << std::string(kMaxProtocolFileBytes + 1, ' ');
  try {
    (void)loadProtocol(big);
    ADD_FAILURE() << "loaded";
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.code(), "protocol.file.too_large");
    EXPECT_EQ(text(e.params(), "path"), big);
    EXPECT_EQ(std::get<std::int64_t>(param(e.params(), "limit_bytes")),
              static_cast<std::int64_t>(kMaxProtocolFileBytes));
  }
  const std::string bad = std::string(dir) + "/bad.json";
  std::string doc = serializeProtocol(test::elbowOnly());
  std::ofstream(bad) << doc.insert(1, "\"extra\": 1,");
  try {
    (void)loadProtocol(bad);
    ADD_FAILURE() << "loaded";
  } catch (const ProtocolError& e) {
    EXPECT_EQ(e.code(), "protocol.file.unknown_field");
    ASSERT_FALSE(e.params().empty());
    EXPECT_EQ(e.params()[0].name, "path");
    EXPECT_EQ(text(e.params(), "path"), bad);
    EXPECT_EQ(text(e.params(), "field"), "extra");
  }
  std::remove(big.c_str());
  std::remove(bad.c_str());
  ::rmdir(dir);
}

}  // namespace
