#pragma once
// A fixed-size histogram with logarithmically spaced bins for latencies and
// compute times in microseconds (0.1 us .. 1 s, 48 bins per decade, i.e. a
// bin width of about 5 %). The counts live inside the object, so the RT thread
// records without allocating. The exact maximum is tracked separately.
#include <array>
#include <cstdint>

namespace ulel::session {

class LatencyHistogram {
 public:
  static constexpr double kMinUs = 0.1;  ///< lower edge of the first bin
  static constexpr int kDecades = 7;     ///< up to 1e6 us
  static constexpr int kBinsPerDecade = 48;
  static constexpr int kBins = kDecades * kBinsPerDecade;

  /// Adds one value in microseconds (negative values count as 0, values above the
  /// range land in the last bin). RT-safe.
  void record(double value_us) noexcept;
  void clear() noexcept;

  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }
  [[nodiscard]] double max() const noexcept { return max_us_; }
  /// The p-quantile (0 < p <= 1) in us: the upper edge of the bin holding it,
  /// capped at the exact maximum, so percentile(a) <= percentile(b) <= max() for a <= b.
  /// 0 when empty.
  [[nodiscard]] double percentile(double p) const noexcept;
  /// Lower/upper edge of bin i in us.
  [[nodiscard]] static double binLower(int i) noexcept;
  [[nodiscard]] static double binUpper(int i) noexcept { return binLower(i + 1); }
  [[nodiscard]] static int binIndex(double value_us) noexcept;
  [[nodiscard]] std::uint64_t binCount(int i) const noexcept { return bins_[static_cast<std::size_t>(i)]; }

 private:
  std::array<std::uint64_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  double max_us_ = 0.0;
};

}  // namespace ulel::session
