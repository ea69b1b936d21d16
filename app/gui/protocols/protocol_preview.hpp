#pragma once
// The live preview of a prescription: q_d(t) and the speed per joint over the whole session
// (ramp-in from the rest pose, the exercise, ramp-out), in degrees and °/s, sampled from the
// protocols library's own ProtocolTrajectory (nothing is planned here). A prescription the
// library refuses shows no curve and says so.
#include <QWidget>
#include <array>

#include "ulel/model/device_config.hpp"
#include "ulel/protocols/prescription.hpp"
#include "ulel/types.hpp"

class QChart;
class QChartView;
class QLabel;
class QLineSeries;
class QValueAxis;

namespace ulel::app {

class ProtocolPreview : public QWidget {
  Q_OBJECT
 public:
  explicit ProtocolPreview(QWidget* parent = nullptr);

  /// Plans `p` from its rest pose on `device` (the session's default start) and plots it.
  void showPrescription(const protocols::Prescription& p, const model::DeviceConfig& device);
  void clear();
  /// True while the curves are those of the last accepted prescription (the current one is refused).
  [[nodiscard]] bool stale() const noexcept { return stale_; }

  [[nodiscard]] QLineSeries* positionSeries(int joint) const { return position_[static_cast<size_t>(joint)]; }
  [[nodiscard]] QLineSeries* speedSeries(int joint) const { return speed_[static_cast<size_t>(joint)]; }
  /// The planned session's duration (s), 0 without a plan.
  [[nodiscard]] double duration_s() const noexcept { return duration_s_; }
  /// Points per series: enough for the shortest half cycle to keep its shape, bounded.
  static constexpr int kMinPoints = 600;
  static constexpr int kMaxPoints = 12000;
  static constexpr double kPointsPerSecond = 20.0;

  /// The charts' smallest size: room for the title, the axes' labels and the legend.
  static constexpr int kChartMinWidth_px = 360;
  static constexpr int kChartMinHeight_px = 200;

  void retranslate();

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void fitTicks();
  struct Chart {
    QChart* chart = nullptr;
    QChartView* view = nullptr;
    QValueAxis* x = nullptr;
    QValueAxis* y = nullptr;
  };
  Chart makeChart(std::array<QLineSeries*, kJoints>& series, const QString& name);
  void updateSummary();
  void setStale(bool stale);

  Chart pos_chart_;
  Chart speed_chart_;
  std::array<QLineSeries*, kJoints> position_{};
  std::array<QLineSeries*, kJoints> speed_{};
  QLabel* summary_ = nullptr;
  double duration_s_ = 0.0;
  double ramp_in_end_s_ = 0.0;
  double exercise_end_s_ = 0.0;
  QString refusal_;
  bool stale_ = false;
};

}  // namespace ulel::app
