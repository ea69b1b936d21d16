// Device configuration errors carry stable codes and the field they are about; the robot
// backends' names are the backend table's.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>

#include "ulel/hardware/device_config_file.hpp"
#include "ulel/hardware/simulated_robot.hpp"
#include "ulel/session/backend_kind.hpp"

namespace {
/// The parameter `name` of `e` as a T; throws if it has none.
template <typename T>
T paramValue(const ulel::CodedError& e, std::string_view name) {
  const ulel::ErrorValue* v = e.param(name);
  if (v == nullptr) throw std::runtime_error("no parameter " + std::string(name));
  return std::get<T>(*v);
}
using namespace ulel;
using namespace ulel::hardware;

DeviceConfigError failure(const std::string& text) {
  try {
    (void)parseDeviceConfig(text);
  } catch (const DeviceConfigError& e) {
    return e;
  }
  throw std::runtime_error("parsed");
}

std::string field(const DeviceConfigError& e) { return paramValue<std::string>(e, "field"); }

TEST(DeviceConfigErrorCodes, EachRefusalHasItsCodeAndField) {
  const std::string head = R"({"format": "ulel-device-config", "version": 1)";
  EXPECT_EQ(failure("{").code(), "device_config.malformed_json");
  EXPECT_EQ(failure("3").code(), "device_config.not_an_object");
  const auto unknown = failure(head + R"(, "geometry": {"l9_m": 1}})");
  EXPECT_EQ(unknown.code(), "device_config.unknown_field");
  EXPECT_EQ(field(unknown), "geometry.l9_m");
  const auto type = failure(head + R"(, "max_session_s": "long"})");
  EXPECT_EQ(type.code(), "device_config.field_type");
  EXPECT_EQ(field(type), "max_session_s");
  EXPECT_EQ(paramValue<std::string>(type, "expected"), "number");
  const auto version = failure(R"({"format": "ulel-device-config", "version": 2})");
  EXPECT_EQ(version.code(), "device_config.version");
  EXPECT_EQ(paramValue<std::int64_t>(version, "supported"), 1);
  const auto none = failure(head + R"(, "default_observer": "none"})");
  EXPECT_EQ(none.code(), "device_config.invalid");
  EXPECT_NE(paramValue<std::string>(none, "problem").find("sm-momentum, ekf-sm-momentum, smo, ekf, momentum"),
            std::string::npos);
  EXPECT_EQ(failure(head + R"(, "default_observer": "kalman"})").code(), "device_config.invalid");
}

TEST(DeviceConfigErrorCodes, AFilesErrorCarriesItsPath) {
  try {
    (void)loadDeviceConfig("/nonexistent/ulel-device.json");
    FAIL() << "loaded";
  } catch (const DeviceConfigError& e) {
    EXPECT_EQ(e.code(), "device_config.cannot_read");
    EXPECT_EQ(paramValue<std::string>(e, "path"), "/nonexistent/ulel-device.json");
  }
}

TEST(BackendNames, TheSimulatedRobotIsNamedByTheBackendTable) {
  const SimulatedRobot robot(SimulatedRobotConfig{});
  EXPECT_EQ(std::string(robot.name()), session::toString(session::BackendKind::Sim));
  EXPECT_EQ(std::string(robot.name()), "sim");
}

}  // namespace
