// External torque input of the simulated plant (thesis eq. 5.18).
#include <gtest/gtest.h>

#include <cmath>

#include "plant_test_configs.hpp"

namespace {
using ulel::Vec3;
using namespace ulel::sim;

TEST(PlantExternal, Thesis518StartsAtFiveSecondsAndIsTauH) {
  const ExternalTorque e = ExternalTorque::thesis518();
  EXPECT_EQ(e.at(4.999), Vec3::Zero());
  EXPECT_LT((e.at(5.0 + 1.0) - Vec3(3.0, 2.0, 0.1) * std::sin(1.0)).norm(), 1e-15);
  PlantConfig c = plant_test::idealConfig();
  c.external = e;
  Plant plant(c);
  plant.reset(Vec3(0.3, 0.8, 0.0));
  for (int k = 0; k < 8000; ++k) {
    plant.step(Vec3::Zero());
    const double t = plant.state().t_s;
    ASSERT_LT((plant.state().tau_ext_Nm - e.at(t)).norm(), 1e-12) << "t = " << t;
    ASSERT_EQ(plant.state().tau_h_Nm, plant.state().tau_ext_Nm);  // no subject: tau_h is tau_ext
  }
}

TEST(PlantExternal, WorkOfExternalTorqueEqualsEnergyChange) {
  PlantConfig c = plant_test::idealConfig();
  c.external = ExternalTorque::thesis518();
  c.external.start_s = 0.0;
  c.external.amplitude_Nm = Vec3(20.0, 8.0, 0.5);
  c.external.angular_frequency_radps = 3.0;
  Plant plant(c);
  plant.reset(Vec3(0.3, 0.8, 0.0));
  const double e0 = plant.mechanicalEnergy();
  double work = 0.0, power_prev = 0.0;  // trapezoid of P = dq . tau_ext
  for (int k = 0; k < 4000; ++k) {
    plant.step(Vec3::Zero());
    const double power = plant.state().dq_radps.dot(plant.state().tau_ext_Nm);
    work += 0.5e-3 * (power + power_prev);
    power_prev = power;
  }
  const double de = plant.mechanicalEnergy() - e0;
  EXPECT_GT(std::abs(work), 1.0);
  EXPECT_NEAR(de, work, 1e-4 * std::abs(work) + 1e-3);
}

}  // namespace
