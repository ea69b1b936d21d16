// AITSMC building blocks: signed fractional powers (erratum 3), the boundary-layer
// functions (4.27) and (4.28), and gain validation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "ulel/control/aitsmc.hpp"
#include "ulel/model/device_config.hpp"

namespace {
using ulel::Vec3;
using namespace ulel::control;

TEST(AitsmcSignedPower, MatchesClosedFormsForBothSigns) {
  // 8^(1/3) = 2, (-8)^(1/3) = -2 (real cube root), against std::cbrt.
  EXPECT_DOUBLE_EQ(signedPower(8.0, 1.0 / 3.0), std::cbrt(8.0));
  EXPECT_DOUBLE_EQ(signedPower(-8.0, 1.0 / 3.0), std::cbrt(-8.0));
  // 7/9 with p, q odd: x^(7/9) is the real 9th root of x^7, defined for x < 0.
  for (double x : {-2.5, -1.0, -0.3, -1e-9, 1e-9, 0.3, 1.0, 2.5}) {
    const double expected = std::pow(std::cbrt(std::cbrt(x)), 7.0);  // (x^(1/9))^7, odd root of a negative is real
    EXPECT_NEAR(signedPower(x, 7.0 / 9.0), expected, 1e-12 * std::max(1.0, std::abs(expected))) << "x = " << x;
    EXPECT_DOUBLE_EQ(signedPower(-x, 7.0 / 11.0), -signedPower(x, 7.0 / 11.0)) << "odd symmetry, x = " << x;
    EXPECT_FALSE(std::isnan(signedPower(x, 7.0 / 11.0)));
  }
  EXPECT_EQ(signedPower(0.0, 7.0 / 9.0), 0.0);
  EXPECT_EQ(signedPower(-0.0, 7.0 / 11.0), 0.0);
  // Plain std::pow would give NaN for the negative base: the reason for erratum 3.
  EXPECT_TRUE(std::isnan(std::pow(-0.5, 7.0 / 9.0)));
}

TEST(AitsmcSignedPower, VectorIsElementWise) {
  const Vec3 x(-0.64, 0.0, 0.125);
  const Vec3 y = signedPower(x, 0.5);
  EXPECT_DOUBLE_EQ(y[0], -0.8);
  EXPECT_DOUBLE_EQ(y[1], 0.0);
  EXPECT_DOUBLE_EQ(y[2], std::sqrt(0.125));
  EXPECT_TRUE(signedPower(Vec3(-1e-300, -3.0, -1e300), 7.0 / 11.0).allFinite());
}

TEST(AitsmcBoundaryLayer, SigmaIsLinearInsideAndUnitOutside) {
  const double delta = 0.2;
  const Vec3 inside(0.06, -0.08, 0.0);  // |s| = 0.1
  const Vec3 si = boundaryLayerDirection(inside, delta);
  EXPECT_NEAR((si - inside / delta).norm(), 0.0, 1e-15);
  EXPECT_NEAR(si.norm(), 0.5, 1e-15);  // |s| / delta
  const Vec3 outside(0.3, 0.0, -0.4);  // |s| = 0.5
  const Vec3 so = boundaryLayerDirection(outside, delta);
  EXPECT_NEAR(so.norm(), 1.0, 1e-15);
  EXPECT_NEAR((so - Vec3(0.6, 0.0, -0.8)).norm(), 0.0, 1e-15);
  // Continuous across |s| = delta: both branches give s/delta there.
  const Vec3 edge(0.0, 0.2, 0.0);
  EXPECT_NEAR((boundaryLayerDirection(edge, delta) - Vec3(0, 1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((boundaryLayerDirection(edge * (1 + 1e-12), delta) - Vec3(0, 1, 0)).norm(), 0.0, 1e-11);
  EXPECT_EQ(boundaryLayerDirection(Vec3::Zero(), delta), Vec3::Zero());  // no 0/0
}

TEST(AitsmcBoundaryLayer, ChiIsZeroInsideAndNormPlusMuOutside) {
  const double delta = 0.2, mu = 0.1;
  EXPECT_EQ(boundaryLayerAdaptationRate(Vec3::Zero(), delta, mu), 0.0);
  EXPECT_EQ(boundaryLayerAdaptationRate(Vec3(0.1, 0.1, 0.1), delta, mu), 0.0);  // |s| = 0.173
  EXPECT_EQ(boundaryLayerAdaptationRate(Vec3(0.2, 0.0, 0.0), delta, mu), 0.0);  // |s| = delta: inside (4.28)
  EXPECT_NEAR(boundaryLayerAdaptationRate(Vec3(0.0, -0.3, 0.4), delta, mu), 0.5 + 0.1, 1e-15);
  // Jumps to delta + mu just outside: the adaptation rate is at least mu whenever it is active.
  EXPECT_GT(boundaryLayerAdaptationRate(Vec3(0.2 + 1e-9, 0.0, 0.0), delta, mu), 0.3);
}

TEST(AitsmcGainsValidation, DefaultsAreThesisGainsWithErrata) {
  const AitsmcGains g;
  EXPECT_FALSE(validate(g).has_value());
  EXPECT_DOUBLE_EQ(g.gamma, 7.0 / 9.0);
  EXPECT_DOUBLE_EQ(g.gamma / (2.0 - g.gamma), 7.0 / 11.0);  // q/(2p - q) with q = 7, p = 9
  EXPECT_EQ(g.lambda, Vec3(100.0, 300.0, 3000.0));
  EXPECT_EQ(g.alpha, Vec3::Constant(3.0));
  EXPECT_EQ(g.beta, Vec3::Constant(1.0));
  EXPECT_EQ(g.gamma_adapt, AitsmcVec::Constant(100.0));
  EXPECT_EQ(g.a_hat0, AitsmcVec::Zero());
  EXPECT_DOUBLE_EQ(g.delta, 0.2);
  EXPECT_DOUBLE_EQ(g.mu, 0.1);
}

TEST(AitsmcGainsValidation, BadGainsAreRejectedWithTheFieldName) {
  const auto nominal = ulel::model::NominalModel::fromDevice(ulel::model::defaultDeviceConfig());
  auto expectRejected = [&](AitsmcGains g, const std::string& field) {
    const auto msg = validate(g);
    ASSERT_TRUE(msg.has_value()) << field;
    EXPECT_NE(msg->find(field), std::string::npos) << *msg;
    try {
      AitsmcController c(nominal, g);
      ADD_FAILURE() << "constructor accepted bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  AitsmcGains g;
  g.gamma = 9.0 / 7.0;  // the thesis's printed p = 7, q = 9 (erratum 2)
  expectRejected(g, "gamma");
  g = {};
  g.lambda[2] = 0.0;
  expectRejected(g, "lambda[2]");
  g = {};
  g.alpha[1] = -3.0;
  expectRejected(g, "alpha[1]");
  g = {};
  g.beta[0] = std::numeric_limits<double>::quiet_NaN();
  expectRejected(g, "beta[0]");
  g = {};
  g.gamma_adapt[6] = -1.0;
  expectRejected(g, "gamma_adapt[6]");
  g = {};
  g.a_hat0[3] = -0.5;
  expectRejected(g, "a_hat0[3]");
  g = {};
  g.delta = 0.0;
  expectRejected(g, "delta");
  g = {};
  g.mu = -0.1;
  expectRejected(g, "mu");
  g = {};
  g.friction_sign_width_radps = -1.0;
  expectRejected(g, "friction_sign_width_radps");
}

}  // namespace
