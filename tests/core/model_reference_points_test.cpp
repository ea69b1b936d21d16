// The model card's three reference points (chi_nom, default geometry, no Ia).
#include <gtest/gtest.h>

#include "ulel/model/device_config.hpp"
#include "ulel/model/dynamics.hpp"

namespace {
using ulel::Vec3;

struct ReferencePoint {
  Vec3 q, dq, ddq, tau;
};

std::vector<ReferencePoint> modelCardPoints() {
  return {
      {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(-7.228989, -6.741432, 0)},
      {Vec3(0.5236, 1.5708, 0), Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(24.416010, 9.900528, 0)},
      {Vec3(0.3, 1.2, 0.1), Vec3(0.1, -0.2, 0.3), Vec3(0.5, -0.4, 1.0), Vec3(19.910788, 4.574162, 0.433386)},
  };
}

TEST(ModelReferencePoints, ClosedFormMatchesModelCard) {
  const auto config = ulel::model::defaultDeviceConfig();
  for (const auto& p : modelCardPoints()) {
    const Vec3 tau = ulel::model::inverseDynamics(config.geometry, config.chi, p.q, p.dq, p.ddq);
    EXPECT_NEAR((tau - p.tau).cwiseAbs().maxCoeff(), 0.0, 5e-6) << "q = " << p.q.transpose();
  }
}

TEST(ModelReferencePoints, RegressorTimesChiMatchesModelCard) {
  const auto config = ulel::model::defaultDeviceConfig();
  for (const auto& p : modelCardPoints()) {
    const Vec3 tau = ulel::model::regressor(config.geometry, p.q, p.dq, p.ddq) * config.chi;
    EXPECT_NEAR((tau - p.tau).cwiseAbs().maxCoeff(), 0.0, 5e-6) << "q = " << p.q.transpose();
  }
}

}  // namespace
