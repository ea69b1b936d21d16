// The simulated subject: de Leva scaling (experiments.md), the arm's gravity
// against hand-computed closed forms and a kinematic potential, parseSubject.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "plant_test_configs.hpp"
#include "ulel/model/dynamics.hpp"
#include "ulel/model/kinematics.hpp"

namespace {
using ulel::Vec3;
using namespace ulel::sim;
constexpr double kPi = std::numbers::pi;

struct Expected {
  double mass, length, com;
};

void expectSegments(const HumanArmConfig& arm, const Expected (&e)[3]) {
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(arm.segments[i].mass_kg, e[i].mass, 0.0015) << "segment " << i;
    EXPECT_NEAR(arm.segments[i].length_m, e[i].length, 0.0015) << "segment " << i;
    EXPECT_NEAR(arm.segments[i].com_from_proximal_m, e[i].com, 0.0015) << "segment " << i;
  }
}

TEST(PlantHumanArm, SubjectsReproduceExperimentsTable) {
  // experiments.md, "Simulated subjects": mass (kg) / length (m) / COM (m).
  const Expected a[3] = {{2.005, 0.277, 0.160}, {1.199, 0.264, 0.121}, {0.451, 0.085, 0.067}};
  const Expected b[3] = {{1.897, 0.273, 0.158}, {1.134, 0.261, 0.119}, {0.427, 0.084, 0.066}};
  expectSegments(HumanArmConfig::subjectA(), a);
  expectSegments(HumanArmConfig::subjectB(), b);
  const HumanArmConfig A = HumanArmConfig::subjectA();
  EXPECT_NEAR(A.neutral_rad[1], 107.0 * kPi / 180.0, 1e-12);
  EXPECT_NEAR(A.damping_Nmsprad[1], 0.05 * A.stiffness_Nmprad[1], 1e-12);
}

double armG(const ulel::model::Geometry& geo, const HumanArmConfig& arm, const Vec3& q, int joint) {
  return ulel::model::gravityVector(geo, armBaseParameters(geo, arm), q)[joint];
}

TEST(PlantHumanArm, HorizontalArmGravityMatchesHandCalculation) {
  const ulel::model::Geometry geo;
  const HumanArmConfig arm = HumanArmConfig::subjectA();
  const auto& s = arm.segments;
  const double g = geo.gravity_mps2;
  // q1 = 90 deg, q2 = 0: upper arm and forearm horizontal, hand along them.
  const double shoulder =
      g * (s[0].mass_kg * s[0].com_from_proximal_m + s[1].mass_kg * (geo.l1_m + s[1].com_from_proximal_m) +
           s[2].mass_kg * (geo.l1_m + geo.l2_m + s[2].com_from_proximal_m));
  const double elbow =
      g * (s[1].mass_kg * s[1].com_from_proximal_m + s[2].mass_kg * (geo.l2_m + s[2].com_from_proximal_m));
  const Vec3 q(kPi / 2.0, 0.0, 0.0);
  EXPECT_NEAR(armG(geo, arm, q, 0), shoulder, 1e-9);
  EXPECT_NEAR(armG(geo, arm, q, 1), elbow, 1e-9);
  // Arm hanging, hand flexed 90 deg: wrist torque = g m_h c_h.
  EXPECT_NEAR(armG(geo, arm, Vec3(0.0, 0.0, kPi / 2.0), 2), g * s[2].mass_kg * s[2].com_from_proximal_m, 1e-9);
  // Elbow flexed 90 deg from the horizontal upper arm: the forearm points up; only the
  // hand frame's r3 offset (along y2, now horizontal) leaves a moment: -g m_h r3.
  EXPECT_NEAR(armG(geo, arm, Vec3(kPi / 2.0, kPi / 2.0, 0.0), 1), -g * s[2].mass_kg * geo.r3_m, 1e-9);
}

// Potential of the three segment COMs from the DH frames (gravity along +x0),
// independent of the base-parameter grouping.
double armPotential(const ulel::model::Geometry& geo, const HumanArmConfig& arm, const Vec3& q) {
  double v = 0.0;
  for (int i = 0; i < 3; ++i) {
    const auto T = ulel::model::frameTransform(geo, q, i + 1);
    const Eigen::Vector4d c(arm.segments[static_cast<std::size_t>(i)].com_from_proximal_m, 0.0, 0.0, 1.0);
    v -= arm.segments[static_cast<std::size_t>(i)].mass_kg * geo.gravity_mps2 * (T * c)[0];
  }
  return v;
}

TEST(PlantHumanArm, GravityIsGradientOfKinematicPotential) {
  const ulel::model::Geometry geo;
  const HumanArmConfig arm = HumanArmConfig::subjectB();
  for (const Vec3& q : {Vec3(0.3, 1.2, -0.4), Vec3(1.1, 0.2, 0.7), Vec3(0.0, 1.9, 0.3)}) {
    for (int j = 0; j < 3; ++j) {
      Vec3 dq = Vec3::Zero();
      dq[j] = 1e-6;
      const double grad = (armPotential(geo, arm, q + dq) - armPotential(geo, arm, q - dq)) / 2e-6;
      EXPECT_NEAR(armG(geo, arm, q, j), grad, 1e-6) << "joint " << j << " at " << q.transpose();
    }
  }
}

TEST(PlantHumanArm, TauHIsMinusArmGravityInStaticPose) {
  PlantConfig c = plant_test::idealConfig();
  c.arm = plant_test::rigidSubjectA();
  Plant plant(c);
  const Vec3 q(kPi / 2.0, 0.0, 0.0);
  // Hold the pose: motor torque = exo + arm gravity, so ddq = 0 and dq = 0.
  const Vec3 hold = ulel::model::gravityVector(c.device.geometry, plant.trueExoskeletonChi() + plant.armChi(), q);
  plant.reset(q);
  for (int k = 0; k < 10; ++k) plant.step(hold);
  EXPECT_LT((plant.state().q_rad - q).norm(), 1e-9);
  const auto& s = c.arm->segments;
  const auto& geo = c.device.geometry;
  const double shoulder =
      9.81 * (s[0].mass_kg * s[0].com_from_proximal_m + s[1].mass_kg * (geo.l1_m + s[1].com_from_proximal_m) +
              s[2].mass_kg * (geo.l1_m + geo.l2_m + s[2].com_from_proximal_m));
  EXPECT_NEAR(plant.state().tau_h_Nm[0], -shoulder, 1e-6);
  EXPECT_NEAR(plant.state().tau_h_Nm[2], 0.0, 1e-6);
}

TEST(PlantHumanArm, PassiveStiffnessEntersTauH) {
  PlantConfig c = plant_test::idealConfig();
  c.arm = HumanArmConfig::subjectA();
  c.device.geometry.gravity_mps2 = 0.0;  // isolate the spring
  Plant plant(c);
  plant.reset(Vec3(0.2, 0.5, 0.3));
  // tau_h = -K (q - q0) at rest (no gravity, no velocity, M_arm ddq included).
  const Vec3 spring = -c.arm->stiffness_Nmprad.cwiseProduct(Vec3(0.2, 0.5, 0.3) - c.arm->neutral_rad);
  Eigen::Matrix3d Ma = ulel::model::inertiaMatrix(c.device.geometry, plant.armChi(), Vec3(0.2, 0.5, 0.3));
  const Vec3 expected = spring - Ma * plant.state().ddq_radps2;
  EXPECT_LT((plant.state().tau_h_Nm - expected).norm(), 1e-9);
  EXPECT_GT(plant.state().ddq_radps2.norm(), 0.1);
}

TEST(PlantHumanArm, ParseSubject) {
  EXPECT_FALSE(parseSubject("none").has_value());
  const auto a = parseSubject("A");
  ASSERT_TRUE(a.has_value());
  EXPECT_DOUBLE_EQ(a->height_m, 1.71);
  EXPECT_DOUBLE_EQ(a->body_mass_kg, 74.0);
  EXPECT_DOUBLE_EQ(parseSubject("B")->body_mass_kg, 70.0);
  const auto h = parseSubject("1.80,82");
  ASSERT_TRUE(h.has_value());
  EXPECT_DOUBLE_EQ(h->height_m, 1.80);
  EXPECT_NEAR(h->segments[0].mass_kg, 0.0271 * 82.0, 1e-12);
  for (const char* bad : {"", "C", "a", "1.80", "1.80,", ",82", "1.80,82,3", "x,82", "1.80,8y", "9,82", "1.8,-3"}) {
    try {
      (void)parseSubject(bad);
      ADD_FAILURE() << "accepted \"" << bad << "\"";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("subject"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
