#pragma once
// The session screen's live plots: one chart per joint over a scrolling 10 s window of the
// service's display telemetry (100 Hz of session time), q against q_d in degrees (left axis),
// and the command u, the observer's tau_h estimate and the spasm band in N·m (right axis). The
// spasm band is the relaxed arm's expected torque at the measured pose ± the patient's spasm
// threshold (spasm_detector.hpp: a spasm trips when tau_h leaves it, after filtering).
//
// Speed: append() copies each sample once into a preallocated ring (no allocation once
// constructed); refresh() builds each series' points from the ring and rescales the axes: one
// frame, called by the page's ~30 ms timer. benchmarks/bench_gui_plot.cpp measures it offscreen
// (BENCHMARKS.md).
//
// Drawing: the chart keeps one QLineSeries per curve, for its legend entry, pen and axes, but
// without points. The points go to a light item over the plot area (one per chart), which maps
// them with the axes' current ranges and draws each curve as one polyline. A QLineSeries
// holding them would, on every replace(), rebuild its path and stroke it into the outline it
// uses for mouse hit tests: half of a frame, for hovering nobody does here.
//
// Decimation: refresh() keeps at most one point per pixel column of the plot area: the window's
// samples are cut into buckets of two pixel columns, and a bucket of two or more samples becomes
// two points, its minimum and its maximum in the order they occurred, placed at the bucket's
// first and last sample times. No extreme is lost (a one-sample spike, e.g. the peak of a spasm
// in tau_h, stays on the plot at its full height, shifted by at most two pixels), and every
// series of a joint has its points at the same times (q against q_d compare point by point).
// GUI thread only.
#include <QList>
#include <QPointF>
#include <QWidget>
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "ulel/session/telemetry.hpp"
#include "ulel/types.hpp"

class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;

namespace ulel::app {

class LivePlotTraces;

class LivePlot : public QWidget {
  Q_OBJECT
 public:
  enum Series { Measured, Reference, Command, TauH, BandHigh, BandLow, kSeriesCount };
  static constexpr double kWindow_s = 10.0;
  static constexpr std::size_t kCapacity = 1024;  ///< > 10 s at 100 Hz

  explicit LivePlot(QWidget* parent = nullptr);

  /// The spasm band: threshold per joint (N·m) and the expected torque of the relaxed arm at q
  /// (N·m). Without it (nullopt) the band is not drawn.
  void setSpasmBand(std::optional<Vec3> threshold_Nm, std::function<Vec3(const Vec3& q_rad)> expected_Nm = {});
  /// Only the joints the protocol moves are drawn (the others hold and are hidden).
  void setJointsShown(const std::array<bool, kJoints>& shown);
  /// Empties the plots (a new session).
  void clear();
  /// Copies samples (cycles increasing) into the ring. Counts a gap in the cycle numbers, larger
  /// than the display stride, as missed samples (the display path dropped them).
  void append(const session::TelemetrySample* samples, std::size_t count, std::uint64_t cycle_stride);
  /// One frame: the series' points from the ring (one replace() each) and the axes. Returns false
  /// (and draws nothing) if nothing new arrived since the last frame.
  bool refresh();
  void retranslate();
  /// The most points refresh() hands a series (one per pixel column of the plot area; the whole
  /// ring before the first layout).
  [[nodiscard]] std::size_t pointLimit(int joint) const;
  /// On by default. Off: every sample of the window is handed over (the benchmark's baseline).
  void setDecimation(bool on) { decimate_ = on; }

  [[nodiscard]] std::uint64_t samplesShown() const noexcept { return appended_; }
  [[nodiscard]] std::uint64_t missedSamples() const noexcept { return missed_; }
  /// The curve's legend entry, pen and axes (it holds no points: see points()).
  [[nodiscard]] QLineSeries* series(int joint, Series s) const { return series_[static_cast<std::size_t>(joint)][s]; }
  /// The points drawn for the curve (s before the newest sample; deg or N·m), oldest first.
  [[nodiscard]] QList<QPointF> points(int joint, Series s) const;
  [[nodiscard]] QChartView* chartView(int joint) const { return views_[static_cast<std::size_t>(joint)]; }

 private:
  struct Point {  // one display sample, in display units
    double t_s;
    std::array<std::array<double, kSeriesCount>, kJoints> y;  // deg for Measured/Reference, N·m otherwise
  };

  std::array<QChart*, kJoints> charts_{};
  std::array<QChartView*, kJoints> views_{};
  std::array<std::array<QLineSeries*, kSeriesCount>, kJoints> series_{};
  std::array<QValueAxis*, kJoints> time_axes_{}, angle_axes_{}, torque_axes_{};
  std::array<LivePlotTraces*, kJoints> traces_{};  // owned by their charts
  std::array<bool, kJoints> shown_{true, true, true};
  std::optional<Vec3> threshold_Nm_;
  std::function<Vec3(const Vec3&)> expected_Nm_;

  std::vector<Point> ring_;  // kCapacity, allocated once
  std::size_t head_ = 0;     // next slot
  std::size_t size_ = 0;
  bool dirty_ = false;
  bool decimate_ = true;
  std::optional<std::uint64_t> last_cycle_;
  std::uint64_t appended_ = 0, missed_ = 0;
  std::vector<std::size_t> buckets_;  // each bucket's first sample (offset from the oldest), and the end; kCapacity + 1
};

}  // namespace ulel::app
