#pragma once
#include <numbers>

namespace ulel::sim {

/// An incremental encoder's quantization step at the joint, dQ = 2 pi / (counts N), rad: `counts_per_rev`
/// motor-side increments per revolution behind a transmission of ratio N. 0 when counts_per_rev <= 0 (no encoder
/// quantization). The plant's measurement, the drives' position scaling (canopen/cst_scaling.hpp) and the
/// observers' noise models all use this one.
[[nodiscard]] constexpr double encoderStep_rad(double counts_per_rev, double transmission_ratio) noexcept {
  return counts_per_rev > 0.0 ? 2.0 * std::numbers::pi / (counts_per_rev * transmission_ratio) : 0.0;
}

}  // namespace ulel::sim
