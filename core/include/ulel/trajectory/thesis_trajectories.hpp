#pragma once
// The reference motions of the thesis experiments, reproduced as published.
#include <limits>

#include "ulel/trajectory/reference.hpp"

namespace ulel::trajectory {

/// Eq. 4.29 (§4.5, Table 4.1): three simultaneous sinusoids. Note erratum 7 of
/// the model card: the elbow goes to 6 deg, below the 10 deg limit switch, and
/// q_d(0) != q(0). It is an experiment reproduction, never a clinical protocol.
class Thesis429Trajectory final : public ReferenceTrajectory {
 public:
  [[nodiscard]] ReferenceSample sample(double t_s) const noexcept override;
  [[nodiscard]] double duration() const noexcept override { return std::numeric_limits<double>::infinity(); }
};

}  // namespace ulel::trajectory
