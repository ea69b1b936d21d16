#include "ulel/sim/human_arm.hpp"
#include "ulel/angles.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ulel::sim {
namespace {

// de Leva (1996), male: segment length at the mean height 1.741 m, mass fraction,
// COM from the proximal joint and radii of gyration (sagittal, transverse,
// longitudinal) as fractions of the segment length.
struct DeLevaSegment {
  double mean_length_m, mass_fraction, com_fraction, r_sag, r_trans, r_long;
};
constexpr double kDeLevaMeanHeight_m = 1.741;
constexpr DeLevaSegment kDeLeva[kJoints] = {
    {0.2817, 0.0271, 0.5772, 0.285, 0.269, 0.158},  // upper arm
    {0.2689, 0.0162, 0.4574, 0.276, 0.265, 0.121},  // forearm
    {0.0862, 0.0061, 0.7900, 0.628, 0.513, 0.401},  // hand
};

constexpr double kDeg = kRadPerDeg;

double parseNumber(const std::string& text, const std::string& whole, const char* what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  while (used < text.size() && text[used] == ' ') ++used;
  if (used == 0 || used != text.size() || !std::isfinite(v)) {
    throw std::invalid_argument("subject \"" + whole + "\": " + what + " \"" + text +
                                "\" is not a number (expected none, A, B or HEIGHT_M,MASS_KG such as 1.80,82)");
  }
  return v;
}

}  // namespace

HumanArmConfig HumanArmConfig::fromAnthropometry(double height_m, double body_mass_kg) {
  if (!std::isfinite(height_m) || height_m < 1.0 || height_m > 2.5) {
    throw std::invalid_argument("subject height_m = " + std::to_string(height_m) + " must lie in [1.0, 2.5] m");
  }
  if (!std::isfinite(body_mass_kg) || body_mass_kg < 20.0 || body_mass_kg > 250.0) {
    throw std::invalid_argument("subject body_mass_kg = " + std::to_string(body_mass_kg) + " must lie in [20, 250] kg");
  }
  HumanArmConfig c;
  c.height_m = height_m;
  c.body_mass_kg = body_mass_kg;
  const double scale = height_m / kDeLevaMeanHeight_m;
  for (int i = 0; i < kJoints; ++i) {
    const DeLevaSegment& d = kDeLeva[i];
    SegmentParameters& s = c.segments[static_cast<std::size_t>(i)];
    s.mass_kg = d.mass_fraction * body_mass_kg;
    s.length_m = d.mean_length_m * scale;
    s.com_from_proximal_m = d.com_fraction * s.length_m;
    s.gyration_sagittal_m = d.r_sag * s.length_m;
    s.gyration_transverse_m = d.r_trans * s.length_m;
    s.gyration_longitudinal_m = d.r_long * s.length_m;
  }
  c.stiffness_Nmprad = Vec3(1.0, 1.0, 1.0);
  c.damping_Nmsprad = 0.05 * c.stiffness_Nmprad;
  c.neutral_rad = Vec3(0.0, 107.0 * kDeg, 0.0);
  return c;
}

std::optional<HumanArmConfig> parseSubject(const std::string& text) {
  if (text == "none") return std::nullopt;
  if (text == "A") return HumanArmConfig::subjectA();
  if (text == "B") return HumanArmConfig::subjectB();
  const auto comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) {
    throw std::invalid_argument("subject \"" + text +
                                "\" not understood: expected none, A, B or HEIGHT_M,MASS_KG such as 1.80,82");
  }
  const double h = parseNumber(text.substr(0, comma), text, "height");
  const double m = parseNumber(text.substr(comma + 1), text, "mass");
  return HumanArmConfig::fromAnthropometry(h, m);
}

Chi armBaseParameters(const model::Geometry& geo, const HumanArmConfig& arm) noexcept {
  std::array<model::LinkInertia, kJoints> links{};
  for (int i = 0; i < kJoints; ++i) {
    const SegmentParameters& s = arm.segments[static_cast<std::size_t>(i)];
    const double m = s.mass_kg;
    Mat3 Ic = Mat3::Zero();
    Ic(0, 0) = m * s.gyration_longitudinal_m * s.gyration_longitudinal_m;
    Ic(1, 1) = m * s.gyration_transverse_m * s.gyration_transverse_m;
    Ic(2, 2) = m * s.gyration_sagittal_m * s.gyration_sagittal_m;
    links[static_cast<std::size_t>(i)] =
        model::LinkInertia::fromCentroidal(m, Vec3(s.com_from_proximal_m, 0.0, 0.0), Ic);
  }
  return model::groupBaseParameters(geo, links, model::JointFriction{});
}

}  // namespace ulel::sim
