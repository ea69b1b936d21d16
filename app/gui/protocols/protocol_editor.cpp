#include "gui/protocols/protocol_editor.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QSpinBox>
#include <QStyle>
#include <QVBoxLayout>
#include <algorithm>

#include "gui/protocols/si_spin_box.hpp"
#include "text/enum_text.hpp"
#include "text/error_text.hpp"
#include "text/joint_text.hpp"
#include "ulel/angles.hpp"
#include "ulel/control/controller_kind.hpp"
#include "ulel/observe/observer_kind.hpp"

namespace ulel::app {
namespace {

using protocols::Joint;

constexpr double kShownMaxAngle_deg = 360.0;
constexpr double kShownMaxSpeed_degps = 10000.0;

QString capitalised(QString s) {
  if (!s.isEmpty()) s[0] = s[0].toUpper();
  return s;
}

/// A form that reflows: where a label and its field do not fit side by side, the field goes under its
/// label (narrow windows, longer French labels), so nothing is clipped.
QFormLayout* newForm(QWidget* box) {
  auto* form = new QFormLayout(box);
  form->setRowWrapPolicy(QFormLayout::WrapLongRows);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  return form;
}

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

QVariant orderData(const std::vector<Joint>& order) {
  QVariantList l;
  for (Joint j : order) l.append(static_cast<int>(j));
  return l;
}

std::vector<Joint> orderFrom(const QVariant& v) {
  std::vector<Joint> o;
  for (const QVariant& x : v.toList()) o.push_back(static_cast<Joint>(x.toInt()));
  return o;
}

QString orderText(const std::vector<Joint>& order) {
  QStringList names;
  for (Joint j : order) names << jointLabel(static_cast<int>(j));
  return names.join(QStringLiteral(" → "));
}

}  // namespace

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

void ProtocolEditor::showIssues(const std::vector<protocols::ValidationIssue>& refusals,
                                const std::vector<protocols::ValidationIssue>& warnings) {
  std::map<std::string, QStringList> refused, warned;
  QStringList general;
  const auto sort = [&](const std::vector<protocols::ValidationIssue>& issues, std::map<std::string, QStringList>& into,
                        const QString& general_prefix) {
    for (const auto& i : issues) {
      const QString text = errorText(i.code, i.params, i.message);
      if (fields_.count(i.field))
        into[i.field] << text;
      else
        general << general_prefix + text;
    }
  };
  sort(refusals, refused, tr("Refused: "));
  sort(warnings, warned, tr("For this patient: "));
  std::vector<QStringList> lines(field_uis_.size());
  std::vector<bool> is_refused(field_uis_.size(), false);
  for (const auto& [name, texts] : refused) {
    const size_t k = fields_.at(name);
    is_refused[k] = true;
    for (const QString& t : texts) lines[k] << t;
  }
  for (const auto& [name, texts] : warned)
    for (const QString& t : texts) lines[fields_.at(name)] << tr("For this patient: %1").arg(t);
  for (size_t k = 0; k < field_uis_.size(); ++k) {
    const Field& f = field_uis_[k];
    QWidget* line = f.message->parentWidget();
    if (lines[k].isEmpty()) {
      f.message->clear();
      line->hide();
      f.input->setStyleSheet(QString());
      f.input->setToolTip(QString());
      continue;
    }
    const QString text = lines[k].join(QLatin1Char('\n'));
    f.message->setText(text);
    f.message->setStyleSheet(is_refused[k] ? QStringLiteral("color: #b00020;") : QStringLiteral("color: #8a5300;"));
    const int px = style()->pixelMetric(QStyle::PM_SmallIconSize);
    line->findChild<QLabel*>(QStringLiteral("icon"))
        ->setPixmap(style()
                        ->standardIcon(is_refused[k] ? QStyle::SP_MessageBoxCritical : QStyle::SP_MessageBoxWarning)
                        .pixmap(px, px));
    line->show();
    // Only the input's own frame: a selector, so the mark does not spread to the input's children.
    f.input->setStyleSheet(
        QStringLiteral("#%1 { border: 2px solid %2; }")
            .arg(f.input->objectName(), is_refused[k] ? QStringLiteral("#b00020") : QStringLiteral("#c77700")));
    f.input->setToolTip(text);
  }
  general_issues_->setText(general.join(QLatin1Char('\n')));
  general_issues_->setVisible(!general.isEmpty());
}

QString ProtocolEditor::issueText(const std::string& field) const {
  const auto it = fields_.find(field);
  return it == fields_.end() ? QString() : field_uis_[it->second].message->text();
}

QWidget* ProtocolEditor::input(const std::string& field) const {
  const auto it = fields_.find(field);
  return it == fields_.end() ? nullptr : field_uis_[it->second].input;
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
