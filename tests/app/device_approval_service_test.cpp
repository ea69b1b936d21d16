// DeviceApprovalService: approving the station's robot's device file, the approvals and the
// configurations the sessions ran on need ManageDeviceConfig (admins); the device file is loaded
// as a session loads it; a refused call writes nothing but its 'access.denied' row.
#include <gtest/gtest.h>

#include "service_fixture.hpp"

namespace ulel::app::testing {
namespace {

constexpr const char* kApprovals = "SELECT group_concat(document, '|') FROM approved_device_configs";

CanBackendChoice exampleRobot() {
  CanBackendChoice c;
  c.interface = "can1";
  c.device_config_path = ULEL_SOURCE_DIR "/hardware/examples/device-config.json";
  return c;
}

class DeviceApprovalServiceTest : public ServiceTest {};

TEST_F(DeviceApprovalServiceTest, ATherapistMayNotApproveNorListDeviceFiles) {
  accounts();
  expectRefused(
      "approveStationRobot", [&] { (void)s().devices().approveStationRobot(therapist_, exampleRobot()); }, kApprovals);
  expectRefused(
      "approve", [&] { s().devices().approve(therapist_, "{\"format\":\"x\"}"); }, kApprovals);
  expectRefused("approvals", [&] { (void)s().devices().approvals(therapist_); });
  expectRefused("sessionsByConfig", [&] { (void)s().devices().sessionsByConfig(therapist_); });
}

TEST_F(DeviceApprovalServiceTest, AnAdminApprovesTheRobotsFileOnceAndAFileThatDoesNotLoadIsRefused) {
  accounts();
  const std::string document = s().devices().approveStationRobot(admin_, exampleRobot());
  EXPECT_FALSE(document.empty());
  (void)s().devices().approveStationRobot(admin_, exampleRobot());  // the same document: kept once
  const auto approvals = s().devices().approvals(admin_);
  ASSERT_EQ(approvals.size(), 1U);
  EXPECT_EQ(approvals.front().document, document);
  EXPECT_EQ(approvals.front().approved_by, admin_.therapistId());
  EXPECT_EQ(count("SELECT COUNT(*) FROM audit_log WHERE action = 'device_config.approve'"), 1);

  CanBackendChoice missing = exampleRobot();
  missing.device_config_path = dir_.filePath(QStringLiteral("missing.json")).toStdString();
  const std::string before = snapshot(kApprovals);
  EXPECT_ANY_THROW((void)s().devices().approveStationRobot(admin_, missing));
  EXPECT_EQ(snapshot(kApprovals), before);
  EXPECT_TRUE(s().devices().sessionsByConfig(admin_).empty());  // no session ran yet
}

}  // namespace
}  // namespace ulel::app::testing
