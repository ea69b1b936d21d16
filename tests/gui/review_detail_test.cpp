// The review's session detail: the recorded series as stored (sample_reader), zoom by rubber
// band with the three time axes following and a reset, the events in the reader's language,
// the timing statistics, and the series CSV (one row per stored sample).
#include <QChart>
#include <QChartView>
#include <QFile>
#include <QLabel>
#include <QLineSeries>
#include <QTableWidget>
#include <QValueAxis>
#include <numbers>

#include "gui/review/session_detail_view.hpp"
#include "review_fixture.hpp"
#include "text/event_text.hpp"
#include "ulel/database/sample_reader.hpp"

namespace ulel::app::testing {
namespace {

class ReviewDetailTest : public ReviewTest {
 protected:
  /// Double-clicks the session's row in the sessions table; waits for the detail.
  SessionDetailView* openDetail(ReviewPage* page, int row) {
    bool shown = false;
    const auto c = QObject::connect(page, &ReviewPage::sessionDetailShown, page, [&shown] { shown = true; });
    auto* tabs = find<QTabWidget>(QStringLiteral("reviewTabs"));
    tabs->setCurrentIndex(1);
    auto* table = find<QTableView>(QStringLiteral("reviewSessionsTable"));
    const QRect cell = table->visualRect(table->model()->index(row, 1));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    EXPECT_TRUE(waitFor([&] { return shown; }));
    QObject::disconnect(c);
    return page->detailView();
  }
  static QValueAxis* timeAxis(QChartView* v) {
    return qobject_cast<QValueAxis*>(v->chart()->axes(Qt::Horizontal).first());
  }
};

TEST_F(ReviewDetailTest, ShowsTheStoredSeriesEventsAndTiming) {
  seedPatient();
  runSessions(2);
  ReviewPage* page = openReview();
  ASSERT_NE(page, nullptr);
  SessionDetailView* detail = openDetail(page, 1);
  ASSERT_NE(detail, nullptr);
  ASSERT_TRUE(detail->detail().has_value());
  EXPECT_EQ(detail->detail()->record.id, session_ids_[1]);
  const auto samples = database::readSessionSamples(station_->database(), session_ids_[1]);
  ASSERT_GT(samples.size(), 100u);
  // The angle chart: measured elbow angle (series 1) in degrees, as stored; at most the shown maximum.
  QChart* angle = detail->chartView(SessionDetailView::Angle)->chart();
  auto* elbow = qobject_cast<QLineSeries*>(angle->series().at(1));
  ASSERT_NE(elbow, nullptr);
  ASSERT_GT(elbow->count(), 10);
  EXPECT_LE(elbow->count(), SessionDetailView::kMaxPointsShown + 2);
  EXPECT_DOUBLE_EQ(elbow->at(0).x(), samples.front().t_s);
  EXPECT_NEAR(elbow->at(0).y(), samples.front().q_rad[1] * 180.0 / std::numbers::pi, 1e-9);
  // Its reference (series 4, dashed) is q_d.
  auto* elbow_ref = qobject_cast<QLineSeries*>(angle->series().at(kJoints + 1));
  EXPECT_NEAR(elbow_ref->at(0).y(), samples.front().qd_rad[1] * 180.0 / std::numbers::pi, 1e-9);
  // τh chart: the estimate.
  auto* tau = qobject_cast<QLineSeries*>(detail->chartView(SessionDetailView::Torque)->chart()->series().at(1));
  EXPECT_NEAR(tau->at(0).y(), samples.front().tau_h_hat_Nm[1], 1e-12);

  // Events: every stored one, in the reader's language.
  const auto events = database::SessionRepository(station_->database()).events(session_ids_[1]);
  auto* table = find<QTableWidget>(QStringLiteral("reviewDetailEvents"));
  ASSERT_EQ(table->rowCount(), static_cast<int>(events.size()));
  ASSERT_GT(events.size(), 2u);
  for (int r = 0; r < table->rowCount(); ++r)
    EXPECT_EQ(table->item(r, 2)->text(), eventText(events[static_cast<std::size_t>(r)]));
  // Timing: the stored cycle count, in the locale's format.
  const auto timing = database::SessionRepository(station_->database()).timing(session_ids_[1]);
  ASSERT_TRUE(timing.has_value());
  EXPECT_TRUE(find<QLabel>(QStringLiteral("reviewDetailTiming"))
                  ->text()
                  .contains(QLocale().toString(qulonglong(timing->cycles))));
}

TEST_F(ReviewDetailTest, ZoomFollowsOnEveryChartAndResets) {
  seedPatient();
  runSessions(1);
  ReviewPage* page = openReview();
  ASSERT_NE(page, nullptr);
  SessionDetailView* detail = openDetail(page, 0);
  ASSERT_NE(detail, nullptr);
  QChartView* angle = detail->chartView(SessionDetailView::Angle);
  const double t0 = timeAxis(angle)->min(), t1 = timeAxis(angle)->max();
  ASSERT_LT(t0, t1);
  // A rubber band over the middle third of the plot area.
  const QRectF area = angle->chart()->plotArea();
  const QPoint from = angle->mapFromScene(QPointF(area.left() + area.width() / 3, area.top() + 5));
  const QPoint to = angle->mapFromScene(QPointF(area.left() + 2 * area.width() / 3, area.bottom() - 5));
  QTest::mousePress(angle->viewport(), Qt::LeftButton, {}, from);
  QMouseEvent move(QEvent::MouseMove, QPointF(to), angle->viewport()->mapToGlobal(QPointF(to)), Qt::LeftButton,
                   Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(angle->viewport(), &move);
  QTest::mouseRelease(angle->viewport(), Qt::LeftButton, {}, to);
  const double z0 = timeAxis(angle)->min(), z1 = timeAxis(angle)->max();
  EXPECT_GT(z0, t0 + 0.2 * (t1 - t0));
  EXPECT_LT(z1, t1 - 0.2 * (t1 - t0));
  for (auto p : {SessionDetailView::Command, SessionDetailView::Torque}) {
    EXPECT_DOUBLE_EQ(timeAxis(detail->chartView(p))->min(), z0);
    EXPECT_DOUBLE_EQ(timeAxis(detail->chartView(p))->max(), z1);
  }
  // The zoomed window is redrawn from the full series: every shown point lies in (about) it.
  auto* elbow = qobject_cast<QLineSeries*>(angle->chart()->series().at(1));
  const double dt = 0.011;  // one stored sample (100 Hz) either side
  for (const QPointF& p : elbow->points()) {
    EXPECT_GE(p.x(), z0 - dt);
    EXPECT_LE(p.x(), z1 + dt);
  }
  QTest::mouseClick(find<QPushButton>(QStringLiteral("reviewDetailResetZoom")), Qt::LeftButton);
  EXPECT_DOUBLE_EQ(timeAxis(angle)->min(), t0);
  EXPECT_DOUBLE_EQ(timeAxis(angle)->max(), t1);
  EXPECT_DOUBLE_EQ(timeAxis(detail->chartView(SessionDetailView::Torque))->max(), t1);
}

TEST_F(ReviewDetailTest, SeriesCsvHasOneRowPerStoredSample) {
  seedPatient();
  runSessions(1);
  ReviewPage* page = openReview();
  ASSERT_NE(page, nullptr);
  ASSERT_NE(openDetail(page, 0), nullptr);
  const QString csv = dir_.filePath(QStringLiteral("series.csv"));
  ASSERT_TRUE(exportThroughDialog(page, QStringLiteral("reviewExportSeriesCsvButton"),
                                  QStringLiteral("reviewSeriesCsvFileDialog"), csv));
  QFile f(csv);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const QStringList lines = QString::fromUtf8(f.readAll()).split(QStringLiteral("\r\n"), Qt::SkipEmptyParts);
  const auto samples = database::readSessionSamples(station_->database(), session_ids_[0]);
  ASSERT_EQ(lines.size(), 1 + static_cast<qsizetype>(samples.size()));
  const QStringList header = lines[0].split(QLatin1Char(','));
  const int q_elbow = static_cast<int>(header.indexOf(QStringLiteral("q_rad_elbow")));
  ASSERT_GE(q_elbow, 0);
  const std::size_t mid = samples.size() / 2;
  const QStringList row = lines[static_cast<qsizetype>(mid) + 1].split(QLatin1Char(','));
  EXPECT_EQ(row[0].toDouble(), samples[mid].t_s);
  EXPECT_EQ(row[q_elbow].toDouble(), samples[mid].q_rad[1]);
}

}  // namespace
}  // namespace ulel::app::testing
