#pragma once
// A spin box that shows a quantity in the UI's unit (degrees, °/s, percent, s) and gives it back in
// SI (rad, rad/s, fraction, s). A value set from a prescription is kept exactly while the user
// leaves the shown (rounded) number alone, so a template's 12.566370614359172 s period or its
// 0.1745329 rad rest angle survives the editor unchanged.
#include <QDoubleSpinBox>

namespace ulel::app {

class SiSpinBox : public QDoubleSpinBox {
  Q_OBJECT
 public:
  /// `shown_per_si`: shown units per SI unit (kDegPerRad for angles, 1 for seconds, 100 for percent).
  /// The shown range is [min_shown, max_shown], wide on purpose: the validation, not the widget,
  /// says what is allowed, so an out-of-range entry is highlighted with the CLI's message.
  SiSpinBox(double shown_per_si, int decimals, double min_shown, double max_shown, QWidget* parent = nullptr);

  /// Shows `si` (converted); si() returns it exactly until the shown value changes.
  void setSi(double si);
  [[nodiscard]] double si() const;

 private:
  double shown_per_si_;
  double exact_si_ = 0.0;
  double shown_at_set_ = 0.0;
};

}  // namespace ulel::app
