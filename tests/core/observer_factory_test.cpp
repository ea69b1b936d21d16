#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "ulel/model/device_config.hpp"
#include "ulel/observe/observer_factory.hpp"

namespace {

TEST(ObserverFactory, BuildsEachObserverByItsName) {
  const auto device = ulel::model::defaultDeviceConfig();
  for (const auto& o : ulel::observe::kObservers) {
    const std::string name(o.name);
    const auto obs = ulel::observe::makeObserver(name, device, 4096.0);
    if (o.kind == ulel::observe::ObserverKind::None) {
      EXPECT_EQ(obs, nullptr);
      continue;
    }
    ASSERT_NE(obs, nullptr) << name;
    EXPECT_EQ(std::string(obs->name()), name);
  }
}

TEST(ObserverFactory, UnknownNameIsRejectedWithTheChoices) {
  try {
    (void)ulel::observe::makeObserver("kalman", ulel::model::defaultDeviceConfig(), 0.0);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("(expected sm-momentum, ekf-sm-momentum, smo, ekf, momentum, none)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
