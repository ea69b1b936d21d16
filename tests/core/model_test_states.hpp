#pragma once
// Reproducible random joint states for the model tests (fixed seeds).
#include <random>
#include <vector>

#include "ulel/model/device_config.hpp"
#include "ulel/types.hpp"

namespace ulel::test {

struct JointState {
  Vec3 q, dq, ddq;
};

class StateSampler {
 public:
  explicit StateSampler(unsigned seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

  Vec3 uniform3(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }

  /// q uniform inside the range of motion of config (Table 2.2).
  Vec3 insideRange(const model::DeviceConfig& config) {
    Vec3 q;
    for (int i = 0; i < kJoints; ++i) {
      const auto& j = config.joints[static_cast<size_t>(i)];
      q[i] = uniform(j.q_min_rad, j.q_max_rad);
    }
    return q;
  }

  /// A state with q anywhere in [-2 pi, 2 pi] (inside and outside the range of
  /// motion), |dq| <= 4 rad/s, |ddq| <= 20 rad/s².
  JointState anywhere() { return {uniform3(-6.3, 6.3), uniform3(-4.0, 4.0), uniform3(-20.0, 20.0)}; }

  /// Same velocities and accelerations, q inside the range of motion.
  JointState inside(const model::DeviceConfig& config) {
    return {insideRange(config), uniform3(-4.0, 4.0), uniform3(-20.0, 20.0)};
  }

  /// n states: the first half inside the range of motion, the rest anywhere.
  std::vector<JointState> mixed(const model::DeviceConfig& config, int n) {
    std::vector<JointState> out;
    out.reserve(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) out.push_back(k < n / 2 ? inside(config) : anywhere());
    return out;
  }

  std::mt19937_64& engine() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

}  // namespace ulel::test
