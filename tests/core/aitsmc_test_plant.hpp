#pragma once
// A small exact-model plant for the AITSMC tests, independent of sim::Plant:
// tau = (M(q) + diag Ia) ddq + C dq + G + D(dq) with a given chi, stepped by RK4
// (model::forwardDynamics) with a zero-order hold on the torque. Optional additive
// white noise on the measured position at a given SNR and a velocity from the
// noisy position difference through a first-order low-pass.
#include <cmath>
#include <numbers>
#include <random>

#include "ulel/model/dynamics.hpp"
#include "ulel/model/geometry.hpp"
#include "ulel/types.hpp"

namespace ulel::test_support {

struct ExactPlant {
  model::Geometry geo{};
  Chi chi = Chi::Zero();
  Vec3 Ia = Vec3::Zero();
  int substeps = 4;
  Vec3 q = Vec3::Zero();
  Vec3 dq = Vec3::Zero();

  void step(const Vec3& tau, double dt) {
    const double h = dt / substeps;
    for (int k = 0; k < substeps; ++k) {
      const Vec3 a1 = model::forwardDynamics(geo, chi, Ia, q, dq, tau);
      const Vec3 q2 = q + 0.5 * h * dq, v2 = dq + 0.5 * h * a1;
      const Vec3 a2 = model::forwardDynamics(geo, chi, Ia, q2, v2, tau);
      const Vec3 q3 = q + 0.5 * h * v2, v3 = dq + 0.5 * h * a2;
      const Vec3 a3 = model::forwardDynamics(geo, chi, Ia, q3, v3, tau);
      const Vec3 q4 = q + h * v3, v4 = dq + h * a3;
      const Vec3 a4 = model::forwardDynamics(geo, chi, Ia, q4, v4, tau);
      q += h / 6.0 * (dq + 2.0 * v2 + 2.0 * v3 + v4);
      dq += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    }
  }
};

/// Additive white noise on position and velocity, each at a given SNR with respect to
/// a signal RMS (the thesis's "40 dB SNR noise on positions and velocities", §5.6).
struct WhiteNoiseSensor {
  Vec3 sigma_q_rad = Vec3::Zero();
  Vec3 sigma_dq_radps = Vec3::Zero();
  std::mt19937_64 rng{20261213};
  std::normal_distribution<double> normal{0.0, 1.0};

  static WhiteNoiseSensor atSnr(double snr_db, const Vec3& q_rms, const Vec3& dq_rms) {
    WhiteNoiseSensor s;
    const double k = std::pow(10.0, -snr_db / 20.0);
    s.sigma_q_rad = k * q_rms;
    s.sigma_dq_radps = k * dq_rms;
    return s;
  }
  void measure(const Vec3& q, const Vec3& dq, Vec3& q_meas, Vec3& dq_meas) {
    for (int i = 0; i < 3; ++i) {
      q_meas[i] = q[i] + sigma_q_rad[i] * normal(rng);
      dq_meas[i] = dq[i] + sigma_dq_radps[i] * normal(rng);
    }
  }
};

/// Noisy position and low-pass-filtered difference velocity.
struct NoisySensor {
  Vec3 sigma_rad = Vec3::Zero();
  double cutoff_hz = 50.0;
  std::mt19937_64 rng{7};
  std::normal_distribution<double> normal{0.0, 1.0};
  Vec3 q_prev = Vec3::Zero();
  Vec3 dq_filt = Vec3::Zero();
  bool first = true;

  void measure(const Vec3& q_true, double dt, Vec3& q_meas, Vec3& dq_meas) {
    for (int i = 0; i < 3; ++i) q_meas[i] = q_true[i] + sigma_rad[i] * normal(rng);
    if (first) {
      q_prev = q_meas;
      first = false;
    }
    const Vec3 raw = (q_meas - q_prev) / dt;
    const double a = 1.0 - std::exp(-2.0 * std::numbers::pi * cutoff_hz * dt);
    dq_filt += a * (raw - dq_filt);
    q_prev = q_meas;
    dq_meas = dq_filt;
  }
};

}  // namespace ulel::test_support
