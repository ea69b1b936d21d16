// The review page's trends and sessions table against the database: each chart's points are
// the stored per-session numbers at the sessions' dates, a null stays a gap (no point, the
// line broken), and the table shows the same numbers in the locale's format.
#include <QChart>
#include <QChartView>
#include <QDateTimeAxis>
#include <QLineSeries>
#include <QScatterSeries>
#include <cmath>

#include "gui/review/trends_view.hpp"
#include "gui/station.hpp"
#include "report/report_text.hpp"
#include "review_fixture.hpp"
#include "text/joint_text.hpp"

namespace ulel::app::testing {
namespace {

using report::kTrendMetrics;
using report::TrendMetric;

/// The value the database holds, read without the app's helpers.
std::optional<double> storedValue(const database::JointResult& r, TrendMetric m) {
  switch (m) {
    case TrendMetric::Rte:
      return r.rte_percent;
    case TrendMetric::Mcv:
      return r.mcv_Nm;
    case TrendMetric::TauHRms:
      return r.tau_h_rms_Nm;
    case TrendMetric::TauHPeak:
      return r.tau_h_peak_Nm;
    case TrendMetric::Stiffness:
      return r.stiffness_Nm_per_rad;
    case TrendMetric::Viscosity:
      return r.viscosity_Nms_per_rad;
  }
  return std::nullopt;
}

QScatterSeries* pointsOf(QChart* chart, TrendMetric m, int joint) {
  const QString name = QStringLiteral("trend-%1-%2").arg(report::metricKey(m), jointKey(joint));
  for (auto* s : chart->series())
    if (s->objectName() == name) return qobject_cast<QScatterSeries*>(s);
  return nullptr;
}

int lineSegments(QChart* chart, TrendMetric m, int joint) {
  const QString name = QStringLiteral("trend-line-%1-%2").arg(report::metricKey(m), jointKey(joint));
  int n = 0;
  for (auto* s : chart->series()) n += s->objectName() == name ? 1 : 0;
  return n;
}

class ReviewTrendsTest : public ReviewTest {};

TEST_F(ReviewTrendsTest, EveryChartPointIsTheStoredNumberAtTheSessionsDate) {
  seedPatient();
  runSessions(3);
  ReviewPage* page = openReview();
  ASSERT_NE(page, nullptr);
  const auto sessions = stored();
  ASSERT_EQ(sessions.size(), 3u);
  int points_checked = 0;
  for (const TrendMetric m : kTrendMetrics) {
    QChart* chart = page->trends()->chartView(m)->chart();
    ASSERT_NE(chart, nullptr);
    for (int j = 0; j < kJoints; ++j) {
      QScatterSeries* points = pointsOf(chart, m, j);
      ASSERT_NE(points, nullptr) << report::metricKey(m).toStdString() << " " << j;
      EXPECT_EQ(points->name(), jointLabel(j));
      std::vector<QPointF> expected;
      for (const auto& s : sessions) {
        const auto v = storedValue(s.joints[static_cast<std::size_t>(j)], m);
        const QDateTime at = QDateTime::fromString(QString::fromStdString(s.started_at), Qt::ISODate);
        ASSERT_TRUE(at.isValid()) << s.started_at;
        if (v) expected.emplace_back(static_cast<double>(at.toMSecsSinceEpoch()), *v);
      }
      const auto got = points->points();
      ASSERT_EQ(got.size(), static_cast<qsizetype>(expected.size())) << report::metricKey(m).toStdString() << j;
      for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(got[static_cast<qsizetype>(i)].x(), expected[i].x());
        EXPECT_EQ(got[static_cast<qsizetype>(i)].y(), expected[i].y());
        ++points_checked;
      }
    }
    // Every session's date lies inside the time axis.
    const auto axes = chart->axes(Qt::Horizontal);
    ASSERT_EQ(axes.size(), 1);
    auto* x = qobject_cast<QDateTimeAxis*>(axes.first());
    ASSERT_NE(x, nullptr);
    for (const auto& s : sessions) {
      const QDateTime at = QDateTime::fromString(QString::fromStdString(s.started_at), Qt::ISODate);
      EXPECT_LE(x->min(), at);
      EXPECT_GE(x->max(), at);
    }
  }
  // The simulated sessions have RTE, MCV and τh on the moving elbow at least: the test saw points.
  EXPECT_GE(points_checked, 3 * 4);
  // The elbow's RTE differs between the sessions (the arms differ): not one value repeated.
  EXPECT_NE(sessions[0].joints[1].rte_percent, sessions[2].joints[1].rte_percent);
}

TEST_F(ReviewTrendsTest, ANullValueIsAGapNotAZero) {
  seedPatient();
  runSessions(3);
  // The middle session's elbow RTE was not computed.
  station_->database().execute("UPDATE session_joint_results SET rte_percent = NULL WHERE joint = 1 AND session_id = " +
                               std::to_string(session_ids_[1]));
  ReviewPage* page = openReview();
  ASSERT_NE(page, nullptr);
  QChart* chart = page->trends()->chartView(TrendMetric::Rte)->chart();
  QScatterSeries* elbow = pointsOf(chart, TrendMetric::Rte, 1);
  ASSERT_NE(elbow, nullptr);
  ASSERT_EQ(elbow->count(), 2);  // sessions 1 and 3 only
  for (const QPointF& p : elbow->points()) EXPECT_GT(p.y(), 0.0);
  EXPECT_EQ(lineSegments(chart, TrendMetric::Rte, 1), 2);  // the line is broken at the gap
  // The table shows the gap as "—", and its raw value is null.
  auto* model = page->sessionsModel();
  const int column = SessionsTableModel::metricColumn(TrendMetric::Rte, 1);
  EXPECT_EQ(model->data(model->index(1, column)).toString(), QStringLiteral("—"));
  EXPECT_FALSE(model->data(model->index(1, column), Qt::UserRole).isValid());
  EXPECT_TRUE(model->data(model->index(0, column), Qt::UserRole).isValid());
}

TEST_F(ReviewTrendsTest, TheSessionsTableShowsTheStoredNumbersInTheLocalesFormat) {
  seedPatient();
  runSessions(2);
  ReviewPage* page = openReview();
  ASSERT_NE(page, nullptr);
  auto* model = page->sessionsModel();
  const auto sessions = stored();
  ASSERT_EQ(model->rowCount(), 2);
  for (int row = 0; row < 2; ++row) {
    const auto& s = sessions[static_cast<std::size_t>(row)];
    EXPECT_EQ(model->data(model->index(row, SessionsTableModel::Date), Qt::UserRole).toLongLong(), s.id);
    EXPECT_EQ(model->data(model->index(row, SessionsTableModel::Protocol)).toString(), QStringLiteral("Short elbow"));
    for (int j = 0; j < kJoints; ++j) {
      const auto v = s.joints[static_cast<std::size_t>(j)].rte_percent;
      const QModelIndex cell = model->index(row, SessionsTableModel::metricColumn(TrendMetric::Rte, j));
      if (!v) continue;
      EXPECT_EQ(model->data(cell, Qt::UserRole).toDouble(), *v);
      EXPECT_EQ(model->data(cell).toString(), QLocale().toString(*v, 'f', 3));
    }
  }
  // French: a decimal comma, live.
  StationSettings fr = station_->settings();
  fr.language = QStringLiteral("fr");
  station_->setSettings(fr);
  station_->applyLanguage();
  const auto v = sessions[0].joints[1].rte_percent;
  ASSERT_TRUE(v.has_value());
  const QString text = model->data(model->index(0, SessionsTableModel::metricColumn(TrendMetric::Rte, 1))).toString();
  EXPECT_TRUE(text.contains(QLatin1Char(','))) << text.toStdString();
  EXPECT_EQ(text, QLocale(QLocale::French, QLocale::France).toString(*v, 'f', 3));
  fr.language = QStringLiteral("en");
  station_->setSettings(fr);
  station_->applyLanguage();
}

}  // namespace
}  // namespace ulel::app::testing
