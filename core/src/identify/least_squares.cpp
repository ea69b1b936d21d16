#include "ulel/identify/least_squares.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ulel/model/device_config.hpp"

namespace ulel::identify {
namespace {
constexpr double kMinAxisInertia_kgm2 = 1e-6;
}  // namespace

FrictionFit fitFriction(const std::vector<double>& v, const std::vector<double>& tau) {
  if (v.size() != tau.size())
    throw std::invalid_argument("fitFriction: velocity_radps and torque_Nm must have the same size");
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  std::vector<double> distinct;
  for (size_t k = 0; k < v.size(); ++k) {
    if (!std::isfinite(v[k]) || !std::isfinite(tau[k]))
      throw std::invalid_argument("fitFriction: sample " + std::to_string(k) + " is not finite");
    const Eigen::Vector2d a((v[k] > 0.0) - (v[k] < 0.0), v[k]);
    A += a * a.transpose();
    b += a * tau[k];
    if (v[k] != 0.0 && std::none_of(distinct.begin(), distinct.end(), [&](double d) { return d == v[k]; }))
      distinct.push_back(v[k]);
  }
  if (distinct.size() < 2 || std::abs(A.determinant()) <= 1e-12 * A.squaredNorm())
    throw std::invalid_argument("fitFriction: needs at least two distinct nonzero velocities to separate Fc from Fv");
  const Eigen::Vector2d x = A.ldlt().solve(b);
  FrictionFit f;
  f.coulomb_Nm = x[0];
  f.viscous_Nmsprad = x[1];
  f.samples = static_cast<long>(v.size());
  double ss = 0.0;
  for (size_t k = 0; k < v.size(); ++k) {
    const double r = tau[k] - x[0] * ((v[k] > 0.0) - (v[k] < 0.0)) - x[1] * v[k];
    ss += r * r;
  }
  f.rms_residual_Nm = std::sqrt(ss / static_cast<double>(v.size()));
  return f;
}

ParameterBounds cadBounds(const Chi& cad, double min_half_width, double friction_fraction) {
  ParameterBounds b;
  for (int i = 0; i < kParams; ++i) {
    const double x = cad[i];
    if (i == 0 || i == 3 || i == 10) {    // ZZ1R, ZZ2R, ZZ3
      b.lower[i] = kMinAxisInertia_kgm2;  // "0": strictly positive, as model::validate requires
      b.upper[i] = std::max(2.0 * x, min_half_width);
    } else if (i >= 13) {  // Fc, Fv
      b.lower[i] = std::max(0.0, x - friction_fraction * std::abs(x));
      b.upper[i] = x + friction_fraction * std::abs(x);
    } else {
      const double h = std::max(2.0 * std::abs(x), min_half_width);
      b.lower[i] = x - h;
      b.upper[i] = x + h;
    }
  }
  return b;
}

void LeastSquaresAccumulator::add(const Regressor& W, const Vec3& tau) noexcept {
  if (!W.allFinite() || !tau.allFinite()) return;
  H_.noalias() += W.transpose() * W;
  g_.noalias() += W.transpose() * tau;
  tt_ += tau.squaredNorm();
  rows_ += kJoints;
}

double LeastSquaresAccumulator::residualSquaredSum(const Chi& chi) const noexcept {
  return std::max(0.0, tt_ - 2.0 * chi.dot(g_) + chi.dot(H_ * chi));
}

BoundedLsResult boundedLeastSquares(const LeastSquaresAccumulator& data, const ParameterBounds& bounds,
                                    const Chi& prior, double ridge) {
  const auto& names = model::chiNames();
  for (int i = 0; i < kParams; ++i) {
    const std::string n = names[static_cast<size_t>(i)];
    if (!(bounds.lower[i] <= bounds.upper[i]))
      throw std::invalid_argument("boundedLeastSquares: lower bound of " + n + " exceeds its upper bound");
    if (!(prior[i] >= bounds.lower[i] && prior[i] <= bounds.upper[i]))
      throw std::invalid_argument("boundedLeastSquares: prior value of " + n + " lies outside its bounds");
  }
  if (data.rows() == 0) throw std::invalid_argument("boundedLeastSquares: no data accumulated");
  if (!(ridge >= 0.0)) throw std::invalid_argument("boundedLeastSquares: ridge must be >= 0");

  // Objective 1/2 x'Hx - g'x with H, g from the data plus the ridge towards prior.
  const double mu = ridge * std::max(data.normalMatrix().trace(), 1e-300) / kParams;
  const Eigen::MatrixXd H = data.normalMatrix() + mu * ChiMatrix::Identity();
  const Eigen::VectorXd g = data.normalVector() + mu * prior;
  const Eigen::VectorXd lo = bounds.lower, hi = bounds.upper;

  Eigen::VectorXd x = prior;
  // state: 0 free, -1 at lower, +1 at upper. Degenerate boxes are fixed for good.
  std::vector<int> state(kParams, 0);
  for (int i = 0; i < kParams; ++i)
    if (lo[i] == hi[i]) state[static_cast<size_t>(i)] = -1;
  BoundedLsResult res;
  const double tol = 1e-12 * std::max(1.0, g.cwiseAbs().maxCoeff());
  for (res.iterations = 0; res.iterations < 500; ++res.iterations) {
    std::vector<int> F;
    for (int i = 0; i < kParams; ++i)
      if (state[static_cast<size_t>(i)] == 0) F.push_back(i);
    Eigen::VectorXd z = x;
    if (!F.empty()) {
      const auto nf = static_cast<Eigen::Index>(F.size());
      Eigen::MatrixXd Hff(nf, nf);
      Eigen::VectorXd rhs(nf);
      for (Eigen::Index a = 0; a < nf; ++a) {
        rhs[a] = g[F[static_cast<size_t>(a)]];
        for (int j = 0; j < kParams; ++j)
          if (state[static_cast<size_t>(j)] != 0) rhs[a] -= H(F[static_cast<size_t>(a)], j) * x[j];
        for (Eigen::Index c = 0; c < nf; ++c) Hff(a, c) = H(F[static_cast<size_t>(a)], F[static_cast<size_t>(c)]);
      }
      const Eigen::VectorXd zf = Hff.ldlt().solve(rhs);
      for (Eigen::Index a = 0; a < nf; ++a) z[F[static_cast<size_t>(a)]] = zf[a];
    }
    // Step from x towards z, stopping at the first bound crossed.
    double step = 1.0;
    int blocking = -1;
    for (int i : F) {
      if (z[i] < lo[i] && z[i] < x[i]) {
        const double s = (lo[i] - x[i]) / (z[i] - x[i]);
        if (s < step) step = s, blocking = i;
      } else if (z[i] > hi[i] && z[i] > x[i]) {
        const double s = (hi[i] - x[i]) / (z[i] - x[i]);
        if (s < step) step = s, blocking = i;
      }
    }
    x += step * (z - x);
    if (blocking >= 0) {
      // Pin every free variable that reached (or crossed by round-off) its bound.
      for (int i : F) {
        if (x[i] <= lo[i] + 1e-15 * std::abs(lo[i]))
          x[i] = lo[i], state[static_cast<size_t>(i)] = -1;
        else if (x[i] >= hi[i] - 1e-15 * std::abs(hi[i]))
          x[i] = hi[i], state[static_cast<size_t>(i)] = 1;
      }
      continue;
    }
    // Optimal on the free set: check the multipliers of the active bounds.
    const Eigen::VectorXd grad = H * x - g;  // d/dx of the objective
    int release = -1;
    double worst = tol;
    for (int i = 0; i < kParams; ++i) {
      if (lo[i] == hi[i]) continue;
      const int st = state[static_cast<size_t>(i)];
      const double viol = st == -1 ? -grad[i] : (st == 1 ? grad[i] : 0.0);  // > 0: wants to leave the bound
      if (viol > worst) worst = viol, release = i;
    }
    if (release < 0) {
      res.converged = true;
      break;
    }
    state[static_cast<size_t>(release)] = 0;
  }
  res.chi = x;
  for (int i = 0; i < kParams; ++i)
    if (state[static_cast<size_t>(i)] != 0) ++res.active_bounds;
  return res;
}

}  // namespace ulel::identify
