// One frame of the session screen's live plots (gui/session/live_plot.hpp), offscreen: 3 joints,
// a full 10 s window at 100 Hz (1000 samples per series), the q, q_d, u and tau_h series plus
// the two lines of the spasm band. A frame = the 3 samples that arrive in 30 ms appended, every
// series' points rebuilt (min/max-decimated to one per pixel column of the plot area), the axes
// rescaled, and the widget painted into a pixmap (grab(): what the screen would show; no OpenGL
// offscreen).
// Baselines in the same run: the same frame without decimation (every sample of the window
// drawn), and the previous drawing, the points in the charts' QLineSeries (one replace() per
// series, with and without decimation), which Qt Charts rebuilds and strokes at each frame.
// Widths: the benchmark's 1100 px, the session screen's plot at 1280 x 800, and at 4K (a wider
// plot area keeps more points).
// Target (issue 9): <= 5 ms per frame. BENCHMARKS.md records the figures.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QGridLayout>
#include <QLineSeries>
#include <QPixmap>
#include <QValueAxis>
#include <array>
#include <cmath>
#include <vector>

#include "gui/session/live_plot.hpp"

namespace {

using ulel::app::LivePlot;
using ulel::session::TelemetrySample;

TelemetrySample sampleAt(std::uint64_t cycle) {
  TelemetrySample s;
  s.cycle = cycle;
  s.t_s = static_cast<double>(cycle) * 1e-3;
  for (std::size_t j = 0; j < 3; ++j) {
    const double w = 2.0 * M_PI / (8.0 + static_cast<double>(j));
    s.qd_rad[j] = 0.9 + 0.4 * std::sin(w * s.t_s);
    s.q_rad[j] = s.qd_rad[j] + 0.01 * std::sin(5.0 * s.t_s);
    s.u_Nm[j] = 3.0 * std::cos(w * s.t_s);
    s.tau_h_hat_Nm[j] = 0.5 * std::sin(0.7 * s.t_s);
  }
  s.phase = ulel::session::Phase::Exercise;
  return s;
}

struct PlotFixture {
  LivePlot plot;
  std::uint64_t cycle = 0;
  explicit PlotFixture(int width = 1100, int height = 720, bool decimate = true) {
    plot.setDecimation(decimate);
    plot.resize(width, height);
    plot.setSpasmBand(ulel::Vec3(4.0, 2.5, 1.2), [](const ulel::Vec3& q) { return -2.0 * q; });
    plot.show();
    std::vector<TelemetrySample> window;
    for (int i = 0; i < 1000; ++i, cycle += 10) window.push_back(sampleAt(cycle));
    plot.append(window.data(), window.size(), 10);
    (void)plot.refresh();
  }
  void arrive() {
    TelemetrySample s[3];
    for (auto& x : s) {
      x = sampleAt(cycle);
      cycle += 10;
    }
    plot.append(s, 3, 10);
  }
};

void frames(benchmark::State& state, PlotFixture& f) {
  for (auto _ : state) {
    f.arrive();
    benchmark::DoNotOptimize(f.plot.refresh());
    QPixmap shot = f.plot.grab();
    benchmark::DoNotOptimize(shot);
  }
  state.counters["points_per_series"] = static_cast<double>(f.plot.points(0, LivePlot::Measured).size());
}

void BM_LivePlotFrame(benchmark::State& state) {
  PlotFixture f;
  frames(state, f);
}
BENCHMARK(BM_LivePlotFrame)->Unit(benchmark::kMillisecond);

void BM_LivePlotFrameUndecimated(benchmark::State& state) {
  PlotFixture f(1100, 720, false);
  frames(state, f);
}
BENCHMARK(BM_LivePlotFrameUndecimated)->Unit(benchmark::kMillisecond);

// The plot as the session screen lays it out at 1280 x 800 (about 900 x 560 px), and at 4K.
void BM_LivePlotFrameAt(benchmark::State& state) {
  PlotFixture f(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  frames(state, f);
}
BENCHMARK(BM_LivePlotFrameAt)->Args({900, 560})->Args({3000, 1800})->Unit(benchmark::kMillisecond);

void BM_LivePlotRefreshOnly(benchmark::State& state) {
  PlotFixture f(1100, 720, state.range(0) != 0);
  for (auto _ : state) {
    f.arrive();
    benchmark::DoNotOptimize(f.plot.refresh());
  }
}
BENCHMARK(BM_LivePlotRefreshOnly)->ArgName("decimated")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

/// The previous drawing, as the baseline: the same three charts (title, three axes, legend, pens,
/// no antialiasing) with each curve's points in its QLineSeries, handed over in one replace() per
/// series and frame: Qt Charts then rebuilds and strokes each series' path.
struct QtSeriesPlot {
  QWidget widget;
  std::array<std::array<QLineSeries*, LivePlot::kSeriesCount>, 3> series{};
  QtSeriesPlot(int width, int height) {
    auto* layout = new QGridLayout(&widget);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    const QColor colours[LivePlot::kSeriesCount] = {QColor(0x15, 0x65, 0xc0), QColor(0x9e, 0x9e, 0x9e),
                                                    QColor(0xef, 0x6c, 0x00), QColor(0x2e, 0x7d, 0x32),
                                                    QColor(0xc6, 0x28, 0x28), QColor(0xc6, 0x28, 0x28)};
    for (int j = 0; j < 3; ++j) {
      auto* chart = new QChart();
      chart->setAnimationOptions(QChart::NoAnimation);
      chart->setDropShadowEnabled(false);
      chart->legend()->setAlignment(Qt::AlignRight);
      chart->setMargins(QMargins(4, 4, 4, 4));
      chart->setTitle(QStringLiteral("joint %1").arg(j));
      auto* t = new QValueAxis(chart);
      auto* a = new QValueAxis(chart);
      auto* tq = new QValueAxis(chart);
      t->setRange(-LivePlot::kWindow_s, 0.0);
      t->setTickCount(6);
      t->setLabelFormat(QStringLiteral("%.0f"));
      a->setLabelFormat(QStringLiteral("%.0f"));
      tq->setLabelFormat(QStringLiteral("%.1f"));
      a->setRange(25.0, 105.0);
      tq->setRange(-5.0, 5.0);
      t->setTitleText(QStringLiteral("time (s, 0 = now)"));
      a->setTitleText(QStringLiteral("angle (°)"));
      tq->setTitleText(QStringLiteral("torque (N·m)"));
      chart->addAxis(t, Qt::AlignBottom);
      chart->addAxis(a, Qt::AlignLeft);
      chart->addAxis(tq, Qt::AlignRight);
      for (int s = 0; s < LivePlot::kSeriesCount; ++s) {
        auto* ls = new QLineSeries(chart);
        QPen pen(colours[s]);
        pen.setWidthF(1.0);
        ls->setPen(pen);
        ls->setName(QStringLiteral("series %1").arg(s));
        chart->addSeries(ls);
        ls->attachAxis(t);
        ls->attachAxis(s == LivePlot::Measured || s == LivePlot::Reference ? a : tq);
        series[static_cast<std::size_t>(j)][static_cast<std::size_t>(s)] = ls;
      }
      auto* view = new QChartView(chart, &widget);
      view->setRenderHint(QPainter::Antialiasing, false);
      layout->addWidget(view, j, 0);
    }
    widget.resize(width, height);
    widget.show();
  }
};

void BM_BaselineQtSeriesFrame(benchmark::State& state) {
  PlotFixture f(1100, 720, state.range(0) != 0);
  QtSeriesPlot baseline(1100, 720);
  QCoreApplication::processEvents();
  auto frame = [&] {
    f.arrive();
    (void)f.plot.refresh();  // the ring and the points, as the previous frame built them
    for (int j = 0; j < 3; ++j)
      for (int s = 0; s < LivePlot::kSeriesCount; ++s)
        baseline.series[static_cast<std::size_t>(j)][static_cast<std::size_t>(s)]->replace(
            f.plot.points(j, static_cast<LivePlot::Series>(s)));
    QPixmap shot = baseline.widget.grab();
    benchmark::DoNotOptimize(shot);
  };
  frame();
  for (auto _ : state) frame();
  state.counters["points_per_series"] = static_cast<double>(baseline.series[0][0]->count());
}
BENCHMARK(BM_BaselineQtSeriesFrame)->ArgName("decimated")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
