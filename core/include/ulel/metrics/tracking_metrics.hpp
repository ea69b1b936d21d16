#pragma once
// Tracking figures as the thesis defines them (Table 4.1, §4.5.2), accumulated
// sample by sample over a time window [from_s, to_s]:
//   RTE_i = sqrt(sum e_i^2) / sqrt(sum q_i^2)   (reported in percent)
//   MCV_i = max |u_i|                            (N·m)
// plus the maximum absolute tracking error and RMS error. RT-safe: add() does
// no allocation, I/O or exception.
#include <cmath>
#include <limits>

#include "ulel/types.hpp"

namespace ulel::metrics {

struct TrackingSummary {
  Vec3 rte_percent = Vec3::Zero();
  Vec3 mcv_Nm = Vec3::Zero();
  Vec3 max_abs_error_rad = Vec3::Zero();
  Vec3 rms_error_rad = Vec3::Zero();
  long samples = 0;
};

class TrackingMetrics {
 public:
  explicit TrackingMetrics(double from_s = 0.0, double to_s = std::numeric_limits<double>::infinity()) noexcept
      : from_s_(from_s), to_s_(to_s) {}

  /// Adds one sample if t_s lies in the window. RT-safe.
  void add(double t_s, const Vec3& q_rad, const Vec3& qd_rad, const Vec3& u_Nm) noexcept {
    if (t_s < from_s_ || t_s > to_s_) return;
    const Vec3 e = qd_rad - q_rad;
    sum_e2_ += e.cwiseAbs2();
    sum_q2_ += q_rad.cwiseAbs2();
    max_abs_e_ = max_abs_e_.cwiseMax(e.cwiseAbs());
    mcv_ = mcv_.cwiseMax(u_Nm.cwiseAbs());
    ++n_;
  }

  [[nodiscard]] TrackingSummary summary() const noexcept {
    TrackingSummary s;
    s.samples = n_;
    if (n_ == 0) return s;
    for (int i = 0; i < kJoints; ++i) {
      s.rte_percent[i] = sum_q2_[i] > 0.0 ? 100.0 * std::sqrt(sum_e2_[i]) / std::sqrt(sum_q2_[i])
                                          : std::numeric_limits<double>::quiet_NaN();
      s.rms_error_rad[i] = std::sqrt(sum_e2_[i] / static_cast<double>(n_));
    }
    s.mcv_Nm = mcv_;
    s.max_abs_error_rad = max_abs_e_;
    return s;
  }

 private:
  double from_s_, to_s_;
  Vec3 sum_e2_ = Vec3::Zero(), sum_q2_ = Vec3::Zero();
  Vec3 max_abs_e_ = Vec3::Zero(), mcv_ = Vec3::Zero();
  long n_ = 0;
};

/// RMS and peak of an estimation error (e.g. tau_h - tau_h_hat) over a window. RT-safe.
class ErrorStatistics {
 public:
  explicit ErrorStatistics(double from_s = 0.0, double to_s = std::numeric_limits<double>::infinity()) noexcept
      : from_s_(from_s), to_s_(to_s) {}
  void add(double t_s, const Vec3& error) noexcept {
    if (t_s < from_s_ || t_s > to_s_) return;
    sum2_ += error.cwiseAbs2();
    peak_ = peak_.cwiseMax(error.cwiseAbs());
    ++n_;
  }
  [[nodiscard]] Vec3 rms() const noexcept {
    return n_ > 0 ? Vec3((sum2_ / static_cast<double>(n_)).cwiseSqrt()) : Vec3::Zero();
  }
  [[nodiscard]] Vec3 peak() const noexcept { return peak_; }
  [[nodiscard]] long samples() const noexcept { return n_; }

 private:
  double from_s_, to_s_;
  Vec3 sum2_ = Vec3::Zero(), peak_ = Vec3::Zero();
  long n_ = 0;
};

}  // namespace ulel::metrics
