#pragma once
// The trend of one metric across a patient's sessions as a Qt Chart: x = the session's start
// (QDateTimeAxis, the locale's short date format), y = the metric, one series per joint.
// Each joint has a scatter series with every known value (named after the joint, object name
// "trend-<metric>-<joint key>", which the legend shows) and line series joining consecutive
// known values only: a session whose value is null ("—") stays a gap, never a zero.
// Joints differ by colour and by marker shape (colour never carries meaning alone).
// The GUI shows the chart in a QChartView; the PDF report paints it. GUI thread only.
#include <QLocale>
#include <optional>
#include <vector>

#include "report/report_text.hpp"
#include "ulel/database/progress_report.hpp"

QT_BEGIN_NAMESPACE
class QChart;
QT_END_NAMESPACE

namespace ulel::app::report {

/// A value axis's range and ticks on "nice" numbers (1, 2, 2.5 or 5 times a power of ten).
struct NiceAxis {
  double lower = 0.0;
  double upper = 1.0;
  double step = 0.25;  ///< between ticks
  int ticks = 5;       ///< tick count, lower and upper included
  int decimals = 2;    ///< the labels' decimals: as many as the step needs, no more
};

/// The axis for values in [lo, hi] (finite, lo <= hi): at most max_ticks ticks (>= 3) on nice
/// numbers, the range a little wider than the values. A nearly flat series is shown flat: the
/// span is at least min_relative_span x |the values| (and at least min_span), so two sessions that
/// differ in the fourth digit do not fill the chart with labels that differ in the fourth digit.
/// `non_negative`: a metric that cannot be negative starts at 0 at the lowest.
[[nodiscard]] NiceAxis niceAxis(double lo, double hi, bool non_negative, int max_ticks = 6,
                                double min_relative_span = 0.2, double min_span = 1e-3);

/// The metric of `joint` in each session of `progress`, in session order (nullopt: a gap).
[[nodiscard]] std::vector<std::optional<double>> trendValues(const database::ProgressReport& progress,
                                                             TrendMetric metric, int joint);

/// A new chart (the caller owns it). `print`: sizes for the PDF (smaller fonts, no animation).
[[nodiscard]] QChart* buildTrendChart(const database::ProgressReport& progress, TrendMetric metric,
                                      const QLocale& locale = QLocale(), bool print = false);

}  // namespace ulel::app::report
