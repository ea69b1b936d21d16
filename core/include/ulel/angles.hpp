#pragma once
// Degrees <-> radians, the one place for the factor. Everything inside is SI (rad, rad/s);
// degrees appear only at the user interface and in files that name the unit (_deg).
#include <numbers>

#include "ulel/types.hpp"

namespace ulel {

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

[[nodiscard]] constexpr double degToRad(double deg) noexcept { return deg * kRadPerDeg; }
[[nodiscard]] constexpr double radToDeg(double rad) noexcept { return rad * kDegPerRad; }
/// Per joint (also for rates: deg/s <-> rad/s).
[[nodiscard]] inline Vec3 degToRad(const Vec3& deg) { return deg * kRadPerDeg; }
[[nodiscard]] inline Vec3 radToDeg(const Vec3& rad) { return rad * kDegPerRad; }

}  // namespace ulel
