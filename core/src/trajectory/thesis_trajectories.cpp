#include "ulel/trajectory/thesis_trajectories.hpp"

#include <cmath>
#include <numbers>

namespace ulel::trajectory {

ReferenceSample Thesis429Trajectory::sample(double t) const noexcept {
  constexpr double pi = std::numbers::pi;
  constexpr double a = pi / 10.0;
  const double w[3] = {0.5, 0.7, 0.9};
  const double phase[3] = {-pi / 2.0, pi / 2.0, -pi / 2.0};
  const double offset[3] = {pi / 6.0, pi / 6.0, 0.0};
  ReferenceSample s;
  for (int i = 0; i < 3; ++i) {
    const double arg = w[i] * t + phase[i];
    s.q_rad[i] = a * std::sin(arg) + offset[i];
    s.dq_radps[i] = a * w[i] * std::cos(arg);
    s.ddq_radps2[i] = -a * w[i] * w[i] * std::sin(arg);
  }
  return s;
}

}  // namespace ulel::trajectory
