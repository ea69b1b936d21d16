#include "gui/protocols/si_spin_box.hpp"

namespace ulel::app {

SiSpinBox::SiSpinBox(double shown_per_si, int decimals, double min_shown, double max_shown, QWidget* parent)
    : QDoubleSpinBox(parent), shown_per_si_(shown_per_si) {
  setDecimals(decimals);
  setRange(min_shown, max_shown);
  setKeyboardTracking(true);
  setAccelerated(true);
}

void SiSpinBox::setSi(double si) {
  setValue(si * shown_per_si_);
  exact_si_ = si;
  shown_at_set_ = value();  // as rounded and clamped by the spin box
}

double SiSpinBox::si() const { return value() == shown_at_set_ ? exact_si_ : value() / shown_per_si_; }

}  // namespace ulel::app
