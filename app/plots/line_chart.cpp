#include "plots/line_chart.hpp"

#include <QChart>
#include <QChartView>
#include <QLineSeries>
#include <QPixmap>
#include <QValueAxis>
#include <algorithm>
#include <limits>
#include <stdexcept>

namespace ulel::app {

QVector<QPointF> decimate(const QVector<QPointF>& points, int max_points) {
  if (points.size() <= max_points || max_points < 2) return points;
  QVector<QPointF> out;
  out.reserve(max_points);
  const double stride = static_cast<double>(points.size() - 1) / (max_points - 1);
  for (int i = 0; i < max_points; ++i) out.append(points[static_cast<qsizetype>(i * stride)]);
  return out;
}

void saveLineChart(const LineChartSpec& spec, const QString& png_path) {
  auto* chart = new QChart();  // owned by the view
  chart->setTitle(spec.title);
  chart->setAnimationOptions(QChart::NoAnimation);
  auto* x_axis = new QValueAxis();
  auto* y_axis = new QValueAxis();
  x_axis->setTitleText(spec.x_label);
  y_axis->setTitleText(spec.y_label);
  chart->addAxis(x_axis, Qt::AlignBottom);
  chart->addAxis(y_axis, Qt::AlignLeft);
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min, y_min = x_min, y_max = -x_min;
  for (const auto& s : spec.series) {
    auto* line = new QLineSeries();
    line->setName(s.name);
    const QVector<QPointF> pts = decimate(s.points);
    line->replace(pts);
    for (const auto& p : pts) {
      x_min = std::min(x_min, p.x());
      x_max = std::max(x_max, p.x());
      y_min = std::min(y_min, p.y());
      y_max = std::max(y_max, p.y());
    }
    chart->addSeries(line);
    line->attachAxis(x_axis);
    line->attachAxis(y_axis);
  }
  if (x_min < x_max) x_axis->setRange(x_min, x_max);
  if (y_min <= y_max) {
    const double pad = std::max(1e-9, 0.05 * (y_max - y_min));
    y_axis->setRange(y_min - pad, y_max + pad);
  }
  QChartView view(chart);
  view.setRenderHint(QPainter::Antialiasing);
  view.resize(spec.width_px, spec.height_px);
  const QPixmap pixmap = view.grab();
  if (!pixmap.save(png_path, "PNG")) throw std::runtime_error("cannot write plot '" + png_path.toStdString() + "'");
}

}  // namespace ulel::app
