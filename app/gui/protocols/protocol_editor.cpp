#include "gui/protocols/protocol_editor.hpp"

// The editor's layout: the general, sets, rest-pose and ramp sections, the inputs' message lines,
// enabling and translating them. The joints' rows and the order are in protocol_editor_joints.cpp, filling and
// reading the inputs in protocol_editor_prescription.cpp, the validation issues in protocol_editor_issues.cpp.
#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QSpinBox>
#include <QVBoxLayout>

#include "gui/protocols/protocol_editor_parts.hpp"
#include "gui/protocols/si_spin_box.hpp"
#include "text/enum_text.hpp"
#include "text/joint_text.hpp"
#include "ulel/angles.hpp"
#include "ulel/control/controller_kind.hpp"
#include "ulel/observe/observer_kind.hpp"

namespace ulel::app {
namespace {

using protocol_editor_parts::kShownMaxAngle_deg;
using protocol_editor_parts::kShownMaxSpeed_degps;
using protocol_editor_parts::newForm;
using protocol_editor_parts::orderFrom;
using protocol_editor_parts::orderText;

QString capitalised(QString s) {
  if (!s.isEmpty()) s[0] = s[0].toUpper();
  return s;
}

}  // namespace

QFormLayout* protocol_editor_parts::newForm(QWidget* box) {
  auto* form = new QFormLayout(box);
  form->setRowWrapPolicy(QFormLayout::WrapLongRows);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  return form;
}

ProtocolEditor::ProtocolEditor(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  general_issues_ = new QLabel(this);
  general_issues_->setObjectName(QStringLiteral("editorIssues"));
  general_issues_->setWordWrap(true);
  general_issues_->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
  general_issues_->hide();
  layout->addWidget(general_issues_);
  layout->addWidget(buildGeneral());
  for (int j = 0; j < kJoints; ++j) layout->addWidget(buildJoint(j));
  layout->addWidget(buildSets());
  layout->addWidget(buildPose());
  layout->addWidget(buildRamp(ramp_in_, "ramp_in"));
  layout->addWidget(buildRamp(ramp_out_, "ramp_out"));
  layout->addStretch(1);
  retranslate();
  setPrescription(protocols::Prescription{});
}

QLabel* ProtocolEditor::label(const char* source) {
  auto* l = new QLabel(this);
  labels_.emplace_back(l, source);
  return l;
}

QLabel* ProtocolEditor::hint(const char* source) {
  QLabel* l = label(source);
  l->setWordWrap(true);
  l->setObjectName(QStringLiteral("sectionHint"));
  return l;
}

QWidget* ProtocolEditor::withMessage(QWidget* input, const std::vector<std::string>& fields) {
  auto* box = new QWidget(this);
  auto* v = new QVBoxLayout(box);
  v->setContentsMargins(0, 0, 0, 0);
  v->setSpacing(2);
  v->addWidget(input);
  // The message line: an icon and the text (not colour alone), hidden while the field is fine.
  auto* line = new QWidget(box);
  auto* lh = new QHBoxLayout(line);
  lh->setContentsMargins(0, 0, 0, 0);
  auto* icon = new QLabel(line);
  icon->setObjectName(QStringLiteral("icon"));
  lh->addWidget(icon, 0, Qt::AlignTop);
  auto* message = new QLabel(line);
  message->setWordWrap(true);
  lh->addWidget(message, 1);
  line->hide();
  v->addWidget(line);
  message->setObjectName(QStringLiteral("issue:") + QString::fromStdString(fields.front()));
  field_uis_.push_back(Field{input, message});
  for (const auto& f : fields) fields_[f] = field_uis_.size() - 1;
  connectChanges(input);
  return box;
}

void ProtocolEditor::connectChanges(QWidget* w) {
  const auto changedSlot = [this] { emitChanged(); };
  if (auto* e = qobject_cast<QLineEdit*>(w)) connect(e, &QLineEdit::textChanged, this, changedSlot);
  if (auto* t = qobject_cast<QPlainTextEdit*>(w)) connect(t, &QPlainTextEdit::textChanged, this, changedSlot);
  if (auto* c = qobject_cast<QComboBox*>(w)) connect(c, &QComboBox::currentIndexChanged, this, changedSlot);
  if (auto* s = qobject_cast<QSpinBox*>(w)) connect(s, &QSpinBox::valueChanged, this, changedSlot);
  if (auto* d = qobject_cast<QDoubleSpinBox*>(w)) connect(d, &QDoubleSpinBox::valueChanged, this, changedSlot);
  for (QObject* child : w->children())  // compound inputs (pace, rest pose)
    if (auto* cw = qobject_cast<QWidget*>(child); cw && cw->parent() == w) connectChanges(cw);
}

QWidget* ProtocolEditor::buildGeneral() {
  auto* box = new QGroupBox(this);
  sections_.push_back(box);
  box->setProperty("source", QT_TR_NOOP("Protocol"));
  auto* form = newForm(box);
  id_ = new QLineEdit(box);
  id_->setObjectName(QStringLiteral("protocolId"));
  form->addRow(label(QT_TR_NOOP("Identifier")), withMessage(id_, {"id"}));
  name_ = new QLineEdit(box);
  name_->setObjectName(QStringLiteral("protocolName"));
  form->addRow(label(QT_TR_NOOP("Name")), withMessage(name_, {"name"}));
  notes_ = new QPlainTextEdit(box);
  notes_->setObjectName(QStringLiteral("protocolNotes"));
  notes_->setFixedHeight(64);
  form->addRow(label(QT_TR_NOOP("Notes")), withMessage(notes_, {"notes"}));
  mode_ = new QComboBox(box);
  mode_->setObjectName(QStringLiteral("protocolMode"));
  mode_->addItem(QString(), QStringLiteral("sequential"));
  mode_->addItem(QString(), QStringLiteral("simultaneous"));
  form->addRow(label(QT_TR_NOOP("Mode")), withMessage(mode_, {"mode"}));
  order_ = new QComboBox(box);
  order_->setObjectName(QStringLiteral("protocolOrder"));
  form->addRow(label(QT_TR_NOOP("Order")), withMessage(order_, {"order"}));
  controller_ = new QComboBox(box);
  controller_->setObjectName(QStringLiteral("protocolController"));
  // The stable names (control::kControllers) are the items' data; the shown text is the translated
  // display name (retranslate()).
  for (const auto& c : control::kControllers)
    controller_->addItem(QString(), QString::fromLatin1(c.name.data(), static_cast<int>(c.name.size())));
  form->addRow(label(QT_TR_NOOP("Controller")), withMessage(controller_, {"controller"}));
  observer_ = new QComboBox(box);
  observer_->setObjectName(QStringLiteral("protocolObserver"));
  for (const auto& o : observe::kObservers)
    observer_->addItem(QString(), QString::fromLatin1(o.name.data(), static_cast<int>(o.name.size())));
  form->addRow(label(QT_TR_NOOP("Observer")), withMessage(observer_, {"observer"}));
  connect(mode_, &QComboBox::currentIndexChanged, this, [this] {
    mode_->setToolTip(mode_->itemData(mode_->currentIndex(), Qt::ToolTipRole).toString());
    updateEnabled();
  });
  return box;
}

QWidget* ProtocolEditor::buildSets() {
  auto* box = new QGroupBox(this);
  sections_.push_back(box);
  box->setProperty("source", QT_TR_NOOP("Sets and repetitions"));
  auto* form = newForm(box);
  repetitions_ = new QSpinBox(box);
  repetitions_->setObjectName(QStringLiteral("repetitions"));
  repetitions_->setRange(0, 1000000);
  form->addRow(label(QT_TR_NOOP("Repetitions per joint and set")), withMessage(repetitions_, {"repetitions"}));
  sets_ = new QSpinBox(box);
  sets_->setObjectName(QStringLiteral("sets"));
  sets_->setRange(0, 100000);
  form->addRow(label(QT_TR_NOOP("Sets")), withMessage(sets_, {"sets"}));
  rest_ = new SiSpinBox(1.0, 1, 0.0, 100000.0, box);
  rest_->setObjectName(QStringLiteral("restBetweenSets"));
  rest_->setSuffix(QStringLiteral(" s"));
  form->addRow(label(QT_TR_NOOP("Rest between sets")), withMessage(rest_, {"rest_between_sets_s"}));
  progressive_ = new QGroupBox(box);
  progressive_->setObjectName(QStringLiteral("progressive"));
  progressive_->setCheckable(true);
  progressive_->setProperty("source", QT_TR_NOOP("Progressive range (CPM)"));
  sections_.push_back(progressive_);
  auto* pf = newForm(progressive_);
  start_fraction_ = new SiSpinBox(100.0, 0, 0.0, 1000.0, progressive_);
  start_fraction_->setObjectName(QStringLiteral("startFraction"));
  start_fraction_->setSuffix(QStringLiteral(" %"));
  pf->addRow(label(QT_TR_NOOP("First excursion")), withMessage(start_fraction_, {"progressive_range.start_fraction"}));
  cycles_ = new QSpinBox(progressive_);
  cycles_->setObjectName(QStringLiteral("progressiveCycles"));
  cycles_->setRange(0, 1000000);
  pf->addRow(label(QT_TR_NOOP("Cycles to the full range")), withMessage(cycles_, {"progressive_range.cycles"}));
  connect(progressive_, &QGroupBox::toggled, this, [this] { emitChanged(); });
  form->addRow(progressive_);
  return box;
}

QWidget* ProtocolEditor::buildPose() {
  auto* box = new QGroupBox(this);
  sections_.push_back(box);
  box->setProperty("source", QT_TR_NOOP("Rest pose"));
  auto* form = newForm(box);
  form->addRow(hint(QT_TR_NOOP("The start and the end of the session; joints that do not move hold it.")));
  auto* pose = new QWidget(box);
  pose->setObjectName(QStringLiteral("restPose"));
  pose->setAttribute(Qt::WA_StyledBackground);
  auto* h = new QHBoxLayout(pose);
  h->setContentsMargins(0, 0, 0, 0);
  for (int j = 0; j < kJoints; ++j) {
    auto* s = new SiSpinBox(kDegPerRad, 1, -kShownMaxAngle_deg, kShownMaxAngle_deg, pose);
    s->setObjectName(QStringLiteral("restPose_") + jointKey(j));
    s->setSuffix(QStringLiteral(" °"));
    rest_pose_[static_cast<size_t>(j)] = s;
    h->addWidget(s);
  }
  form->addRow(label(QT_TR_NOOP("Shoulder, elbow, wrist")), withMessage(pose, {"rest_pose_rad"}));
  return box;
}

QWidget* ProtocolEditor::buildRamp(RampInputs& r, const std::string& name) {
  r.box = new QGroupBox(this);
  sections_.push_back(r.box);
  r.box->setProperty("source", name == "ramp_in" ? QT_TR_NOOP("Ramp-in") : QT_TR_NOOP("Ramp-out"));
  auto* form = newForm(r.box);
  form->addRow(hint(name == "ramp_in" ? QT_TR_NOOP("From where the arm is to the start of the exercise.")
                                      : QT_TR_NOOP("From the end of the exercise to the rest pose.")));
  const QString key = QString::fromStdString(name);
  r.min_duration = new SiSpinBox(1.0, 1, 0.0, 100000.0, r.box);
  r.min_duration->setObjectName(key + QStringLiteral("_minDuration"));
  r.min_duration->setSuffix(QStringLiteral(" s"));
  form->addRow(label(QT_TR_NOOP("Shortest duration")), withMessage(r.min_duration, {name + ".min_duration_s"}));
  r.max_speed = new SiSpinBox(kDegPerRad, 1, 0.0, kShownMaxSpeed_degps, r.box);
  r.max_speed->setObjectName(key + QStringLiteral("_maxSpeed"));
  r.max_speed->setSuffix(QStringLiteral(" °/s"));
  form->addRow(label(QT_TR_NOOP("Speed limit")), withMessage(r.max_speed, {name + ".max_speed_radps"}));
  r.max_accel = new SiSpinBox(kDegPerRad, 1, 0.0, 100000.0, r.box);
  r.max_accel->setObjectName(key + QStringLiteral("_maxAccel"));
  r.max_accel->setSuffix(QStringLiteral(" °/s²"));
  form->addRow(label(QT_TR_NOOP("Acceleration limit")), withMessage(r.max_accel, {name + ".max_accel_radps2"}));
  return r.box;
}

void ProtocolEditor::setEditable(bool editable) {
  editable_ = editable;
  updateEnabled();
}

void ProtocolEditor::updateEnabled() {
  const auto enable = [this](QWidget* w, bool on) { w->setEnabled(editable_ && on); };
  for (QWidget* w : std::initializer_list<QWidget*>{id_, name_, mode_, controller_, observer_, repetitions_, sets_,
                                                    rest_, progressive_, ramp_in_.box, ramp_out_.box})
    enable(w, true);
  notes_->setReadOnly(!editable_);
  enable(order_, mode_->currentIndex() == 0);
  for (auto& in : joints_) {
    enable(in.box, true);
    in.period->setVisible(in.pace->currentIndex() == 0);
    in.peak->setVisible(in.pace->currentIndex() == 1);
  }
  for (auto* s : rest_pose_) enable(s, true);
}

void ProtocolEditor::emitChanged() {
  if (!filling_) Q_EMIT changed();
}

void ProtocolEditor::retranslate() {
  for (auto& [l, source] : labels_) l->setText(tr(source));
  for (QGroupBox* b : sections_) b->setTitle(tr(b->property("source").toByteArray().constData()));
  for (int j = 0; j < kJoints; ++j) {
    JointInputs& in = joints_[static_cast<size_t>(j)];
    in.box->setTitle(tr("%1 moves").arg(capitalised(jointLabel(j))));
    in.box->setToolTip(tr("Unchecked: the joint does not move and holds its rest-pose angle"));
    in.pace->setItemText(0, tr("period"));
    in.pace->setItemText(1, tr("peak speed"));
  }
  // Controller and observer: the translated display name, and in the tooltip what it does and the
  // stable name a protocol file holds. A name the tables do not know is shown as it is.
  const auto nameItems = [this](QComboBox* c, QString (*title)(std::string_view),
                                QString (*description)(std::string_view)) {
    for (int i = 0; i < c->count(); ++i) {
      const std::string name = c->itemData(i).toString().toStdString();
      c->setItemText(i, title(name));
      const QString what = description(name);
      c->setItemData(i,
                     what.isEmpty() ? tr("Unknown name “%1”").arg(QString::fromStdString(name))
                                    : tr("%1 (in a protocol file: “%2”)").arg(what, QString::fromStdString(name)),
                     Qt::ToolTipRole);
    }
  };
  nameItems(controller_, &controllerTitle, &controllerDescription);
  nameItems(observer_, &observerTitle, &observerDescription);
  // Short item texts (the closed box shows them whole in a narrow column); what they mean in the
  // items' tooltips and the box's own.
  mode_->setItemText(0, tr("sequential"));
  mode_->setItemText(1, tr("simultaneous"));
  mode_->setItemData(0, tr("sequential (one joint at a time)"), Qt::ToolTipRole);
  mode_->setItemData(1, tr("simultaneous (all moving joints together)"), Qt::ToolTipRole);
  mode_->setToolTip(mode_->itemData(mode_->currentIndex(), Qt::ToolTipRole).toString());
  start_fraction_->setToolTip(tr("The first cycle's excursion, as a share of the prescribed one"));
  if (order_->count() > 0) {
    order_->setItemText(0, tr("anatomical (shoulder, elbow, wrist)"));
    for (int i = 1; i < order_->count(); ++i) order_->setItemText(i, orderText(orderFrom(order_->itemData(i))));
  }
}

}  // namespace ulel::app
