// Rules written once and used by every layer: the encoder step (the plant and the drives' scaling), the CAN
// periods (the device file), and the drive state (the statusword decodes into core's type and its names).
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <type_traits>

#include "ulel/hardware/can_device_config_file.hpp"
#include "ulel/hardware/canopen/cia402.hpp"
#include "ulel/hardware/canopen/cst_scaling.hpp"
#include "ulel/sim/encoder_step.hpp"
#include "ulel/sim/plant.hpp"

namespace ulel::hardware {
namespace {

TEST(OneRule, ThePlantAndTheDrivesScalingQuantizeWithTheSameEncoderStep) {
  sim::PlantConfig pc;
  pc.encoder_counts_per_rev = 2048.0;
  const sim::Plant plant(pc);
  for (int j = 0; j < kJoints; ++j) {
    const auto& joint = pc.device.joints[static_cast<std::size_t>(j)];
    const canopen::JointScaling s = canopen::JointScaling::fromJoint(joint, 2048.0);
    EXPECT_DOUBLE_EQ(s.radPerIncrement(), 2.0 * std::numbers::pi / (2048.0 * joint.transmission_ratio)) << j;
    EXPECT_DOUBLE_EQ(plant.quantizationStep()[j], s.radPerIncrement()) << j;
  }
  EXPECT_EQ(sim::encoderStep_rad(0.0, 50.0), 0.0);  // no encoder quantization
}

TEST(OneRule, TheDeviceFileTakesExactlyTheSupportedCanPeriods) {
  int supported = 0;
  for (int ms = 0; ms <= 20; ++ms) {
    bool accepted = true;
    try {
      (void)parseCanDeviceConfig(R"({"format": "ulel-device-config", "version": 1, "can": {"period_ms": )" +
                                 std::to_string(ms) + "}}");
    } catch (const DeviceConfigError&) {
      accepted = false;
    }
    EXPECT_EQ(accepted, isSupportedCanPeriodMs(ms)) << ms << " ms";
    supported += accepted ? 1 : 0;
  }
  EXPECT_EQ(supported, static_cast<int>(kCanPeriodsMs.size()));
}

TEST(OneRule, TheStatuswordDecodesIntoCoresDriveStateWithCoresNames) {
  static_assert(std::is_same_v<decltype(canopen::decodeStatusword(0)), session::DriveState>);
  EXPECT_STREQ(toString(canopen::decodeStatusword(0x0027)), "operation enabled");
  EXPECT_STREQ(toString(canopen::decodeStatusword(0x0040)), "switch on disabled");
  EXPECT_STREQ(toString(canopen::decodeStatusword(0x0008)), "fault");
  EXPECT_STREQ(toString(canopen::decodeStatusword(0x004F)), "unknown");
}

}  // namespace
}  // namespace ulel::hardware
