#pragma once
// The review page's trends: one chart per metric (RTE, MCV, τh RMS and peak, passive
// stiffness and viscosity), each with the three joints over the session dates
// (report/trend_chart.hpp, the charts the PDF report paints). Object names
// "reviewTrend-<metric key>".
#include <QWidget>
#include <array>

#include "report/report_service.hpp"
#include "report/report_text.hpp"

QT_BEGIN_NAMESPACE
class QChartView;
QT_END_NAMESPACE

namespace ulel::app {

class TrendsView : public QWidget {
  Q_OBJECT
 public:
  explicit TrendsView(QWidget* parent = nullptr);

  /// Replaces every chart with the trends of `report` (GUI thread).
  void setReport(const ProgressReport& report);
  [[nodiscard]] QChartView* chartView(report::TrendMetric m) const { return views_[static_cast<std::size_t>(m)]; }

 private:
  std::array<QChartView*, report::kTrendMetrics.size()> views_{};
};

}  // namespace ulel::app
