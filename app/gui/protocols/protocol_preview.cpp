#include "gui/protocols/protocol_preview.hpp"

#include <QChart>
#include <QChartView>
#include <QLabel>
#include <QLineSeries>
#include <QLocale>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "text/error_text.hpp"
#include "text/joint_text.hpp"
#include "ulel/angles.hpp"
#include "ulel/protocols/protocol_error.hpp"
#include "ulel/protocols/trajectory.hpp"

namespace ulel::app {
namespace {

// One colour per joint, and each series is named in the legend (not colour alone).
const std::array<QColor, kJoints> kJointColours{QColor(0x1f, 0x77, 0xb4), QColor(0xd6, 0x27, 0x28),
                                                QColor(0x2c, 0xa0, 0x2c)};
const std::array<Qt::PenStyle, kJoints> kJointPens{Qt::SolidLine, Qt::DashLine, Qt::DotLine};

/// 1, 2 or 5 times a power of ten, at least `raw` (> 0): grid lines at round numbers.
double niceStep(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

QString capitalised(QString s) {
  if (!s.isEmpty()) s[0] = s[0].toUpper();
  return s;
}

}  // namespace

ProtocolPreview::ProtocolPreview(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("previewSummary"));
  summary_->setWordWrap(true);
  summary_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  summary_->setMinimumHeight(4 * summary_->fontMetrics().lineSpacing());
  layout->addWidget(summary_);
  pos_chart_ = makeChart(position_, QStringLiteral("previewPosition"));
  speed_chart_ = makeChart(speed_, QStringLiteral("previewSpeed"));
  layout->addWidget(pos_chart_.view, 1);
  layout->addWidget(speed_chart_.view, 1);
  retranslate();
}

ProtocolPreview::Chart ProtocolPreview::makeChart(std::array<QLineSeries*, kJoints>& series, const QString& name) {
  Chart c;
  c.chart = new QChart();
  c.chart->setMargins(QMargins(4, 4, 4, 4));
  c.chart->legend()->setAlignment(Qt::AlignBottom);
  c.x = new QValueAxis(c.chart);
  c.y = new QValueAxis(c.chart);
  c.chart->addAxis(c.x, Qt::AlignBottom);
  c.chart->addAxis(c.y, Qt::AlignLeft);
  for (int j = 0; j < kJoints; ++j) {
    auto* s = new QLineSeries(c.chart);
    s->setObjectName(name + QLatin1Char('_') + jointKey(j));
    QPen pen(kJointColours[static_cast<size_t>(j)]);
    pen.setWidthF(1.6);
    pen.setStyle(kJointPens[static_cast<size_t>(j)]);
    s->setPen(pen);
    c.chart->addSeries(s);
    s->attachAxis(c.x);
    s->attachAxis(c.y);
    series[static_cast<size_t>(j)] = s;
  }
  c.view = new QChartView(c.chart, this);
  c.view->setObjectName(name);
  c.view->setRenderHint(QPainter::Antialiasing);
  c.view->setMinimumHeight(kChartMinHeight_px);
  c.view->setMinimumWidth(kChartMinWidth_px);
  return c;
}

void ProtocolPreview::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  fitTicks();
}

void ProtocolPreview::fitTicks() {
  // About one time label per 90 px and one value label per 45 px: the labels never overlap or
  // turn into "…" in a narrow column, and a wide one gets a finer grid.
  for (const Chart* c : {&pos_chart_, &speed_chart_}) {
    const QRectF plot = c->chart->plotArea();
    const int w = plot.width() > 0 ? static_cast<int>(plot.width()) : c->view->width();
    const int h = plot.height() > 0 ? static_cast<int>(plot.height()) : c->view->height();
    for (auto [axis, ticks] : {std::pair{c->x, std::clamp(w / 90, 2, 10)}, std::pair{c->y, std::clamp(h / 45, 2, 8)}}) {
      axis->setTickType(QValueAxis::TicksDynamic);
      axis->setTickAnchor(0.0);
      axis->setTickInterval(niceStep((axis->max() - axis->min()) / ticks));
      axis->setLabelFormat(axis->tickInterval() >= 1.0 ? QStringLiteral("%.0f") : QStringLiteral("%.1f"));
    }
  }
}

void ProtocolPreview::clear() {
  setStale(false);
  for (auto* s : position_) s->clear();
  for (auto* s : speed_) s->clear();
  duration_s_ = ramp_in_end_s_ = exercise_end_s_ = 0.0;
}

void ProtocolPreview::setStale(bool stale) {
  stale_ = stale;
  for (auto* s : position_) s->setOpacity(stale ? 0.3 : 1.0);
  for (auto* s : speed_) s->setOpacity(stale ? 0.3 : 1.0);
}

void ProtocolPreview::showPrescription(const protocols::Prescription& p, const model::DeviceConfig& device) {
  refusal_.clear();
  try {
    const protocols::ProtocolTrajectory traj(p, p.rest_pose_rad, device);
    clear();
    setStale(false);
    duration_s_ = traj.duration();
    ramp_in_end_s_ = traj.rampInEnd_s();
    exercise_end_s_ = traj.exerciseEnd_s();
    const int n = std::clamp(static_cast<int>(std::ceil(duration_s_ * kPointsPerSecond)) + 1, kMinPoints, kMaxPoints);
    std::array<QList<QPointF>, kJoints> q, v;
    double lo = 0.0, hi = 0.0, vmax = 0.0;
    bool first = true;
    for (int k = 0; k < n; ++k) {
      const double t = duration_s_ * k / (n - 1);
      const trajectory::ReferenceSample s = traj.sample(t);
      for (int j = 0; j < kJoints; ++j) {
        const double q_deg = radToDeg(s.q_rad[j]), v_degps = radToDeg(s.dq_radps[j]);
        q[static_cast<size_t>(j)].append(QPointF(t, q_deg));
        v[static_cast<size_t>(j)].append(QPointF(t, v_degps));
        lo = first ? q_deg : std::min(lo, q_deg);
        hi = first ? q_deg : std::max(hi, q_deg);
        first = false;
        vmax = std::max(vmax, std::abs(v_degps));
      }
    }
    for (int j = 0; j < kJoints; ++j) {
      position_[static_cast<size_t>(j)]->replace(q[static_cast<size_t>(j)]);
      speed_[static_cast<size_t>(j)]->replace(v[static_cast<size_t>(j)]);
    }
    const double pad = std::max(2.0, 0.05 * (hi - lo));
    for (const Chart* c : {&pos_chart_, &speed_chart_}) c->x->setRange(0.0, std::max(duration_s_, 1.0));
    pos_chart_.y->setRange(lo - pad, hi + pad);
    const double vpad = std::max(1.0, 0.1 * vmax);
    speed_chart_.y->setRange(-vmax - vpad, vmax + vpad);
    fitTicks();
  } catch (const protocols::ProtocolError& e) {
    // Refused: the last accepted curves stay, faded, and the summary says that they are not this version.
    refusal_ = errorText(e);
    setStale(position_[0]->count() > 0);
  }
  updateSummary();
}

void ProtocolPreview::updateSummary() {
  if (!refusal_.isEmpty()) {
    summary_->setText(
        stale_
            ? tr("Refused, no preview of this version (the faded curves are the last accepted one): %1").arg(refusal_)
            : tr("Refused, no preview: %1").arg(refusal_));
    return;
  }
  if (duration_s_ <= 0.0) {
    summary_->setText(tr("No protocol to preview."));
    return;
  }
  const QLocale l;
  summary_->setText(tr("Session %1 min %2 s: ramp-in %3 s, exercise %4 s, ramp-out %5 s (from the rest pose).")
                        .arg(static_cast<int>(duration_s_) / 60)
                        .arg(static_cast<int>(duration_s_) % 60)
                        .arg(l.toString(ramp_in_end_s_, 'f', 1))
                        .arg(l.toString(exercise_end_s_ - ramp_in_end_s_, 'f', 1))
                        .arg(l.toString(duration_s_ - exercise_end_s_, 'f', 1)));
}

void ProtocolPreview::retranslate() {
  pos_chart_.chart->setTitle(tr("Reference position q_d (°)"));
  speed_chart_.chart->setTitle(tr("Reference speed (°/s)"));
  for (const Chart* c : {&pos_chart_, &speed_chart_}) c->x->setTitleText(tr("time (s)"));
  pos_chart_.y->setTitleText(tr("°"));
  speed_chart_.y->setTitleText(tr("°/s"));
  for (int j = 0; j < kJoints; ++j) {
    position_[static_cast<size_t>(j)]->setName(capitalised(jointLabel(j)));
    speed_[static_cast<size_t>(j)]->setName(capitalised(jointLabel(j)));
  }
  updateSummary();
}

}  // namespace ulel::app
