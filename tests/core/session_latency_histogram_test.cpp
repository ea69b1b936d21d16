#include "ulel/session/latency_histogram.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace ulel::session {
namespace {

TEST(SessionLatencyHistogram, PercentilesMatchExactQuantilesWithinOneBin) {
  std::mt19937_64 rng(7);
  std::lognormal_distribution<double> dist(std::log(20.0), 0.8);  // ~20 us, heavy tail
  LatencyHistogram h;
  std::vector<double> values;
  for (int i = 0; i < 100000; ++i) {
    const double v = dist(rng);
    values.push_back(v);
    h.record(v);
  }
  std::sort(values.begin(), values.end());
  const double bin_ratio = std::pow(10.0, 1.0 / LatencyHistogram::kBinsPerDecade);  // ~1.049
  for (double p : {0.5, 0.9, 0.99, 0.999}) {
    const double exact = values[static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size()))) - 1];
    const double est = h.percentile(p);
    EXPECT_GE(est, exact) << p;              // upper bin edge
    EXPECT_LE(est, exact * bin_ratio) << p;  // within one bin
  }
  EXPECT_DOUBLE_EQ(h.max(), values.back());
  EXPECT_LE(h.percentile(1.0), h.max());
  EXPECT_EQ(h.count(), 100000u);
}

TEST(SessionLatencyHistogram, MonotoneAndClampedAtTheEnds) {
  LatencyHistogram h;
  EXPECT_EQ(h.percentile(0.5), 0.0);  // empty
  h.record(-3.0);                     // counts as 0
  h.record(1e9);                      // beyond the range: last bin
  h.record(50.0);
  EXPECT_EQ(h.binCount(0), 1u);
  EXPECT_EQ(h.binCount(LatencyHistogram::kBins - 1), 1u);
  EXPECT_LE(h.percentile(0.3), h.percentile(0.6));
  EXPECT_LE(h.percentile(0.6), h.percentile(1.0));
  EXPECT_DOUBLE_EQ(h.max(), 1e9);
  // Bin edges: 48 per decade.
  EXPECT_NEAR(LatencyHistogram::binLower(LatencyHistogram::kBinsPerDecade), 1.0, 1e-12);
  EXPECT_EQ(LatencyHistogram::binIndex(1.0001), LatencyHistogram::kBinsPerDecade);
}

}  // namespace
}  // namespace ulel::session
