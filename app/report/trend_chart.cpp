#include "report/trend_chart.hpp"

#include <QChart>
#include <QCoreApplication>
#include <QDateTimeAxis>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "text/joint_text.hpp"

namespace ulel::app::report {
namespace {

// Distinct for the common colour-vision deficiencies (Okabe–Ito), and each joint has its own marker.
constexpr std::array<QRgb, kJoints> kJointColours{0xff0072b2, 0xffd55e00, 0xff009e73};
constexpr std::array<QScatterSeries::MarkerShape, kJoints> kJointMarkers{
    QScatterSeries::MarkerShapeCircle, QScatterSeries::MarkerShapeRectangle, QScatterSeries::MarkerShapeTriangle};

}  // namespace

NiceAxis niceAxis(double lo, double hi, bool non_negative, int max_ticks, double min_relative_span, double min_span) {
  max_ticks = std::max(max_ticks, 3);
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) return {};
  // The span to show: the values' own plus a margin, never less than the floor for flat data.
  const double magnitude = std::max(std::abs(lo), std::abs(hi));
  const double floor_span = std::max(min_span, min_relative_span * magnitude);
  double span = hi - lo;
  double a = lo - 0.08 * span, b = hi + 0.08 * span;
  if (b - a < floor_span) {
    const double mid = 0.5 * (lo + hi);
    a = mid - 0.5 * floor_span;
    b = mid + 0.5 * floor_span;
  }
  if (non_negative && lo >= 0.0 && a < 0.0) {  // slide up rather than dip below zero
    b -= a;
    a = 0.0;
  }
  span = b - a;
  // The smallest nice step that covers [a, b] in max_ticks - 1 intervals.
  constexpr std::array<double, 4> kMantissas{1.0, 2.0, 2.5, 5.0};
  const double raw = span / (max_ticks - 1);
  double exponent = std::floor(std::log10(raw));
  NiceAxis axis;
  for (int attempt = 0; attempt < 3; ++attempt, exponent += 1.0) {
    const double power = std::pow(10.0, exponent);
    bool found = false;
    for (const double m : kMantissas) {
      const double step = m * power;
      const double lower = std::floor(a / step + 1e-9) * step;
      const double upper = std::ceil(b / step - 1e-9) * step;
      const int ticks = static_cast<int>(std::lround((upper - lower) / step)) + 1;
      if (ticks > max_ticks) continue;
      axis.lower = lower;
      axis.upper = upper;
      axis.step = step;
      axis.ticks = std::max(ticks, 2);
      // 2.5 x 10^e needs one decimal more than 10^e.
      axis.decimals = std::max(0, static_cast<int>(-exponent) + (m == 2.5 ? 1 : 0));
      found = true;
      break;
    }
    if (found) break;
  }
  if (non_negative && lo >= 0.0 && axis.lower < 0.0) axis.lower = 0.0;
  return axis;
}

std::vector<std::optional<double>> trendValues(const database::ProgressReport& progress, TrendMetric metric,
                                               int joint) {
  std::vector<std::optional<double>> out;
  out.reserve(progress.sessions.size());
  for (const auto& s : progress.sessions) out.push_back(metricValue(s.joints[static_cast<std::size_t>(joint)], metric));
  return out;
}

QChart* buildTrendChart(const database::ProgressReport& progress, TrendMetric metric, const QLocale& locale,
                        bool print) {
  auto* chart = new QChart();
  chart->setAnimationOptions(QChart::NoAnimation);
  chart->setLocale(locale);
  chart->setLocalizeNumbers(true);
  QFont title_font = chart->titleFont();
  title_font.setBold(true);
  if (print) title_font.setPointSizeF(9.0);
  chart->setTitleFont(title_font);
  chart->setTitle(QStringLiteral("%1 (%2)").arg(metricTitle(metric), metricUnit(metric)));
  if (print) {
    chart->setMargins(QMargins(4, 4, 4, 4));
    chart->setBackgroundRoundness(0);
  }

  auto* x_axis = new QDateTimeAxis();
  x_axis->setFormat(locale.dateFormat(QLocale::ShortFormat));
  x_axis->setTickCount(4);
  auto* y_axis = new QValueAxis();
  y_axis->setTitleText(metricUnit(metric));
  if (print) {
    QFont f = x_axis->labelsFont();
    f.setPointSizeF(7.0);
    x_axis->setLabelsFont(f);
    y_axis->setLabelsFont(f);
    y_axis->setTitleFont(f);
    QFont lf = chart->legend()->font();
    lf.setPointSizeF(7.5);
    chart->legend()->setFont(lf);
  }
  chart->addAxis(x_axis, Qt::AlignBottom);
  chart->addAxis(y_axis, Qt::AlignLeft);
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);  // the joint's marker, not only its colour

  std::vector<qint64> x_ms;
  x_ms.reserve(progress.sessions.size());
  for (const auto& s : progress.sessions) x_ms.push_back(parseStoredTime(s.date).toMSecsSinceEpoch());

  double y_min = std::numeric_limits<double>::infinity(), y_max = -y_min;
  int known = 0;
  for (int j = 0; j < kJoints; ++j) {
    const auto values = trendValues(progress, metric, j);
    const QColor colour = QColor::fromRgba(kJointColours[static_cast<std::size_t>(j)]);
    auto* points = new QScatterSeries();
    points->setName(jointLabel(j));
    points->setObjectName(QStringLiteral("trend-%1-%2").arg(metricKey(metric), jointKey(j)));
    points->setMarkerShape(kJointMarkers[static_cast<std::size_t>(j)]);
    points->setMarkerSize(print ? 7.0 : 9.0);
    points->setColor(colour);
    points->setBorderColor(colour.darker(130));
    std::vector<QLineSeries*> segments;
    QLineSeries* run = nullptr;
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!values[i]) {
        run = nullptr;  // the gap ends the line
        continue;
      }
      const QPointF p(static_cast<double>(x_ms[i]), *values[i]);
      points->append(p);
      y_min = std::min(y_min, *values[i]);
      y_max = std::max(y_max, *values[i]);
      ++known;
      if (run == nullptr) {
        run = new QLineSeries();
        run->setObjectName(QStringLiteral("trend-line-%1-%2").arg(metricKey(metric), jointKey(j)));
        QPen pen(colour);
        pen.setWidthF(print ? 1.2 : 2.0);
        run->setPen(pen);
        segments.push_back(run);
      }
      run->append(p);
    }
    for (auto* line : segments) {
      chart->addSeries(line);
      line->attachAxis(x_axis);
      line->attachAxis(y_axis);
      for (auto* marker : chart->legend()->markers(line)) marker->setVisible(false);
    }
    chart->addSeries(points);
    points->attachAxis(x_axis);
    points->attachAxis(y_axis);
  }

  // Axis ranges: every session's date (also those without a value), and the values with a margin.
  if (!x_ms.empty()) {
    const auto [lo, hi] = std::minmax_element(x_ms.begin(), x_ms.end());
    qint64 pad = (*hi - *lo) / 20;
    if (pad <= 0) pad = 12LL * 3600 * 1000;  // one day wide around a single date
    x_axis->setRange(QDateTime::fromMSecsSinceEpoch(*lo - pad), QDateTime::fromMSecsSinceEpoch(*hi + pad));
    // Sessions within two days of each other: their times tell them apart, not their dates.
    if (*hi - *lo < 2LL * 24 * 3600 * 1000) x_axis->setFormat(locale.timeFormat(QLocale::ShortFormat));
    x_axis->setTickCount(4);  // room for a whole date under each tick
  } else {
    const QDateTime now = QDateTime::currentDateTime();
    x_axis->setRange(now.addDays(-1), now.addDays(1));
  }
  if (known > 0) {
    // Ticks on nice numbers with as many decimals as their step needs (in the chart's locale,
    // setLocalizeNumbers); fewer ticks in the smaller printed chart, so labels never crowd.
    // The span floor: 20 % of the values, and five units of the metric's last shown decimal.
    const double min_span = 5.0 * std::pow(10.0, -metricPrecision(metric));
    const NiceAxis nice = niceAxis(y_min, y_max, y_min >= 0.0, print ? 5 : 6, 0.2, min_span);
    y_axis->setRange(nice.lower, nice.upper);
    y_axis->setTickCount(nice.ticks);
    y_axis->setMinorTickCount(0);
    y_axis->setLabelFormat(QStringLiteral("%.%1f").arg(nice.decimals));
  } else {
    y_axis->setRange(0.0, 1.0);
    y_axis->setTickCount(5);
    y_axis->setLabelFormat(QStringLiteral("%.2f"));
    chart->setTitle(QCoreApplication::translate("ReportText", "%1 (%2): no value yet")
                        .arg(metricTitle(metric), metricUnit(metric)));
  }
  return chart;
}

}  // namespace ulel::app::report
