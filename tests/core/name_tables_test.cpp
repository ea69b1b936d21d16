// The one table per kind of name (joints, controllers, observers, backends), the degree
// conversions, and CodedError: each name round-trips, and what the core builds by a table's
// kind reports that table's name.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>

#include "observer_test_support.hpp"
#include "ulel/angles.hpp"
#include "ulel/control/adaptive_controller.hpp"
#include "ulel/control/aitsmc.hpp"
#include "ulel/control/controller_kind.hpp"
#include "ulel/control/pd_gravity.hpp"
#include "ulel/error.hpp"
#include "ulel/joints.hpp"
#include "ulel/observe/observer_factory.hpp"
#include "ulel/observe/observer_kind.hpp"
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

TEST(JointNames, AreShoulderElbowWristInIndexOrderAndRoundTrip) {
  EXPECT_EQ(kJointNames[0], "shoulder");
  EXPECT_EQ(kJointNames[1], "elbow");
  EXPECT_EQ(kJointNames[2], "wrist");
  for (int i = 0; i < kJoints; ++i) {
    EXPECT_EQ(jointIndex(jointNameOf(i)), i);
    EXPECT_EQ(jointNameOf(i).data()[jointNameOf(i).size()], '\0') << "NUL-terminated for C strings";
  }
  EXPECT_FALSE(jointIndex("Elbow").has_value());
  EXPECT_FALSE(jointIndex("").has_value());
  EXPECT_EQ(jointNameOf(3), "unknown joint");
  EXPECT_EQ(jointNameOf(-1), "unknown joint");
  static_assert(jointIndex("wrist") == 2);
}

TEST(Angles, ConvertDegreesAndRadiansBothWays) {
  EXPECT_DOUBLE_EQ(degToRad(180.0), std::numbers::pi);
  EXPECT_DOUBLE_EQ(degToRad(-45.0), -std::numbers::pi / 4.0);
  EXPECT_DOUBLE_EQ(radToDeg(std::numbers::pi / 2.0), 90.0);
  EXPECT_DOUBLE_EQ(radToDeg(degToRad(37.5)), 37.5);
  const Vec3 deg(10.0, 90.0, -40.0);
  const Vec3 rad = degToRad(deg);
  for (int i = 0; i < kJoints; ++i) EXPECT_DOUBLE_EQ(rad[i], deg[i] * std::numbers::pi / 180.0);
  EXPECT_TRUE(radToDeg(rad).isApprox(deg, 1e-15));
}

TEST(ControllerNames, OneTableRoundTripsAndNamesWhatTheCoreBuilds) {
  std::set<std::string> seen;
  for (const auto& c : control::kControllers) {
    EXPECT_TRUE(seen.insert(std::string(c.name)).second) << c.name << " twice";
    EXPECT_EQ(control::parseController(c.name), c.kind);
    EXPECT_EQ(control::toString(c.kind), c.name);
    EXPECT_FALSE(c.description.empty());
  }
  EXPECT_FALSE(control::parseController("AITSMC").has_value());
  EXPECT_EQ(control::controllerNameList(), "aitsmc, adaptive, adaptive-noest, pd");
  const auto nominal = test::exactNominalModel();
  EXPECT_EQ(control::AitsmcController(nominal).name(), control::toString(control::ControllerKind::Aitsmc));
  EXPECT_EQ(control::PdGravityController(nominal).name(), control::toString(control::ControllerKind::Pd));
  EXPECT_EQ(control::AdaptiveController(control::thesisE1AdaptiveConfig(nominal, 20.0)).name(),
            control::toString(control::ControllerKind::Adaptive));
  EXPECT_EQ(control::AdaptiveController(control::thesisE1AdaptiveConfig(nominal, 0.0)).name(),
            control::toString(control::ControllerKind::AdaptiveNoEstimator));
}

TEST(ObserverNames, OneTableRoundTripsAndNamesWhatTheCoreBuilds) {
  std::set<std::string> seen;
  for (const auto& o : observe::kObservers) {
    EXPECT_TRUE(seen.insert(std::string(o.name)).second) << o.name << " twice";
    EXPECT_EQ(observe::parseObserver(o.name), o.kind);
    EXPECT_EQ(observe::toString(o.kind), o.name);
  }
  EXPECT_EQ(observe::observerNameList(), "sm-momentum, ekf-sm-momentum, smo, ekf, momentum, none");
  EXPECT_EQ(observe::observerNameList(false), "sm-momentum, ekf-sm-momentum, smo, ekf, momentum");
  for (const auto& o : observe::kObservers) {
    if (o.kind == observe::ObserverKind::None) continue;
    const auto obs = observe::makeObserver(o.name, model::defaultDeviceConfig(), 4096.0);
    EXPECT_EQ(obs->name(), o.name);
  }
}

TEST(BackendNames, OneNamePerBackendAndTheOldSpellingsAreNotNames) {
  EXPECT_EQ(session::toString(session::BackendKind::Sim), "sim");
  EXPECT_EQ(session::toString(session::BackendKind::Canopen), "canopen");
  for (const auto& b : session::kBackends) EXPECT_EQ(session::parseBackend(b.name), b.kind);
  EXPECT_FALSE(session::parseBackend("simulation").has_value());
  EXPECT_FALSE(session::parseBackend("simulated").has_value());
}

TEST(CodedError, CarriesCodeParamsAndDetailsThroughCopies) {
  const CodedError original("protocol.refused", {{"protocol", std::string("p1")}, {"count", std::int64_t{2}}},
                            "protocol \"p1\" refused", {{"protocol.id.empty", {}, "id must not be empty"}});
  const CodedError copy = original;  // NOLINT(performance-unnecessary-copy-initialization): the copy is the point
  EXPECT_STREQ(copy.what(), "protocol \"p1\" refused");
  EXPECT_EQ(copy.code(), "protocol.refused");

  EXPECT_EQ(paramValue<std::string>(copy, "protocol"), "p1");
  EXPECT_EQ(paramValue<std::int64_t>(copy, "count"), 2);
  EXPECT_TRUE(copy.param("missing") == nullptr);
  ASSERT_EQ(copy.details().size(), 1U);
  EXPECT_EQ(copy.details()[0].code, "protocol.id.empty");
}

}  // namespace
