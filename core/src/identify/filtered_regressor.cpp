#include "ulel/identify/filtered_regressor.hpp"

#include "ulel/model/dynamics.hpp"

namespace ulel::identify {

FilteredRegressor::FilteredRegressor(double cutoff_hz, const Vec3& Ia)
    : fq_(cutoff_hz), ft_(cutoff_hz), fs_(cutoff_hz), Ia_(Ia) {}

void FilteredRegressor::reset(const Vec3& q0, const Vec3& tau0) noexcept {
  fq_.reset(q0);
  ft_.reset(tau0);
  fs_.reset(Vec3::Zero());
  W_.setZero();
  tau_ = tau0;
}

void FilteredRegressor::update(const model::Geometry& geo, const Vec3& q, const Vec3& v, const Vec3& tau,
                               double dt) noexcept {
  fq_.update(q, dt);
  ft_.update(tau, dt);
  Vec3 sgn;
  for (int i = 0; i < kJoints; ++i) sgn[i] = static_cast<double>((v[i] > 0.0) - (v[i] < 0.0));
  fs_.update(sgn, dt);
  W_ = model::regressor(geo, fq_.value(), fq_.rate(), fq_.acceleration());
  for (int i = 0; i < kJoints; ++i) W_(i, 13 + i) = fs_.value()[i];  // Fc columns (eq. 2.24 order)
  tau_ = ft_.value() - Ia_.cwiseProduct(fq_.acceleration());
}

}  // namespace ulel::identify
