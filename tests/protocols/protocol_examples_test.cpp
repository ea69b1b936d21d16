// Every shipped example protocol (protocols/examples/*.json) must parse, validate
// against the default device, and yield a trajectory from the thesis's start pose.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "ulel/model/dynamics.hpp"
#include "ulel/protocols/protocol_file.hpp"
#include "ulel/protocols/trajectory.hpp"
#include "ulel/protocols/validation.hpp"

namespace ulel::protocols {
namespace {

TEST(ProtocolExamples, EveryExampleParsesValidatesAndPlans) {
  const std::filesystem::path dir = ULEL_PROTOCOL_EXAMPLES_DIR;
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
  const model::DeviceConfig device = model::defaultDeviceConfig();
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    Prescription p;
    ASSERT_NO_THROW(p = loadProtocol(entry.path().string()));
    EXPECT_EQ(p.id, entry.path().stem().string()) << "an example's id is its file name";
    const auto issues = validate(p, device);
    for (const auto& issue : issues) ADD_FAILURE() << issue.field << ": " << issue.message;
    // Thesis start pose q(0) = [0, pi/2, 0] (§4.5): inside the limit switches, outside the margin.
    const ProtocolTrajectory traj(p, Vec3(0.0, std::numbers::pi / 2.0, 0.0), device);
    EXPECT_GT(traj.exerciseEnd_s(), traj.rampInEnd_s());
    EXPECT_TRUE(traj.sample(traj.duration()).q_rad.isApprox(p.rest_pose_rad, 1e-12));
    // Physically plausible: the exoskeleton's own inverse dynamics (chi_nom + reflected motor
    // inertia, no arm) along the whole reference stays below the nominal torques of Table 2.1.
    const Vec3 Ia = device.reflectedInertia();
    for (double t = 0.0; t <= traj.duration(); t += 0.01) {
      const auto r = traj.sample(t);
      const Vec3 tau = model::inverseDynamics(device.geometry, device.chi, r.q_rad, r.dq_radps, r.ddq_radps2) +
                       Ia.cwiseProduct(r.ddq_radps2);
      for (int i = 0; i < kJoints; ++i) {
        ASSERT_LE(std::abs(tau[i]), device.joints[static_cast<size_t>(i)].nominal_torque_Nm)
            << jointName(i) << " t=" << t;
      }
    }
    // Re-exported, it reads back identical.
    EXPECT_TRUE(parseProtocol(serializeProtocol(p)) == p);
  }
  EXPECT_GE(count, 2);
}

}  // namespace
}  // namespace ulel::protocols
