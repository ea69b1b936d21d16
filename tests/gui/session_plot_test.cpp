// The session screen's live plots (gui/session/live_plot.hpp) keep at most one point per pixel
// column, by min/max decimation: a narrow plot over a full 10 s window at 100 Hz, with a
// one-sample spike in tau_h (the peak of a spasm) and a one-sample dip in q. The spike and the
// dip must survive, at their full height, in the points and on the screen (the drawn pixels),
// and each curve must keep the window's extremes, checked against the generated samples.
#include <gtest/gtest.h>

#include <QChart>
#include <QChartView>
#include <QImage>
#include <QLineSeries>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <vector>

#include "gui/session/live_plot.hpp"
#include "ulel/angles.hpp"

namespace ulel::app::testing {
namespace {

using session::TelemetrySample;

constexpr std::size_t kSamples = 1000;  // 10 s at 100 Hz: the whole window
constexpr std::size_t kSpikeAt = 537;
constexpr double kSpike_Nm = 4.2;
constexpr std::size_t kDipAt = 211;
constexpr double kDip_rad = 0.2;

TelemetrySample sample(std::size_t i) {
  TelemetrySample s;
  s.cycle = 10 * i;
  s.t_s = 0.01 * static_cast<double>(i);
  for (std::size_t j = 0; j < 3; ++j) {
    s.qd_rad[j] = 0.9 + 0.4 * std::sin(2.0 * M_PI * s.t_s / 8.0);
    s.q_rad[j] = s.qd_rad[j] + 0.01 * std::sin(5.0 * s.t_s);
    s.u_Nm[j] = 3.0 * std::cos(2.0 * M_PI * s.t_s / 8.0);
    s.tau_h_hat_Nm[j] = 0.5 * std::sin(0.7 * s.t_s) + 0.05 * std::sin(40.0 * s.t_s);
  }
  if (i == kSpikeAt) s.tau_h_hat_Nm[1] = kSpike_Nm;
  if (i == kDipAt) s.q_rad[1] = kDip_rad;
  return s;
}

class SessionPlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    plot_.resize(520, 600);  // a plot area of a few hundred columns: fewer than the 1000 samples
    plot_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&plot_));
    for (std::size_t i = 0; i < kSamples; ++i) samples_.push_back(sample(i));
    plot_.append(samples_.data(), samples_.size(), 10);
    ASSERT_TRUE(plot_.refresh());
    t_end_ = samples_.back().t_s;
  }
  static double maxY(const QList<QPointF>& pts) {
    double m = -1e300;
    for (const QPointF& p : pts) m = std::max(m, p.y());
    return m;
  }
  static double minY(const QList<QPointF>& pts) {
    double m = 1e300;
    for (const QPointF& p : pts) m = std::min(m, p.y());
    return m;
  }

  LivePlot plot_;
  std::vector<TelemetrySample> samples_;
  double t_end_ = 0.0;
};

TEST_F(SessionPlotTest, KeepsAtMostOnePointPerPixelColumn) {
  const std::size_t limit = plot_.pointLimit(1);
  ASSERT_GT(limit, 100u);
  ASSERT_LT(limit, kSamples) << "the plot area must be narrower than the window's samples for this test";
  EXPECT_GE(limit + 2, static_cast<std::size_t>(plot_.chartView(1)->chart()->plotArea().width()));
  for (int s = 0; s < LivePlot::BandHigh; ++s) {
    const auto pts = plot_.points(1, static_cast<LivePlot::Series>(s));
    EXPECT_LE(static_cast<std::size_t>(pts.size()), limit) << "series " << s;
    EXPECT_GT(static_cast<std::size_t>(pts.size()), limit / 2) << "series " << s;  // not thinned further
    // Times increase, inside the window, and are the same for every curve of the joint.
    const auto ref = plot_.points(1, LivePlot::Measured);
    ASSERT_EQ(pts.size(), ref.size());
    for (qsizetype i = 0; i < pts.size(); ++i) {
      EXPECT_DOUBLE_EQ(pts[i].x(), ref[i].x());
      if (i > 0) {
        EXPECT_GT(pts[i].x(), pts[i - 1].x());
      }
      EXPECT_GE(pts[i].x(), -LivePlot::kWindow_s - 1e-9);
      EXPECT_LE(pts[i].x(), 0.0);
    }
  }
}

TEST_F(SessionPlotTest, EachCurveKeepsTheWindowsExtremes) {
  // Independent reference: the extremes of the generated samples inside the 10 s window.
  double q_lo = 1e300, q_hi = -1e300, u_lo = 1e300, u_hi = -1e300, tau_lo = 1e300, tau_hi = -1e300;
  for (const auto& s : samples_) {
    if (s.t_s < t_end_ - LivePlot::kWindow_s) continue;
    q_lo = std::min(q_lo, radToDeg(s.q_rad[1]));
    q_hi = std::max(q_hi, radToDeg(s.q_rad[1]));
    u_lo = std::min(u_lo, s.u_Nm[1]);
    u_hi = std::max(u_hi, s.u_Nm[1]);
    tau_lo = std::min(tau_lo, s.tau_h_hat_Nm[1]);
    tau_hi = std::max(tau_hi, s.tau_h_hat_Nm[1]);
  }
  EXPECT_DOUBLE_EQ(minY(plot_.points(1, LivePlot::Measured)), q_lo);
  EXPECT_DOUBLE_EQ(maxY(plot_.points(1, LivePlot::Measured)), q_hi);
  EXPECT_DOUBLE_EQ(minY(plot_.points(1, LivePlot::Command)), u_lo);
  EXPECT_DOUBLE_EQ(maxY(plot_.points(1, LivePlot::Command)), u_hi);
  EXPECT_DOUBLE_EQ(minY(plot_.points(1, LivePlot::TauH)), tau_lo);
  EXPECT_DOUBLE_EQ(maxY(plot_.points(1, LivePlot::TauH)), tau_hi);
}

TEST_F(SessionPlotTest, AOneSampleSpikeSurvivesDecimationAtItsTimeAndHeight) {
  const auto tau = plot_.points(1, LivePlot::TauH);
  const auto q = plot_.points(1, LivePlot::Measured);
  ASSERT_LT(static_cast<std::size_t>(tau.size()), kSamples);  // decimated
  // The spike's peak is a point, within one bucket (two pixel columns) of its time.
  const double bucket_s = 2.0 * LivePlot::kWindow_s / static_cast<double>(plot_.pointLimit(1)) + 1e-9;
  const auto peak = std::max_element(tau.begin(), tau.end(), [](auto& a, auto& b) { return a.y() < b.y(); });
  EXPECT_DOUBLE_EQ(peak->y(), kSpike_Nm);
  EXPECT_NEAR(peak->x(), samples_[kSpikeAt].t_s - t_end_, bucket_s);
  const auto dip = std::min_element(q.begin(), q.end(), [](auto& a, auto& b) { return a.y() < b.y(); });
  EXPECT_DOUBLE_EQ(dip->y(), radToDeg(kDip_rad));
  EXPECT_NEAR(dip->x(), samples_[kDipAt].t_s - t_end_, bucket_s);
  // The other joints had no spike: their tau_h stays small.
  EXPECT_LT(maxY(plot_.points(0, LivePlot::TauH)), 1.0);
}

/// The topmost (or bottommost) row with a pixel of exactly this colour within 4 columns of x; -1: none.
int extremeRow(const QImage& image, const QColor& colour, int x, bool topmost) {
  int found = -1;
  for (int c = std::max(0, x - 4); c <= std::min(image.width() - 1, x + 4); ++c)
    for (int y = 0; y < image.height(); ++y)
      if (image.pixelColor(c, y) == colour) {
        found = found < 0 ? y : (topmost ? std::min(found, y) : std::max(found, y));
        if (topmost) break;
      }
  return found;
}

TEST_F(SessionPlotTest, TheSpikeAndTheDipAreDrawnAtTheirFullHeight) {
  QChartView* view = plot_.chartView(1);
  QChart* chart = view->chart();
  const auto onScreen = [&](QPointF value, LivePlot::Series s) {
    return view->mapFromScene(chart->mapToScene(chart->mapToPosition(value, plot_.series(1, s))));
  };
  const QImage image = view->grab().toImage();
  ASSERT_EQ(image.width(), view->width());  // offscreen: one pixel per device pixel

  // tau_h's spike: its topmost green pixel is the spike's height, well above the rest of tau_h.
  const double x_spike = samples_[kSpikeAt].t_s - t_end_;
  const QPoint spike = onScreen({x_spike, kSpike_Nm}, LivePlot::TauH);
  ASSERT_GT(onScreen({x_spike, 0.5}, LivePlot::TauH).y() - spike.y(), 20);
  const int top = extremeRow(image, plot_.series(1, LivePlot::TauH)->pen().color(), spike.x(), true);
  ASSERT_GE(top, 0) << "no tau_h pixel near the spike's time";
  EXPECT_LE(std::abs(top - spike.y()), 2) << "topmost tau_h pixel at " << top << ", the spike maps to " << spike.y();

  // q's dip: its bottommost blue pixel is the dip's depth, well below the rest of q.
  const double x_dip = samples_[kDipAt].t_s - t_end_;
  const QPoint dip = onScreen({x_dip, radToDeg(kDip_rad)}, LivePlot::Measured);
  ASSERT_GT(dip.y() - onScreen({x_dip, radToDeg(samples_[kDipAt].qd_rad[1])}, LivePlot::Measured).y(), 20);
  const int bottom = extremeRow(image, plot_.series(1, LivePlot::Measured)->pen().color(), dip.x(), false);
  ASSERT_GE(bottom, 0) << "no q pixel near the dip's time";
  EXPECT_LE(std::abs(bottom - dip.y()), 2) << "bottommost q pixel at " << bottom << ", the dip maps to " << dip.y();
}

}  // namespace
}  // namespace ulel::app::testing
