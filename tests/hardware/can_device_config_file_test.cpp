// The "can" object of a device configuration file: the shipped example, the
// defaults, and a refusal naming the field for each kind of bad value.
#include "ulel/hardware/can_device_config_file.hpp"

#include <gtest/gtest.h>

#include <string>

namespace ulel::hardware {
namespace {

std::string withCan(const std::string& can) {
  return R"({"format": "ulel-device-config", "version": 1, "can": )" + can + "}";
}

std::string refusal(const std::string& can) {
  try {
    (void)parseCanDeviceConfig(withCan(can));
  } catch (const DeviceConfigError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(CanDeviceConfigFile, TheShippedExampleIsTheThesisEpos2Robot) {
  const CanDeviceConfig c = loadCanDeviceConfig(ULEL_SOURCE_DIR "/hardware/examples/device-config.json");
  EXPECT_EQ(c.interface, "can0");
  EXPECT_DOUBLE_EQ(c.robot.bitrate_bps, 1e6);
  EXPECT_DOUBLE_EQ(c.robot.period_s, 1e-3);
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(c.robot.nodes[static_cast<std::size_t>(j)], j + 1);
    EXPECT_EQ(c.robot.profiles[static_cast<std::size_t>(j)], canopen::DriveProfile::Epos2Current);
  }
  EXPECT_EQ(c.robot.directions[1], -1);
  EXPECT_DOUBLE_EQ(c.robot.counts_per_rev, 2048.0);
  EXPECT_EQ(c.robot.drive_consumer_ms, 100);
  EXPECT_EQ(c.robot.sdo_timeout_ns, 200'000'000);
  // The device part is the default device (the example is its serialisation).
  EXPECT_DOUBLE_EQ(c.robot.device.joints[1].transmission_ratio,
                   model::defaultDeviceConfig().joints[1].transmission_ratio);
}

TEST(CanDeviceConfigFile, AFileWithoutCanGivesTheMastersDefaults) {
  const CanDeviceConfig c = parseCanDeviceConfig(R"({"format": "ulel-device-config", "version": 1})");
  const CanopenRobotConfig d;
  EXPECT_EQ(c.interface, "can0");
  EXPECT_EQ(c.robot.nodes, d.nodes);
  EXPECT_EQ(c.robot.profiles, d.profiles);
  EXPECT_DOUBLE_EQ(c.robot.period_s, d.period_s);
  EXPECT_EQ(c.robot.master_consumer_ms, d.master_consumer_ms);
}

TEST(CanDeviceConfigFile, TheReferencePoseIsReadPerJointWithinTheJointRange) {
  const CanDeviceConfig c = parseCanDeviceConfig(withCan(R"({"joints": [{"reference_rad": 0.1},
      {"reference_rad": 1.5}, {"reference_rad": -0.2}]})"));
  EXPECT_DOUBLE_EQ(c.robot.reference_pose_rad[0], 0.1);
  EXPECT_DOUBLE_EQ(c.robot.reference_pose_rad[1], 1.5);
  EXPECT_DOUBLE_EQ(c.robot.reference_pose_rad[2], -0.2);
  EXPECT_NE(refusal(R"({"joints": [{}, {"reference_rad": 3.0}, {}]})").find("'can.joints[1].reference_rad'"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"joints": [{"reference_rad": "up"}, {}, {}]})").find("'can.joints[0].reference_rad'"),
            std::string::npos);
}

TEST(CanDeviceConfigFile, BadValuesAreRefusedNamingTheField) {
  EXPECT_NE(refusal(R"({"bogus": 1})").find("unknown field 'can.bogus'"), std::string::npos);
  EXPECT_NE(refusal(R"({"period_ms": 3})").find("'can.period_ms' must be 1, 2, 5 or 10"), std::string::npos);
  EXPECT_NE(refusal(R"({"bitrate_bps": "fast"})").find("'can.bitrate_bps'"), std::string::npos);
  EXPECT_NE(refusal(R"({"interface": ""})").find("'can.interface'"), std::string::npos);
  EXPECT_NE(refusal(R"({"joints": [{}, {}]})").find("exactly 3"), std::string::npos);
  EXPECT_NE(refusal(R"({"joints": [{}, {"profile": "epos3"}, {}]})").find("'can.joints[1].profile'"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"joints": [{}, {}, {"direction": 0}]})").find("'can.joints[2].direction' must be 1 or -1"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"joints": [{"node": 128}, {}, {}]})").find("'can.joints[0].node'"), std::string::npos);
  EXPECT_NE(refusal(R"({"joints": [{"node": 2}, {"node": 2}, {"node": 3}]})").find("repeats joints[0]"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"heartbeat_ms": {"master": 200}})").find("'can.timeouts_ms.drive_consumer' must exceed"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"timeouts_ms": {"sdo": 0}})").find("'can.timeouts_ms.sdo'"), std::string::npos);
  EXPECT_NE(refusal(R"({"joints": [{"offset_rad": 1e9}, {}, {}]})").find("'can.joints[0].offset_rad'"),
            std::string::npos);
  // The device part is still validated by the device file's rules.
  try {
    (void)parseCanDeviceConfig(R"({"format": "ulel-device-config", "version": 1, "nonsense": 1})");
    FAIL() << "accepted an unknown top-level field";
  } catch (const DeviceConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("nonsense"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ulel::hardware
