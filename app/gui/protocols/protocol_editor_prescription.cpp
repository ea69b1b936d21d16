#include "gui/protocols/protocol_editor.hpp"

// Filling the inputs from a prescription, and the prescription they describe.
#include <QComboBox>
#include <QGroupBox>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QSpinBox>

#include "gui/protocols/protocol_editor_parts.hpp"
#include "gui/protocols/si_spin_box.hpp"
#include "ulel/angles.hpp"

namespace ulel::app {

using protocol_editor_parts::orderFrom;

void ProtocolEditor::setPrescription(const protocols::Prescription& p) {
  filling_ = true;
  id_->setText(QString::fromStdString(p.id));
  name_->setText(QString::fromStdString(p.name));
  notes_->setPlainText(QString::fromStdString(p.notes));
  mode_->setCurrentIndex(p.ordering == protocols::Ordering::Sequential ? 0 : 1);
  const auto setCombo = [](QComboBox* c, const std::string& value) {
    int i = c->findData(QString::fromStdString(value));
    if (i < 0) {  // a name the tables do not know (validation says so): shown as it is
      c->addItem(QString::fromStdString(value), QString::fromStdString(value));
      i = c->count() - 1;
    }
    c->setCurrentIndex(i);
  };
  setCombo(controller_, p.controller);
  setCombo(observer_, p.observer);
  for (int j = 0; j < kJoints; ++j) {
    JointInputs& in = joints_[static_cast<size_t>(j)];
    const auto& m = p.joints[static_cast<size_t>(j)];
    in.box->setChecked(m.has_value());
    const protocols::JointMotion motion = m.value_or(protocols::JointMotion{});
    in.min->setSi(m ? motion.min_rad : p.rest_pose_rad[j]);
    in.max->setSi(m ? motion.max_rad : p.rest_pose_rad[j]);
    in.pace->setCurrentIndex(motion.peak_speed_radps && !motion.period_s ? 1 : 0);
    in.period->setSi(motion.period_s.value_or(10.0));
    in.peak->setSi(motion.peak_speed_radps.value_or(degToRad(20.0)));
  }
  refillOrder(p.order);
  repetitions_->setValue(p.repetitions);
  sets_->setValue(p.sets);
  rest_->setSi(p.rest_between_sets_s);
  progressive_->setChecked(p.progressive.has_value());
  const protocols::ProgressiveRange pr = p.progressive.value_or(protocols::ProgressiveRange{});
  start_fraction_->setSi(pr.start_fraction);
  cycles_->setValue(pr.cycles);
  for (int j = 0; j < kJoints; ++j) rest_pose_[static_cast<size_t>(j)]->setSi(p.rest_pose_rad[j]);
  for (auto* r : {&ramp_in_, &ramp_out_}) {
    const protocols::RampLimits& l = r == &ramp_in_ ? p.ramp_in : p.ramp_out;
    r->min_duration->setSi(l.min_duration_s);
    r->max_speed->setSi(l.max_speed_radps);
    r->max_accel->setSi(l.max_accel_radps2);
  }
  filling_ = false;
  updateEnabled();
  Q_EMIT changed();
}

protocols::Prescription ProtocolEditor::prescription() const {
  protocols::Prescription p;
  p.id = id_->text().trimmed().toStdString();
  p.name = name_->text().trimmed().toStdString();
  p.notes = notes_->toPlainText().toStdString();
  p.ordering = mode_->currentIndex() == 0 ? protocols::Ordering::Sequential : protocols::Ordering::Simultaneous;
  if (p.ordering == protocols::Ordering::Sequential) p.order = orderFrom(order_->currentData());
  p.controller = controller_->currentData().toString().toStdString();
  p.observer = observer_->currentData().toString().toStdString();
  for (int j = 0; j < kJoints; ++j) {
    const JointInputs& in = joints_[static_cast<size_t>(j)];
    if (!in.box->isChecked()) continue;
    protocols::JointMotion m;
    m.min_rad = in.min->si();
    m.max_rad = in.max->si();
    if (in.pace->currentIndex() == 0)
      m.period_s = in.period->si();
    else
      m.peak_speed_radps = in.peak->si();
    p.joints[static_cast<size_t>(j)] = m;
  }
  p.repetitions = repetitions_->value();
  p.sets = sets_->value();
  p.rest_between_sets_s = rest_->si();
  if (progressive_->isChecked()) p.progressive = protocols::ProgressiveRange{start_fraction_->si(), cycles_->value()};
  for (int j = 0; j < kJoints; ++j) p.rest_pose_rad[j] = rest_pose_[static_cast<size_t>(j)]->si();
  for (const auto* r : {&ramp_in_, &ramp_out_}) {
    protocols::RampLimits& l = r == &ramp_in_ ? p.ramp_in : p.ramp_out;
    l.min_duration_s = r->min_duration->si();
    l.max_speed_radps = r->max_speed->si();
    l.max_accel_radps2 = r->max_accel->si();
  }
  return p;
}

}  // namespace ulel::app
