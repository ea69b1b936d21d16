#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "observer_test_support.hpp"
#include "ulel/observe/observer_factory.hpp"

namespace {

TEST(ObserverFactory, BuildsEachObserverByItsName) {
  const auto m = ulel::test::exactNominalModel();
  for (const auto kind : ulel::observe::kFactoryObservers) {
    const std::string name(ulel::observe::toString(kind));
    const auto obs = ulel::observe::makeObserver(name, m);
    ASSERT_NE(obs, nullptr);
    EXPECT_EQ(std::string(obs->name()), name);
  }
}

TEST(ObserverFactory, UnknownNameIsRejectedWithTheChoices) {
  try {
    (void)ulel::observe::makeObserver("kalman", ulel::test::exactNominalModel());
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("(expected sm-momentum, smo, ekf, momentum)"), std::string::npos);
  }
}

}  // namespace
