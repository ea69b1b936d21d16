#include "gui/review/session_detail_view.hpp"

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPushButton>
#include <QSplitter>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "report/report_text.hpp"
#include "report/trend_chart.hpp"
#include "text/event_text.hpp"
#include "text/joint_text.hpp"
#include "ulel/angles.hpp"

namespace ulel::app {
namespace {

constexpr std::array<QRgb, kJoints> kJointColours{0xff0072b2, 0xffd55e00, 0xff009e73};

double sampleValue(const RecordedSample& s, SessionDetailView::Plot plot, int series) {
  const auto j = static_cast<std::size_t>(series % kJoints);
  switch (plot) {
    case SessionDetailView::Angle:
      return (series < kJoints ? s.q_rad[j] : s.qd_rad[j]) * kDegPerRad;
    case SessionDetailView::Command:
      return s.u_Nm[j];
    case SessionDetailView::Torque:
      return s.tau_h_hat_Nm[j];
  }
  return 0.0;
}

int seriesCount(SessionDetailView::Plot p) { return p == SessionDetailView::Angle ? 2 * kJoints : kJoints; }

}  // namespace

SessionDetailView::SessionDetailView(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout();
  heading_ = new QLabel(this);
  heading_->setObjectName(QStringLiteral("reviewDetailHeading"));
  heading_->setWordWrap(true);
  QFont f = heading_->font();
  f.setBold(true);
  heading_->setFont(f);
  reset_zoom_ = new QPushButton(this);
  reset_zoom_->setObjectName(QStringLiteral("reviewDetailResetZoom"));
  reset_zoom_->setIcon(style()->standardIcon(QStyle::SP_BrowserReload));
  export_series_ = new QPushButton(this);
  export_series_->setObjectName(QStringLiteral("reviewExportSeriesCsvButton"));
  export_series_->setIcon(style()->standardIcon(QStyle::SP_DialogSaveButton));
  top->addWidget(heading_, 1);
  top->addWidget(reset_zoom_);
  top->addWidget(export_series_);
  layout->addLayout(top);
  zoom_hint_ = new QLabel(this);
  zoom_hint_->setObjectName(QStringLiteral("reviewDetailZoomHint"));
  layout->addWidget(zoom_hint_);

  auto* splitter = new QSplitter(Qt::Horizontal, this);
  auto* charts = new QWidget(splitter);
  auto* charts_layout = new QVBoxLayout(charts);
  charts_layout->setContentsMargins(0, 0, 0, 0);
  const std::array<const char*, 3> names{"reviewDetailAngle", "reviewDetailCommand", "reviewDetailTorque"};
  for (std::size_t i = 0; i < views_.size(); ++i) {
    auto* view = new QChartView(charts);
    view->setObjectName(QString::fromLatin1(names[i]));
    view->setRenderHint(QPainter::Antialiasing);
    view->setRubberBand(QChartView::RectangleRubberBand);
    // Small enough for the three to fit under the shell of a 1280×800 window (they grow with it).
    view->setMinimumHeight(140);
    views_[i] = view;
    charts_layout->addWidget(view, 1);
  }
  auto* side = new QWidget(splitter);
  auto* side_layout = new QVBoxLayout(side);
  side_layout->setContentsMargins(0, 0, 0, 0);
  events_title_ = new QLabel(side);
  events_ = new QTableWidget(0, 3, side);
  events_->setObjectName(QStringLiteral("reviewDetailEvents"));
  events_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  events_->setSelectionBehavior(QAbstractItemView::SelectRows);
  events_->verticalHeader()->setVisible(false);
  events_->horizontalHeader()->setStretchLastSection(true);
  events_->setWordWrap(true);
  timing_title_ = new QLabel(side);
  timing_ = new QLabel(side);
  timing_->setObjectName(QStringLiteral("reviewDetailTiming"));
  timing_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  timing_->setWordWrap(true);
  side_layout->addWidget(events_title_);
  side_layout->addWidget(events_, 1);
  side_layout->addWidget(timing_title_);
  side_layout->addWidget(timing_);
  splitter->addWidget(charts);
  splitter->addWidget(side);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 2);
  splitter->setSizes({700, 350});  // the charts get the room
  layout->addWidget(splitter, 1);

  connect(reset_zoom_, &QPushButton::clicked, this, [this] { resetZoom(); });
  connect(export_series_, &QPushButton::clicked, this, [this] { Q_EMIT exportSeriesRequested(); });
  retranslate();
  clear();
}

void SessionDetailView::clear() {
  detail_.reset();
  for (std::size_t i = 0; i < views_.size(); ++i) {
    QChart* old = views_[i]->chart();
    views_[i]->setChart(new QChart());
    delete old;
    time_axes_[i] = nullptr;
  }
  events_->setRowCount(0);
  reset_zoom_->setEnabled(false);
  export_series_->setEnabled(false);
  retranslate();
}

void SessionDetailView::setDetail(SessionDetail detail) {
  detail_ = std::move(detail);
  buildCharts();
  showEvents();
  reset_zoom_->setEnabled(true);
  export_series_->setEnabled(!detail_->samples.empty());
  retranslate();
}

void SessionDetailView::buildCharts() {
  const auto& samples = detail_->samples;
  const double t0 = samples.empty() ? 0.0 : samples.front().t_s;
  const double t1 = samples.empty() ? 1.0 : std::max(samples.back().t_s, t0 + 1e-3);
  for (std::size_t i = 0; i < views_.size(); ++i) {
    const auto plot = static_cast<Plot>(i);
    auto* chart = new QChart();
    chart->setAnimationOptions(QChart::NoAnimation);
    chart->setLocalizeNumbers(true);
    chart->legend()->setAlignment(Qt::AlignRight);
    chart->setMargins(QMargins(2, 2, 2, 2));
    auto* x = new QValueAxis();
    auto* y = new QValueAxis();
    x->setLabelFormat(QStringLiteral("%.1f"));
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    double y_min = std::numeric_limits<double>::infinity(), y_max = -y_min;
    for (int k = 0; k < seriesCount(plot); ++k) {
      auto* line = new QLineSeries();
      line->setObjectName(QStringLiteral("%1-%2").arg(views_[i]->objectName()).arg(k));
      QPen pen(QColor::fromRgba(kJointColours[static_cast<std::size_t>(k % kJoints)]));
      pen.setWidthF(1.5);
      if (plot == Angle && k >= kJoints) pen.setStyle(Qt::DashLine);  // the reference: dashed, not only lighter
      line->setPen(pen);
      chart->addSeries(line);
      line->attachAxis(x);
      line->attachAxis(y);
      for (const auto& s : samples) {
        const double v = sampleValue(s, plot, k);
        y_min = std::min(y_min, v);
        y_max = std::max(y_max, v);
      }
    }
    if (!(y_min <= y_max)) y_min = -1.0, y_max = 1.0;
    // Nice ticks with the decimals their step needs (labels of a fixed, readable width); at most
    // five: the charts may be 140 px high.
    const report::NiceAxis nice = report::niceAxis(y_min, y_max, false, 5, 0.0, 0.1);
    y->setRange(nice.lower, nice.upper);
    y->setTickCount(nice.ticks);
    y->setLabelFormat(QStringLiteral("%.%1f").arg(nice.decimals));
    x->setRange(t0, t1);
    QChart* old = views_[i]->chart();
    views_[i]->setChart(chart);
    delete old;
    time_axes_[i] = x;
    connect(x, &QValueAxis::rangeChanged, this, [this, i](double lo, double hi) {
      if (syncing_) return;
      syncing_ = true;
      for (std::size_t k = 0; k < time_axes_.size(); ++k)
        if (k != i && time_axes_[k] != nullptr) time_axes_[k]->setRange(lo, hi);
      syncing_ = false;
      refill(lo, hi);
    });
  }
  refill(t0, t1);
}

void SessionDetailView::refill(double t_min_s, double t_max_s) {
  if (!detail_) return;
  const auto& samples = detail_->samples;
  const auto first = std::lower_bound(samples.begin(), samples.end(), t_min_s,
                                      [](const RecordedSample& s, double t) { return s.t_s < t; });
  const auto last =
      std::upper_bound(first, samples.end(), t_max_s, [](double t, const RecordedSample& s) { return t < s.t_s; });
  // One sample either side, so the curves reach the window's edges.
  const auto begin = first == samples.begin() ? first : first - 1;
  const auto end = last == samples.end() ? last : last + 1;
  const auto n = static_cast<std::size_t>(end - begin);
  const std::size_t stride = std::max<std::size_t>(1, (n + kMaxPointsShown - 1) / kMaxPointsShown);
  for (std::size_t i = 0; i < views_.size(); ++i) {
    const auto plot = static_cast<Plot>(i);
    const auto series = views_[i]->chart()->series();
    for (int k = 0; k < seriesCount(plot) && k < series.size(); ++k) {
      QList<QPointF> points;
      points.reserve(static_cast<qsizetype>(n / stride + 1));
      for (auto it = begin; it < end;
           it += static_cast<std::ptrdiff_t>(std::min(stride, static_cast<std::size_t>(end - it))))
        points.append(QPointF(it->t_s, sampleValue(*it, plot, k)));
      static_cast<QLineSeries*>(series[k])->replace(points);
    }
  }
}

void SessionDetailView::resetZoom() {
  if (!detail_) return;
  for (auto* view : views_) view->chart()->zoomReset();
}

void SessionDetailView::showEvents() {
  const auto& events = detail_->events;
  events_->setRowCount(static_cast<int>(events.size()));
  for (int r = 0; r < static_cast<int>(events.size()); ++r) {
    const auto& e = events[static_cast<std::size_t>(r)];
    auto* t = new QTableWidgetItem(QLocale().toString(e.t_s, 'f', 3));
    t->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    QString kind;
    QIcon icon;
    switch (e.kind) {
      case session::EventKind::SafetyTrip:
        kind = tr("Safety trip");
        icon = style()->standardIcon(QStyle::SP_MessageBoxCritical);
        break;
      case session::EventKind::Alarm:
        kind = tr("Alarm");
        icon = style()->standardIcon(QStyle::SP_MessageBoxWarning);
        break;
      case session::EventKind::Command:
        kind = tr("Command");
        break;
      case session::EventKind::Transition:
        kind = tr("Phase");
        break;
      case session::EventKind::Info:
        kind = tr("Information");
        break;
    }
    events_->setItem(r, 0, t);
    events_->setItem(r, 1, new QTableWidgetItem(icon, kind));
    events_->setItem(r, 2, new QTableWidgetItem(eventText(e)));
  }
  events_->resizeColumnToContents(0);
  events_->resizeColumnToContents(1);
  events_->resizeRowsToContents();
}

void SessionDetailView::showTiming() {
  if (!detail_) {
    timing_->clear();
    return;
  }
  if (!detail_->timing) {
    timing_->setText(tr("No timing statistics were stored for this session."));
    return;
  }
  const auto& t = *detail_->timing;
  const QLocale l;
  auto us = [&](double v) { return l.toString(v, 'f', 1); };
  auto yes = [&](bool b) { return b ? tr("yes") : tr("no"); };
  timing_->setText(
      tr("Cycle latency p50 / p99 / p99.9 / max: %1 / %2 / %3 / %4 µs")
          .arg(us(t.latency_p50_us), us(t.latency_p99_us), us(t.latency_p999_us), us(t.latency_max_us)) +
      QLatin1Char('\n') +
      tr("Compute time p50 / p99 / max: %1 / %2 / %3 µs")
          .arg(us(t.compute_p50_us), us(t.compute_p99_us), us(t.compute_max_us)) +
      QLatin1Char('\n') +
      tr("Cycles: %1; overruns: %2").arg(l.toString(qulonglong(t.cycles)), l.toString(qulonglong(t.overruns))) +
      QLatin1Char('\n') +
      tr("Dropped telemetry samples: %1; dropped events: %2")
          .arg(l.toString(qulonglong(t.dropped_samples)), l.toString(qulonglong(t.dropped_events))) +
      QLatin1Char('\n') +
      tr("Real-time scheduling: %1; memory locked: %2").arg(yes(t.realtime_scheduling), yes(t.memory_locked)));
}

void SessionDetailView::retranslate() {
  reset_zoom_->setText(tr("Reset zoom"));
  export_series_->setText(tr("Export series CSV…"));
  zoom_hint_->setText(tr("Drag a rectangle on a chart to zoom in; the time axis of the three charts follows."));
  events_title_->setText(tr("Events"));
  timing_title_->setText(tr("Timing"));
  events_->setHorizontalHeaderLabels({tr("t (s)"), tr("Kind"), tr("Event")});
  const std::array<QString, 3> titles{tr("Joint angle q (solid) and reference q_d (dashed), degrees"),
                                      tr("Torque command u (N·m)"), tr("Estimated interaction torque τh (N·m)")};
  for (std::size_t i = 0; i < views_.size(); ++i) {
    QChart* chart = views_[i]->chart();
    chart->setTitle(titles[i]);
    const auto axes = chart->axes(Qt::Horizontal);
    if (!axes.isEmpty()) axes.first()->setTitleText(tr("session time (s)"));
    const auto series = chart->series();
    for (int k = 0; k < series.size(); ++k)
      series[k]->setName(i == Angle && k >= kJoints ? tr("%1 reference").arg(jointLabel(k % kJoints))
                                                    : jointLabel(k % kJoints));
  }
  if (!detail_) {
    heading_->setText(tr("No session chosen: double-click a session in the sessions table."));
    timing_->clear();
    return;
  }
  const auto& r = detail_->record;
  heading_->setText(tr("Session %1 — %2 — %3 — %4, %5 — %6 stored samples")
                        .arg(r.id)
                        .arg(report::formatDateTime(report::parseStoredTime(r.started_at)),
                             QString::fromStdString(r.protocol_name), report::statusText(r.status),
                             report::formatDuration(r.duration_s),
                             QLocale().toString(qlonglong(detail_->samples.size()))));
  showEvents();
  showTiming();
}

}  // namespace ulel::app
