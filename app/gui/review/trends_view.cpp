#include "gui/review/trends_view.hpp"

#include <QChart>
#include <QChartView>
#include <QGridLayout>

#include "report/trend_chart.hpp"

namespace ulel::app {

TrendsView::TrendsView(QWidget* parent) : QWidget(parent) {
  auto* grid = new QGridLayout(this);
  grid->setContentsMargins(0, 0, 0, 0);
  for (std::size_t i = 0; i < report::kTrendMetrics.size(); ++i) {
    auto* view = new QChartView(this);
    view->setObjectName(QStringLiteral("reviewTrend-%1").arg(report::metricKey(report::kTrendMetrics[i])));
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumSize(360, 260);
    views_[i] = view;
    grid->addWidget(view, static_cast<int>(i / 2), static_cast<int>(i % 2));
  }
}

void TrendsView::setReport(const ProgressReport& report) {
  for (std::size_t i = 0; i < report::kTrendMetrics.size(); ++i) {
    QChart* old = views_[i]->chart();
    views_[i]->setChart(report::buildTrendChart(report, report::kTrendMetrics[i]));
    delete old;  // setChart() does not delete the previous chart
  }
}

}  // namespace ulel::app
