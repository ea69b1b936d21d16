// Encoder model of the simulated plant (quantization, noise, velocity filter)
// and its determinism per seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "plant_test_configs.hpp"

namespace {
using ulel::Vec3;
using namespace ulel::sim;

TEST(PlantSensor, QuantizationStepIsTwoPiOverCountsTimesRatio) {
  PlantConfig c = plant_test::idealConfig();
  c.encoder_counts_per_rev = 2000.0;
  Plant plant(c);
  for (int i = 0; i < 3; ++i) {
    const double expected =
        2.0 * std::numbers::pi / (2000.0 * c.device.joints[static_cast<std::size_t>(i)].transmission_ratio);
    EXPECT_DOUBLE_EQ(plant.quantizationStep()[i], expected);
  }
  plant.reset(Vec3(0.3, 0.9, -0.2), Vec3(0.4, -0.3, 1.0));
  for (int k = 0; k < 500; ++k) {
    plant.step(Vec3::Zero());
    for (int i = 0; i < 3; ++i) {
      const double d = plant.quantizationStep()[i];
      const double counts = plant.measurement().q_rad[i] / d;
      EXPECT_NEAR(counts, std::round(counts), 1e-6);
      EXPECT_LE(std::abs(plant.measurement().q_rad[i] - plant.state().q_rad[i]), 0.5 * d + 1e-15);
    }
  }
}

TEST(PlantSensor, NoiseHasConfiguredSnr) {
  PlantConfig c = plant_test::idealConfig();
  c.position_snr_db = 40.0;
  Plant plant(c);
  const Vec3 q0(0.4, 1.0, 0.2);
  plant.reset(q0);
  // Held still by gravity compensation is not needed: compare measured with true q.
  Vec3 sum2 = Vec3::Zero();
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    plant.step(Vec3::Zero());
    sum2 += (plant.measurement().q_rad - plant.state().q_rad).cwiseAbs2();
  }
  for (int i = 0; i < 3; ++i) {
    const double noise_power = sum2[i] / n;
    const double signal_power = c.position_signal_rms_rad[i] * c.position_signal_rms_rad[i];
    EXPECT_NEAR(10.0 * std::log10(signal_power / noise_power), 40.0, 0.1) << "joint " << i;
  }
}

TEST(PlantSensor, VelocityIsDocumentedLowPassOfEncoderDifference) {
  PlantConfig c = plant_test::idealConfig();
  c.velocity_filter_cutoff_hz = 50.0;
  c.encoder_counts_per_rev = 4096.0;
  Plant plant(c);
  plant.reset(Vec3(0.3, 0.9, 0.0));
  const double a = 1.0 - std::exp(-2.0 * std::numbers::pi * 50.0 * 1e-3);
  Vec3 v = Vec3::Zero(), q_prev = plant.measurement().q_rad;
  double max_lag_error = 0.0, max_speed = 0.0;
  for (int k = 0; k < 2000; ++k) {
    plant.step(Vec3(30.0 * std::sin(2e-3 * k), 10.0, 0.3 * std::cos(3e-3 * k)));
    const Vec3 q = plant.measurement().q_rad;
    v += a * ((q - q_prev) / 1e-3 - v);
    q_prev = q;
    EXPECT_LT((plant.measurement().dq_radps - v).norm(), 1e-9) << "step " << k;
    if (k > 200) max_lag_error = std::max(max_lag_error, (v - plant.state().dq_radps).norm());
    max_speed = std::max(max_speed, plant.state().dq_radps.norm());
  }
  EXPECT_GT(max_speed, 1.0);
  EXPECT_LT(max_lag_error, 0.1 * max_speed);  // it does track the true velocity
}

std::vector<double> noisyRun(std::uint64_t seed) {
  Plant plant(plant_test::fullFidelityConfig(seed));
  plant.reset(Vec3(0.2, 0.9, 0.0));
  std::vector<double> out;
  for (int k = 0; k < 3000; ++k) {
    const double t = k * 1e-3;
    plant.step(Vec3(20.0 * std::sin(t), 8.0 * std::cos(t), 0.5 * std::sin(2 * t)));
    const auto& s = plant.state();
    const auto& m = plant.measurement();
    for (const Vec3* v : {&s.q_rad, &s.dq_radps, &s.tau_h_Nm, &m.q_rad, &m.dq_radps})
      out.insert(out.end(), v->data(), v->data() + 3);
  }
  return out;
}

TEST(PlantSensor, SameSeedIsBitIdenticalDifferentSeedDiffers) {
  const auto a = noisyRun(11), b = noisyRun(11), c = noisyRun(12);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(double)), 0);
  // Perturbation is seeded too.
  EXPECT_NE(Plant(plant_test::fullFidelityConfig(11)).trueExoskeletonChi(),
            Plant(plant_test::fullFidelityConfig(12)).trueExoskeletonChi());
  // reset() restarts the noise stream.
  Plant p(plant_test::fullFidelityConfig(5));
  p.reset(Vec3(0.2, 0.9, 0.0));
  p.step(Vec3::Zero());
  const Vec3 first = p.measurement().q_rad;
  p.reset(Vec3(0.2, 0.9, 0.0));
  p.step(Vec3::Zero());
  EXPECT_EQ(std::memcmp(first.data(), p.measurement().q_rad.data(), sizeof(double) * 3), 0);
}

}  // namespace
