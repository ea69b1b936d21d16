// The plant's fused closed form (shared trigonometry, own sin/cos kernels)
// against the generated model::massAndBias / forwardDynamics and std::sin/cos.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../../core/src/sim/plant_dynamics.hpp"  // private kernel under test
#include "plant_test_configs.hpp"
#include "ulel/model/dynamics.hpp"

namespace {
using ulel::Vec3;
using namespace ulel::sim;

TEST(PlantDynamics, SinCosMatchesLibmWithinTwoUlp) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> wide(-2000.0, 2000.0), narrow(-4.0, 4.0);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double x = (k % 2) ? wide(rng) : narrow(rng);
    double s, c;
    detail::sinCos(x, s, c);
    // Error in units of 2^-53 relative to max(|value|, 2^-10): absolute near zeros.
    const double es = std::abs(s - std::sin(x)) / std::max(std::abs(std::sin(x)), 1e-3);
    const double ec = std::abs(c - std::cos(x)) / std::max(std::abs(std::cos(x)), 1e-3);
    worst = std::max({worst, es, ec});
  }
  EXPECT_LT(worst, 4.0 * 1.1102230246251565e-16);
  double s, c;
  detail::sinCos(1e7, s, c);  // fallback path
  EXPECT_EQ(s, std::sin(1e7));
  detail::sinCos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
}

TEST(PlantDynamics, ExpAndTanhMatchLibm) {
  double worst_exp = 0.0, worst_tanh = 0.0;
  for (int k = 0; k <= 400000; ++k) {
    const double y = -700.0 * k / 400000.0;
    worst_exp = std::max(worst_exp, std::abs(detail::expNonPositive(y) / std::exp(y) - 1.0));
    const double x = -25.0 + 50.0 * k / 400000.0;
    worst_tanh = std::max(worst_tanh, std::abs(detail::tanhFriction(x) - std::tanh(x)));
  }
  EXPECT_LT(worst_exp, 6.7e-16);  // 3 ulp
  EXPECT_LT(worst_tanh, 4e-16);
  EXPECT_EQ(detail::tanhFriction(0.0), 0.0);
  EXPECT_EQ(detail::tanhFriction(-30.0), -1.0);
}

TEST(PlantDynamics, FusedMassAndBiasMatchesGenerated) {
  const auto dev = ulel::model::defaultDeviceConfig();
  ulel::Chi chi = dev.chi + armBaseParameters(dev.geometry, HumanArmConfig::subjectA());
  chi[8] = 0.003;  // exercise XZ3, YZ3, MY3 too (zero in chi_nom)
  chi[9] = -0.002;
  chi[12] = 0.004;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 q(u(rng), u(rng), u(rng)), dq(u(rng), u(rng), u(rng));
    ulel::Mat3 M1, M2;
    Vec3 h1, h2;
    ulel::model::massAndBias(dev.geometry, chi, q, dq, M1, h1);
    double K[detail::kPlantCoefficients];
    detail::plantCoefficients(dev.geometry, chi, K);
    detail::massAndBias(K, detail::trig(q), dq, M2, h2);
    EXPECT_LT((M1 - M2).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((h1 - h2).cwiseAbs().maxCoeff(), 1e-11 * (1.0 + h1.norm()));
  }
}

TEST(PlantDynamics, AccelerationMatchesModelForwardDynamics) {
  PlantConfig c = plant_test::idealConfig();
  c.arm = plant_test::rigidSubjectB();
  Plant plant(c);
  ulel::Chi chi = plant.trueExoskeletonChi() + plant.armChi();
  chi.segment<6>(13).setZero();
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int k = 0; k < 200; ++k) {
    const Vec3 q(u(rng), u(rng), u(rng)), dq(u(rng), u(rng), u(rng)), tau(10 * u(rng), 5 * u(rng), u(rng));
    const Vec3 a1 = plant.acceleration(q, dq, tau, 0.0);
    const Vec3 a2 = ulel::model::forwardDynamics(c.device.geometry, chi, plant.reflectedInertia(), q, dq, tau);
    EXPECT_LT((a1 - a2).norm(), 1e-10 * (1.0 + a2.norm()));
  }
}

}  // namespace
