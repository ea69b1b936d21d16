#pragma once
// Renders line charts to PNG with Qt Charts, offscreen (needs a QApplication;
// `ulel` creates one with the offscreen platform when a command draws plots).
#include <QPointF>
#include <QString>
#include <QVector>

namespace ulel::app {

struct LineSeries {
  QString name;
  QVector<QPointF> points;  ///< (x, y) in the axis units
};

struct LineChartSpec {
  QString title;
  QString x_label;
  QString y_label;
  QVector<LineSeries> series;
  int width_px = 1000;
  int height_px = 420;
};

/// Writes the chart as a PNG. Throws std::runtime_error if the file cannot be written.
void saveLineChart(const LineChartSpec& spec, const QString& png_path);

/// Keeps at most max_points points, evenly strided (plots need no 60 000 points per curve).
[[nodiscard]] QVector<QPointF> decimate(const QVector<QPointF>& points, int max_points = 2000);

}  // namespace ulel::app
