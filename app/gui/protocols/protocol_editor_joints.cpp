#include "gui/protocols/protocol_editor.hpp"

// The joints' rows (whether each moves, its turning points and its pace) and the sequential order's
// choices, which follow the moving joints.
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QStringList>
#include <algorithm>

#include "gui/protocols/protocol_editor_parts.hpp"
#include "gui/protocols/si_spin_box.hpp"
#include "text/joint_text.hpp"
#include "ulel/angles.hpp"

namespace ulel::app {
namespace {

using protocol_editor_parts::kShownMaxAngle_deg;
using protocol_editor_parts::kShownMaxSpeed_degps;
using protocol_editor_parts::newForm;
using protocol_editor_parts::orderData;
using protocol_editor_parts::orderFrom;
using protocol_editor_parts::orderText;
using protocols::Joint;

std::string jointField(int j, const char* leaf) {
  return std::string("joints.") + protocols::jointName(j) + "." + leaf;
}

/// Every order of the moving joints (their permutations), in lexicographic order of the indices.
std::vector<std::vector<Joint>> permutations(const std::vector<Joint>& moving) {
  std::vector<std::vector<Joint>> out;
  std::vector<int> idx;
  for (Joint j : moving) idx.push_back(static_cast<int>(j));
  std::sort(idx.begin(), idx.end());
  do {
    std::vector<Joint> o;
    for (int i : idx) o.push_back(static_cast<Joint>(i));
    out.push_back(o);
  } while (std::next_permutation(idx.begin(), idx.end()));
  return out;
}

}  // namespace

QVariant protocol_editor_parts::orderData(const std::vector<Joint>& order) {
  QVariantList l;
  for (Joint j : order) l.append(static_cast<int>(j));
  return l;
}

std::vector<Joint> protocol_editor_parts::orderFrom(const QVariant& v) {
  std::vector<Joint> o;
  for (const QVariant& x : v.toList()) o.push_back(static_cast<Joint>(x.toInt()));
  return o;
}

QString protocol_editor_parts::orderText(const std::vector<Joint>& order) {
  QStringList names;
  for (Joint j : order) names << jointLabel(static_cast<int>(j));
  return names.join(QStringLiteral(" → "));
}

QWidget* ProtocolEditor::buildJoint(int j) {
  JointInputs& in = joints_[static_cast<size_t>(j)];
  in.box = new QGroupBox(this);
  in.box->setCheckable(true);
  in.box->setObjectName(QStringLiteral("moves_") + jointKey(j));
  auto* form = newForm(in.box);
  const QString key = jointKey(j);
  in.min = new SiSpinBox(kDegPerRad, 1, -kShownMaxAngle_deg, kShownMaxAngle_deg, in.box);
  in.min->setObjectName(QStringLiteral("min_") + key);
  in.min->setSuffix(QStringLiteral(" °"));
  form->addRow(label(QT_TR_NOOP("Minimum")), withMessage(in.min, {jointField(j, "min_rad")}));
  in.max = new SiSpinBox(kDegPerRad, 1, -kShownMaxAngle_deg, kShownMaxAngle_deg, in.box);
  in.max->setObjectName(QStringLiteral("max_") + key);
  in.max->setSuffix(QStringLiteral(" °"));
  form->addRow(label(QT_TR_NOOP("Maximum")), withMessage(in.max, {jointField(j, "max_rad")}));
  auto* pace = new QWidget(in.box);
  pace->setObjectName(QStringLiteral("paceBox_") + key);
  pace->setAttribute(Qt::WA_StyledBackground);
  auto* h = new QHBoxLayout(pace);
  h->setContentsMargins(0, 0, 0, 0);
  in.pace = new QComboBox(pace);
  in.pace->setObjectName(QStringLiteral("pace_") + key);
  in.pace->addItem(QString(), QStringLiteral("period"));
  in.pace->addItem(QString(), QStringLiteral("peak_speed"));
  in.period = new SiSpinBox(1.0, 2, 0.0, 100000.0, pace);
  in.period->setObjectName(QStringLiteral("period_") + key);
  in.period->setSuffix(QStringLiteral(" s"));
  in.peak = new SiSpinBox(kDegPerRad, 2, 0.0, kShownMaxSpeed_degps, pace);
  in.peak->setObjectName(QStringLiteral("peak_") + key);
  in.peak->setSuffix(QStringLiteral(" °/s"));
  h->addWidget(in.pace);
  h->addWidget(in.period, 1);
  h->addWidget(in.peak, 1);
  form->addRow(label(QT_TR_NOOP("Pace")),
               withMessage(pace, {jointField(j, "period_s"), jointField(j, "peak_speed_radps")}));
  connect(in.pace, &QComboBox::currentIndexChanged, this, [this] { updateEnabled(); });
  connect(in.box, &QGroupBox::toggled, this, [this] {
    if (filling_) return;
    refillOrder(orderFrom(order_->currentData()));
    emitChanged();
  });
  return in.box;
}

void ProtocolEditor::refillOrder(const std::vector<Joint>& keep) {
  const bool was_filling = filling_;
  filling_ = true;
  std::vector<Joint> moving;
  for (int j = 0; j < kJoints; ++j)
    if (joints_[static_cast<size_t>(j)].box->isChecked()) moving.push_back(static_cast<Joint>(j));
  order_->clear();
  order_->addItem(tr("anatomical (shoulder, elbow, wrist)"), orderData({}));
  if (!moving.empty())
    for (const auto& o : permutations(moving)) order_->addItem(orderText(o), orderData(o));
  int at = 0;
  if (!keep.empty()) {
    at = order_->findData(orderData(keep));
    if (at < 0) {  // an order the moving joints do not make (validation says why): shown as it is
      order_->addItem(orderText(keep), orderData(keep));
      at = order_->count() - 1;
    }
  }
  order_->setCurrentIndex(at);
  filling_ = was_filling;
}

}  // namespace ulel::app
