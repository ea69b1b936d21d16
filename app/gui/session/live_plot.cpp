#include "gui/session/live_plot.hpp"

#include <QChart>
#include <QChartView>
#include <QGraphicsItem>
#include <QGridLayout>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QPen>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <limits>

#include "text/joint_text.hpp"
#include "ulel/angles.hpp"

namespace ulel::app {

namespace {

QPen pen(const QColor& c, qreal width, Qt::PenStyle style = Qt::SolidLine) {
  QPen p(c);
  p.setWidthF(width);
  p.setStyle(style);
  return p;
}

/// Axis range covering [lo, hi] with at least `min_span`, on multiples of `step`; the axis is only
/// touched when the data leave it or use less than half of it (a new range re-lays the chart out,
/// the most expensive part of a frame).
void setRange(QValueAxis* axis, double lo, double hi, double min_span, double step) {
  if (!(lo <= hi)) return;
  if (hi - lo < min_span) {
    const double mid = 0.5 * (lo + hi);
    lo = mid - 0.5 * min_span;
    hi = mid + 0.5 * min_span;
  }
  const double cur_lo = axis->min(), cur_hi = axis->max();
  const bool inside = lo >= cur_lo && hi <= cur_hi;
  const bool tight_enough = (hi - lo) >= 0.5 * (cur_hi - cur_lo);
  if (inside && tight_enough) return;
  const double new_lo = step * std::floor((lo - 0.1 * (hi - lo)) / step);
  const double new_hi = step * std::ceil((hi + 0.1 * (hi - lo)) / step);
  axis->setRange(new_lo, new_hi);
}

}  // namespace

/// The curves of one chart, drawn over its plot area (live_plot.hpp: Drawing): each series'
/// points in axis units, mapped to pixels at paint time with the axes' current ranges, one
/// polyline per curve in the series' pen, only while the series is visible.
class LivePlotTraces final : public QGraphicsItem {
 public:
  LivePlotTraces(QChart* chart, QValueAxis* time, QValueAxis* angle, QValueAxis* torque,
                 const std::array<QLineSeries*, LivePlot::kSeriesCount>& series)
      : QGraphicsItem(chart), time_(time), angle_(angle), torque_(torque), series_(series) {
    for (auto& p : points_) p.reserve(static_cast<qsizetype>(2 * LivePlot::kCapacity));  // two per bucket at most
    pixels_.reserve(static_cast<qsizetype>(LivePlot::kCapacity));
    setZValue(1000.0);  // over the (empty) series and the grid
    QObject::connect(chart, &QChart::plotAreaChanged, chart, [this](const QRectF& area) { setArea(area); });
    setArea(chart->plotArea());
  }
  QRectF boundingRect() const override { return QRectF(QPointF(-1.0, -1.0), size_ + QSizeF(2.0, 2.0)); }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* /*option*/, QWidget* /*widget*/) override {
    if (size_.isEmpty()) return;
    const double w = size_.width(), h = size_.height();
    const double t0 = time_->min(), sx = w / (time_->max() - t0);
    painter->setClipRect(QRectF(QPointF(-0.5, -0.5), size_ + QSizeF(1.0, 1.0)));
    for (int s = 0; s < LivePlot::kSeriesCount; ++s) {
      const auto ss = static_cast<std::size_t>(s);
      const QList<QPointF>& pts = points_[ss];
      if (pts.isEmpty() || !series_[ss]->isVisible()) continue;
      const QValueAxis* axis = s == LivePlot::Measured || s == LivePlot::Reference ? angle_ : torque_;
      const double y0 = axis->min(), sy = h / (axis->max() - y0);
      pixels_.resize(pts.size());
      QPointF* out = pixels_.data();
      for (const QPointF& p : pts) *out++ = QPointF((p.x() - t0) * sx, h - (p.y() - y0) * sy);
      painter->setPen(series_[ss]->pen());
      painter->drawPolyline(pixels_.constData(), static_cast<int>(pixels_.size()));
    }
  }
  QList<QPointF>& points(int s) { return points_[static_cast<std::size_t>(s)]; }
  [[nodiscard]] const QList<QPointF>& points(int s) const { return points_[static_cast<std::size_t>(s)]; }

 private:
  void setArea(const QRectF& area) {
    prepareGeometryChange();
    size_ = area.size();
    setPos(area.topLeft());
  }
  QValueAxis* time_;
  QValueAxis* angle_;
  QValueAxis* torque_;
  std::array<QLineSeries*, LivePlot::kSeriesCount> series_;
  std::array<QList<QPointF>, LivePlot::kSeriesCount> points_;
  QList<QPointF> pixels_;  // reused at each paint
  QSizeF size_;
};

LivePlot::LivePlot(QWidget* parent) : QWidget(parent), ring_(kCapacity) {
  auto* layout = new QGridLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  buckets_.reserve(kCapacity + 1);
  const std::array<QPen, kSeriesCount> pens{
      pen(QColor(0x15, 0x65, 0xc0), 1.0),  // q: solid blue
      pen(QColor(0x9e, 0x9e, 0x9e), 1.0),  // q_d: grey (solid: dashed 1000-point lines cost ~20 % of a frame)
      pen(QColor(0xef, 0x6c, 0x00), 1.0),  // u: orange
      pen(QColor(0x2e, 0x7d, 0x32), 1.0),  // tau_h: green
      pen(QColor(0xc6, 0x28, 0x28), 1.0),  // band: red
      pen(QColor(0xc6, 0x28, 0x28), 1.0),
  };
  for (int j = 0; j < kJoints; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    auto* chart = new QChart();
    chart->setAnimationOptions(QChart::NoAnimation);
    chart->setDropShadowEnabled(false);
    chart->legend()->setAlignment(Qt::AlignRight);
    chart->setMargins(QMargins(4, 4, 4, 4));
    auto* t = new QValueAxis(chart);
    auto* a = new QValueAxis(chart);
    auto* tq = new QValueAxis(chart);
    t->setRange(-kWindow_s, 0.0);  // seconds before the newest sample: the axis never moves
    t->setTickCount(6);
    t->setLabelFormat(QStringLiteral("%.0f"));
    a->setLabelFormat(QStringLiteral("%.0f"));
    tq->setLabelFormat(QStringLiteral("%.1f"));
    // Before the first sample: a plain range, not Qt's [0, 1] (at 0 decimals it reads 0, 0, 1, 1, 1).
    a->setRange(0.0, 90.0);
    tq->setRange(-5.0, 5.0);
    chart->addAxis(t, Qt::AlignBottom);
    chart->addAxis(a, Qt::AlignLeft);
    chart->addAxis(tq, Qt::AlignRight);
    for (int s = 0; s < kSeriesCount; ++s) {
      auto* ls = new QLineSeries(chart);
      ls->setPen(pens[static_cast<std::size_t>(s)]);
      chart->addSeries(ls);
      ls->attachAxis(t);
      ls->attachAxis(s == Measured || s == Reference ? a : tq);
      series_[jj][static_cast<std::size_t>(s)] = ls;
    }
    traces_[jj] = new LivePlotTraces(chart, t, a, tq, series_[jj]);
    // One legend entry for the band.
    chart->legend()->markers(series_[jj][BandLow]).front()->setVisible(false);
    auto* view = new QChartView(chart, this);
    view->setObjectName(QStringLiteral("livePlot_%1").arg(jointKey(j)));
    view->setRenderHint(QPainter::Antialiasing, false);  // antialiased 1000-point lines cost ~4x (BENCHMARKS.md)
    view->setMinimumHeight(150);
    charts_[jj] = chart;
    views_[jj] = view;
    time_axes_[jj] = t;
    angle_axes_[jj] = a;
    torque_axes_[jj] = tq;
    layout->addWidget(view, j, 0);
  }
  retranslate();
}

void LivePlot::retranslate() {
  for (int j = 0; j < kJoints; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    charts_[jj]->setTitle(jointLabel(j));
    time_axes_[jj]->setTitleText(tr("time (s, 0 = now)"));
    angle_axes_[jj]->setTitleText(tr("angle (°)"));
    torque_axes_[jj]->setTitleText(tr("torque (N·m)"));
    series_[jj][Measured]->setName(tr("q measured"));
    series_[jj][Reference]->setName(tr("q_d reference"));
    series_[jj][Command]->setName(tr("u command"));
    series_[jj][TauH]->setName(tr("τh estimated"));
    series_[jj][BandHigh]->setName(tr("spasm threshold"));
    series_[jj][BandLow]->setName(tr("spasm threshold"));
  }
}

void LivePlot::setSpasmBand(std::optional<Vec3> threshold_Nm, std::function<Vec3(const Vec3&)> expected_Nm) {
  threshold_Nm_ = threshold_Nm;
  expected_Nm_ = std::move(expected_Nm);
  for (int j = 0; j < kJoints; ++j) {
    series(j, BandHigh)->setVisible(threshold_Nm_.has_value());
    series(j, BandLow)->setVisible(threshold_Nm_.has_value());
    charts_[static_cast<std::size_t>(j)]->legend()->markers(series(j, BandLow)).front()->setVisible(false);
  }
}

void LivePlot::setJointsShown(const std::array<bool, kJoints>& shown) {
  shown_ = shown;
  for (int j = 0; j < kJoints; ++j) views_[static_cast<std::size_t>(j)]->setVisible(shown[static_cast<std::size_t>(j)]);
}

void LivePlot::clear() {
  head_ = size_ = 0;
  last_cycle_.reset();
  appended_ = missed_ = 0;
  dirty_ = false;
  for (LivePlotTraces* traces : traces_) {
    for (int s = 0; s < kSeriesCount; ++s) traces->points(s).clear();
    traces->update();
  }
}

QList<QPointF> LivePlot::points(int joint, Series s) const {
  return traces_[static_cast<std::size_t>(joint)]->points(s);
}

void LivePlot::append(const session::TelemetrySample* samples, std::size_t count, std::uint64_t cycle_stride) {
  for (std::size_t i = 0; i < count; ++i) {
    const session::TelemetrySample& s = samples[i];
    if (last_cycle_ && cycle_stride > 0 && s.cycle > *last_cycle_ + cycle_stride)
      missed_ += (s.cycle - *last_cycle_) / cycle_stride - 1;
    last_cycle_ = s.cycle;
    Point& p = ring_[head_];
    p.t_s = s.t_s;
    Vec3 q, expected = Vec3::Zero();
    for (int j = 0; j < kJoints; ++j) q[j] = s.q_rad[static_cast<std::size_t>(j)];
    if (threshold_Nm_ && expected_Nm_) expected = expected_Nm_(q);
    for (int j = 0; j < kJoints; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      auto& y = p.y[jj];
      y[Measured] = radToDeg(s.q_rad[jj]);
      y[Reference] = radToDeg(s.qd_rad[jj]);
      y[Command] = s.u_Nm[jj];
      y[TauH] = s.tau_h_hat_Nm[jj];
      const double thr = threshold_Nm_ ? (*threshold_Nm_)[j] : 0.0;
      y[BandHigh] = expected[j] + thr;
      y[BandLow] = expected[j] - thr;
    }
    head_ = (head_ + 1) % kCapacity;
    size_ = std::min(size_ + 1, kCapacity);
    ++appended_;
    dirty_ = true;
  }
}

std::size_t LivePlot::pointLimit(int joint) const {
  const double columns = std::floor(charts_[static_cast<std::size_t>(joint)]->plotArea().width());
  return columns >= 2.0 ? static_cast<std::size_t>(columns) : kCapacity;
}

bool LivePlot::refresh() {
  if (!dirty_ || size_ == 0) return false;
  dirty_ = false;
  const std::size_t newest = (head_ + kCapacity - 1) % kCapacity;
  const double t_end = ring_[newest].t_s;
  const double t_begin = t_end - kWindow_s;
  // The oldest sample inside the window.
  std::size_t first = 0;  // offset from the oldest stored sample
  const std::size_t oldest = (head_ + kCapacity - size_) % kCapacity;
  while (first < size_ && ring_[(oldest + first) % kCapacity].t_s < t_begin) ++first;
  const auto at = [&](std::size_t k) -> const Point& { return ring_[(oldest + k) % kCapacity]; };
  const bool band = threshold_Nm_.has_value();
  for (int j = 0; j < kJoints; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    if (!shown_[jj]) continue;
    // Buckets of two pixel columns over the window (see the header): at most pointLimit() points.
    const std::size_t limit = decimate_ ? pointLimit(j) : kCapacity;
    buckets_.clear();
    if (size_ - first <= limit) {
      for (std::size_t k = first; k <= size_; ++k) buckets_.push_back(k);  // one sample each: all of them
    } else {
      const long n_buckets = static_cast<long>(limit / 2);  // two points each at most
      const double bucket_s = kWindow_s / static_cast<double>(n_buckets);
      long last_bucket = -1;
      for (std::size_t k = first; k < size_; ++k) {
        const long b = std::min(n_buckets - 1, static_cast<long>(std::floor((at(k).t_s - t_begin) / bucket_s)));
        if (b != last_bucket) {
          buckets_.push_back(k);
          last_bucket = b;
        }
      }
      buckets_.push_back(size_);
    }
    double a_lo = std::numeric_limits<double>::infinity(), a_hi = -a_lo, t_lo = a_lo, t_hi = -a_lo;
    for (int s = 0; s < kSeriesCount; ++s) {
      if (!band && (s == BandHigh || s == BandLow)) continue;
      const auto ss = static_cast<std::size_t>(s);
      QList<QPointF>& pts = traces_[jj]->points(s);
      pts.resize(static_cast<qsizetype>(2 * (buckets_.size() - 1)));
      QPointF* out = pts.data();
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for (std::size_t b = 0; b + 1 < buckets_.size(); ++b) {
        const std::size_t k0 = buckets_[b], k1 = buckets_[b + 1];
        const Point& p0 = at(k0);
        if (k1 - k0 == 1) {
          const double y = p0.y[jj][ss];
          *out++ = QPointF(p0.t_s - t_end, y);
          lo = std::min(lo, y);
          hi = std::max(hi, y);
          continue;
        }
        std::size_t k_min = k0, k_max = k0;
        for (std::size_t k = k0 + 1; k < k1; ++k) {
          const double y = at(k).y[jj][ss];
          if (y < at(k_min).y[jj][ss]) k_min = k;
          if (y > at(k_max).y[jj][ss]) k_max = k;
        }
        const double y_min = at(k_min).y[jj][ss], y_max = at(k_max).y[jj][ss];
        const bool min_first = k_min <= k_max;
        *out++ = QPointF(p0.t_s - t_end, min_first ? y_min : y_max);
        *out++ = QPointF(at(k1 - 1).t_s - t_end, min_first ? y_max : y_min);
        lo = std::min(lo, y_min);
        hi = std::max(hi, y_max);
      }
      pts.resize(out - pts.data());
      if (s == Measured || s == Reference) {
        a_lo = std::min(a_lo, lo);
        a_hi = std::max(a_hi, hi);
      } else {
        t_lo = std::min(t_lo, lo);
        t_hi = std::max(t_hi, hi);
      }
    }
    setRange(angle_axes_[jj], a_lo, a_hi, 10.0, 5.0);  // at least 10° shown, on 5° steps
    setRange(torque_axes_[jj], t_lo, t_hi, 1.0, 0.5);  // at least 1 N·m shown, on 0.5 N·m steps
    traces_[jj]->update();
  }
  return true;
}

}  // namespace ulel::app
