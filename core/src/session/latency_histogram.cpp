#include "ulel/session/latency_histogram.hpp"

#include <cmath>

namespace ulel::session {

double LatencyHistogram::binLower(int i) noexcept {
  return kMinUs * std::pow(10.0, static_cast<double>(i) / static_cast<double>(kBinsPerDecade));
}

int LatencyHistogram::binIndex(double value_us) noexcept {
  if (!(value_us > kMinUs)) return 0;  // also catches NaN
  const double idx = std::floor(std::log10(value_us / kMinUs) * static_cast<double>(kBinsPerDecade));
  if (idx >= static_cast<double>(kBins - 1)) return kBins - 1;
  return static_cast<int>(idx);
}

void LatencyHistogram::record(double value_us) noexcept {
  if (!(value_us >= 0.0)) value_us = 0.0;
  ++bins_[static_cast<std::size_t>(binIndex(value_us))];
  ++count_;
  if (value_us > max_us_) max_us_ = value_us;
}

void LatencyHistogram::clear() noexcept {
  bins_.fill(0);
  count_ = 0;
  max_us_ = 0.0;
}

double LatencyHistogram::percentile(double p) const noexcept {
  if (count_ == 0) return 0.0;
  if (p > 1.0) p = 1.0;
  // Smallest bin whose cumulative count reaches ceil(p * count).
  double target = std::ceil(p * static_cast<double>(count_));
  if (target < 1.0) target = 1.0;
  std::uint64_t cumulative = 0;
  for (int i = 0; i < kBins; ++i) {
    cumulative += bins_[static_cast<std::size_t>(i)];
    if (static_cast<double>(cumulative) >= target) {
      const double upper = binUpper(i);
      return upper < max_us_ ? upper : max_us_;
    }
  }
  return max_us_;
}

}  // namespace ulel::session
