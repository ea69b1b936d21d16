#pragma once
// Off-line least-squares identification of thesis §2.6 (not RT; dynamic Eigen
// and std::vector allowed).
//  * Friction (eqs. 2.25-2.26): per joint, from constant-velocity ramps,
//    tau - G = Fc sign(dq) + Fv dq, solved by linear least squares.
//  * Inertial parameters (§2.6.2): the over-determined W chi = tau accumulated as
//    normal equations (19x19, nothing stored), solved as a box-constrained least
//    squares around the CAD values (thesis ranges, see cadBounds) by a primal
//    active-set method (Lawson-Hanson style: solve on the free set, step back to
//    the box, release the bound with the most negative multiplier), with an
//    optional small ridge towards the CAD values for the directions the data
//    does not excite.
#include <optional>
#include <vector>

#include "ulel/types.hpp"

namespace ulel::identify {

struct FrictionFit {
  double coulomb_Nm = 0.0;       ///< Fc
  double viscous_Nmsprad = 0.0;  ///< Fv
  double rms_residual_Nm = 0.0;
  long samples = 0;
};

/// Least squares of tau_k = Fc sign(v_k) + Fv v_k (eq. 2.26). Each sample is one
/// constant-velocity ramp (mean velocity, mean tau - G) or one raw sample. Throws
/// std::invalid_argument if the sizes differ, a value is not finite, or the data
/// cannot separate Fc from Fv (fewer than 2 distinct nonzero velocities).
[[nodiscard]] FrictionFit fitFriction(const std::vector<double>& velocity_radps, const std::vector<double>& torque_Nm);

struct ParameterBounds {
  Chi lower = Chi::Zero();
  Chi upper = Chi::Zero();
};

/// Thesis §2.6.2 ranges around the CAD values chi_cad:
///  * moments of inertia about the joint axes (ZZ1R, ZZ2R, ZZ3): [1e-6, 2 x] (0 excluded:
///    model::validate requires them positive);
///  * first moments, products of inertia and XX3R: x +- 2 |x|, widened to at least
///    +- min_half_width (a zero CAD value would otherwise be pinned at 0);
///  * friction (Fc, Fv): x +- friction_fraction x (identified beforehand by ramps).
/// The (grouped) base parameters have no separate masses, so the thesis's
/// "mass +- 50 %" has no entry of its own.
[[nodiscard]] ParameterBounds cadBounds(const Chi& chi_cad, double min_half_width = 0.0,
                                        double friction_fraction = 0.5);

/// Normal equations of W chi = tau, accumulated sample by sample.
class LeastSquaresAccumulator {
 public:
  void add(const Regressor& W, const Vec3& tau_Nm) noexcept;
  [[nodiscard]] const ChiMatrix& normalMatrix() const noexcept { return H_; }
  [[nodiscard]] const Chi& normalVector() const noexcept { return g_; }
  [[nodiscard]] double tauSquaredSum() const noexcept { return tt_; }
  [[nodiscard]] long rows() const noexcept { return rows_; }
  /// sum ||tau - W chi||^2 over the accumulated data.
  [[nodiscard]] double residualSquaredSum(const Chi& chi) const noexcept;

 private:
  ChiMatrix H_ = ChiMatrix::Zero();
  Chi g_ = Chi::Zero();
  double tt_ = 0.0;
  long rows_ = 0;
};

struct BoundedLsResult {
  Chi chi = Chi::Zero();
  int iterations = 0;
  bool converged = false;
  int active_bounds = 0;  ///< parameters that ended on a bound
};

/// min ||W chi - tau||^2 + mu ||chi - prior||^2 subject to lower <= chi <= upper,
/// mu = ridge * trace(H) / 19 (ridge >= 0, dimensionless). Throws
/// std::invalid_argument if lower > upper somewhere, prior is outside the box, or
/// the accumulator is empty.
[[nodiscard]] BoundedLsResult boundedLeastSquares(const LeastSquaresAccumulator& data, const ParameterBounds& bounds,
                                                  const Chi& prior, double ridge = 1e-8);

}  // namespace ulel::identify
