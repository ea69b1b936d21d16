#pragma once
// The review's session detail: the recorded series as three zoomable charts (joint angle q
// against the reference q_d in degrees, the torque command u, the estimated interaction
// torque τh; per joint, over the session time), its events in the reader's language
// (text/event_text.hpp) and its timing statistics. Zoom: drag a rectangle on a chart (rubber
// band); the time axis of the three charts follows; "Reset zoom" shows the whole session.
// A zoomed window is redrawn from the full series (at most kMaxPointsShown points a curve).
#include <QWidget>
#include <array>
#include <optional>

#include "gui/review/session_detail.hpp"

QT_BEGIN_NAMESPACE
class QChartView;
class QLabel;
class QPushButton;
class QTableWidget;
class QValueAxis;
class QLineSeries;
QT_END_NAMESPACE

namespace ulel::app {

class SessionDetailView : public QWidget {
  Q_OBJECT
 public:
  static constexpr int kMaxPointsShown = 2000;
  enum Plot { Angle, Command, Torque };

  explicit SessionDetailView(QWidget* parent = nullptr);

  void setDetail(SessionDetail detail);
  void clear();
  [[nodiscard]] const std::optional<SessionDetail>& detail() const noexcept { return detail_; }
  [[nodiscard]] QChartView* chartView(Plot p) const { return views_[p]; }
  void retranslate();

 Q_SIGNALS:
  /// "Export series CSV…" was pressed (the page asks where).
  void exportSeriesRequested();

 private:
  void buildCharts();
  void refill(double t_min_s, double t_max_s);
  void showEvents();
  void showTiming();
  void resetZoom();

  std::optional<SessionDetail> detail_;
  QLabel* heading_ = nullptr;
  std::array<QChartView*, 3> views_{};
  std::array<QValueAxis*, 3> time_axes_{};
  QPushButton* reset_zoom_ = nullptr;
  QPushButton* export_series_ = nullptr;
  QLabel* events_title_ = nullptr;
  QTableWidget* events_ = nullptr;
  QLabel* timing_title_ = nullptr;
  QLabel* timing_ = nullptr;
  QLabel* zoom_hint_ = nullptr;
  bool syncing_ = false;
};

}  // namespace ulel::app
