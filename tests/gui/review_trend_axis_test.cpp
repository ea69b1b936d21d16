// The value axis of the trend charts (report/trend_chart.hpp, on the review page and in the PDF):
// ticks on nice numbers with the decimals their step needs, and for a nearly flat series (the
// passive stiffness 0.9304 → 0.9312 N·m/rad) labels that are distinct and do not overlap, where the
// chart used to print "0.931" over "0.93".
#include <gtest/gtest.h>

#include <QChart>
#include <QChartView>
#include <QCoreApplication>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QLocale>
#include <QValueAxis>
#include <cmath>

#include "report/trend_chart.hpp"

namespace ulel::app::testing {
namespace {

database::ProgressReport flatStiffness() {
  database::ProgressReport r;
  r.patient.data.identifier = "P-1";
  const std::array<double, 5> k{0.9304, 0.9309, 0.9311, 0.9307, 0.9312};
  for (std::size_t i = 0; i < k.size(); ++i) {
    database::ProgressSessionRow s;
    s.session_id = static_cast<std::int64_t>(i + 1);
    s.date = QStringLiteral("2026-03-%1T09:30:00.000Z").arg(i * 3 + 1, 2, 10, QLatin1Char('0')).toStdString();
    s.status = session::SessionStatus::Completed;
    s.joints[1].stiffness_Nm_per_rad = k[i];
    r.sessions.push_back(s);
  }
  return r;
}

/// The y axis's labels as painted: the chart's text items left of the plot area.
std::vector<QGraphicsTextItem*> yLabels(QChart* chart) {
  std::vector<QGraphicsTextItem*> out;
  const QRectF plot = chart->plotArea();
  for (QGraphicsItem* item : chart->scene()->items()) {
    auto* text = dynamic_cast<QGraphicsTextItem*>(item);
    if (text == nullptr || !text->isVisible() || text->toPlainText().isEmpty()) continue;
    const QRectF r = text->sceneBoundingRect();
    if (r.right() > plot.left() + 1.0 || r.bottom() < plot.top() - 20 || r.top() > plot.bottom() + 20) continue;
    bool number = false;
    (void)chart->locale().toDouble(text->toPlainText(), &number);
    if (number) out.push_back(text);
  }
  return out;
}

void expectReadableLabels(bool print, const QLocale& locale, QSize size) {
  const database::ProgressReport report = flatStiffness();
  QChartView view(report::buildTrendChart(report, report::TrendMetric::Stiffness, locale, print));
  view.resize(size);
  view.show();
  QCoreApplication::processEvents();
  QChart* chart = view.chart();
  const auto labels = yLabels(chart);
  ASSERT_GE(labels.size(), 3U) << "too few ticks to read the scale";
  EXPECT_LE(labels.size(), 6U);
  QStringList texts;
  for (auto* l : labels) texts << l->toPlainText();
  texts.removeDuplicates();
  EXPECT_EQ(static_cast<std::size_t>(texts.size()), labels.size()) << texts.join(u' ').toStdString();
  for (std::size_t i = 0; i < labels.size(); ++i)
    for (std::size_t j = i + 1; j < labels.size(); ++j)
      EXPECT_FALSE(labels[i]->sceneBoundingRect().intersects(labels[j]->sceneBoundingRect()))
          << labels[i]->toPlainText().toStdString() << " overlaps " << labels[j]->toPlainText().toStdString();
  // Sensible decimals: at most two for a scale in tenths and hundredths.
  for (const QString& t : texts) {
    const qsizetype sep = t.indexOf(locale.decimalPoint());
    EXPECT_LE(sep < 0 ? 0 : t.size() - sep - 1, 2) << t.toStdString();
  }
  // The unit is on the axis.
  auto* y = qobject_cast<QValueAxis*>(chart->axes(Qt::Vertical).value(0));
  ASSERT_NE(y, nullptr);
  EXPECT_TRUE(y->titleText().contains(QStringLiteral("N·m/rad"))) << y->titleText().toStdString();
  // Every value is inside the range.
  EXPECT_LE(y->min(), 0.9304);
  EXPECT_GE(y->max(), 0.9312);
}

TEST(ReviewTrendAxis, ANearlyFlatSeriesHasDistinctLabelsThatDoNotOverlap) {
  expectReadableLabels(false, QLocale(QLocale::English, QLocale::UnitedStates), {360, 260});
  expectReadableLabels(false, QLocale(QLocale::French, QLocale::France), {360, 260});
  expectReadableLabels(true, QLocale(QLocale::English, QLocale::UnitedStates), {300, 190});  // as in the PDF
}

TEST(ReviewTrendAxis, NiceAxisUsesNiceStepsAndTheDecimalsTheyNeed) {
  // Independent reference: the hand-worked axes.
  auto a = report::niceAxis(0.9304, 0.9312, true);  // flat: at least 20 % of the value wide
  EXPECT_GE(a.upper - a.lower, 0.2 * 0.9312 - 1e-12);
  EXPECT_LE(a.lower, 0.9304);
  EXPECT_GE(a.upper, 0.9312);
  EXPECT_LE(a.ticks, 6);
  EXPECT_GE(a.ticks, 3);
  EXPECT_EQ(a.decimals, 2);  // step 0.05: "0.85", "0.90", ...
  EXPECT_NEAR(a.step, 0.05, 1e-12);

  a = report::niceAxis(0.10, 0.36, true);  // RTE %: 0.08 margin -> [0.0792, 0.3808], step 0.1
  EXPECT_NEAR(a.step, 0.1, 1e-12);
  EXPECT_NEAR(a.lower, 0.0, 1e-12);
  EXPECT_NEAR(a.upper, 0.4, 1e-12);
  EXPECT_EQ(a.ticks, 5);
  EXPECT_EQ(a.decimals, 1);

  a = report::niceAxis(11.0, 16.2, true);  // MCV N·m: [10.58, 16.62]: step 2 from 10 to 18
  EXPECT_NEAR(a.step, 2.0, 1e-12);
  EXPECT_NEAR(a.lower, 10.0, 1e-12);
  EXPECT_NEAR(a.upper, 18.0, 1e-12);
  EXPECT_EQ(a.decimals, 0);

  a = report::niceAxis(0.0, 0.0, true, 6, 0.2, 0.005);  // all zero: a small range from 0
  EXPECT_NEAR(a.lower, 0.0, 1e-12);
  EXPECT_GT(a.upper, 0.0);
  EXPECT_GE(a.ticks, 2);

  a = report::niceAxis(-1.2, 0.7, false);  // may be negative: [-1.352, 0.852], step 0.5
  EXPECT_NEAR(a.step, 0.5, 1e-12);
  EXPECT_NEAR(a.lower, -1.5, 1e-12);
  EXPECT_NEAR(a.upper, 1.0, 1e-12);
  EXPECT_EQ(a.decimals, 1);
  for (int ticks = 3; ticks <= 8; ++ticks) {
    const auto b = report::niceAxis(3.3, 47.9, true, ticks);
    EXPECT_LE(b.ticks, ticks);
    EXPECT_NEAR(std::remainder(b.lower, b.step), 0.0, 1e-9);
    EXPECT_NEAR((b.upper - b.lower) / b.step + 1, b.ticks, 1e-9);
  }
}

}  // namespace
}  // namespace ulel::app::testing
