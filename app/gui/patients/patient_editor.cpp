#include "gui/patients/patient_editor.hpp"

#include <QComboBox>
#include <QDateTime>
#include <QFont>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStyle>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <functional>

#include "access/access_control.hpp"
#include "gui/patients/field_message.hpp"
#include "gui/station.hpp"
#include "patients/patient_identifier.hpp"
#include "text/error_text.hpp"
#include "text/joint_text.hpp"
#include "ulel/angles.hpp"
#include "ulel/session/spasm_detector.hpp"

namespace ulel::app {
namespace {

/// A number as the locale writes it; the C locale's form is accepted too ("1.75" under French).
std::optional<double> parseNumber(const QString& typed) {
  const QString t = typed.trimmed();
  bool ok = false;
  double v = QLocale().toDouble(t, &ok);
  if (!ok) v = QLocale::c().toDouble(t, &ok);
  if (!ok || !std::isfinite(v)) return std::nullopt;
  return v;
}

QString numberText(double v) { return QLocale().toString(v, 'g', 8); }

template <typename Enum>
void selectData(QComboBox* box, Enum value) {
  box->setCurrentIndex(std::max(0, box->findData(static_cast<int>(value))));
}

template <typename Enum>
Enum selectedData(const QComboBox* box) {
  return static_cast<Enum>(box->currentData().toInt());
}

}  // namespace

PatientEditor::PatientEditor(Station& station, QWidget* parent) : QWidget(parent), station_(station) {
  setObjectName(QStringLiteral("patientEditor"));
  buildForm();
  retranslate();
  showNone();
}

void PatientEditor::retranslate() {
  hint_->setText(tr("Select a patient in the list, or press \"New patient\"."));
  identifier_label_->setText(tr("&ID"));
  identifier_->setPlaceholderText(tr("e.g. hospital number; unique, not case-sensitive"));
  name_label_->setText(tr("&Name"));
  birth_date_label_->setText(tr("&Birth date"));
  birth_date_->setPlaceholderText(tr("YYYY-MM-DD (optional)"));
  sex_label_->setText(tr("Se&x"));
  const std::array<QString, 4> sexes{tr("unspecified"), tr("female"), tr("male"), tr("other")};
  for (int i = 0; i < sex_->count(); ++i) sex_->setItemText(i, sexes[static_cast<std::size_t>(i)]);
  height_label_->setText(tr("&Height (m)"));
  height_->setPlaceholderText(tr("optional, e.g. %1").arg(QLocale().toString(1.72, 'f', 2)));
  mass_label_->setText(tr("&Mass (kg)"));
  mass_->setPlaceholderText(tr("optional, e.g. %1").arg(QLocale().toString(70.5, 'f', 1)));
  side_label_->setText(tr("Affected si&de"));
  const std::array<QString, 4> sides{tr("none"), tr("left"), tr("right"), tr("both")};
  for (int i = 0; i < side_->count(); ++i) side_->setItemText(i, sides[static_cast<std::size_t>(i)]);
  ranges_heading_->setText(
      tr("Prescribed range of motion, degrees (flexion positive; leave both empty for no prescription)"));
  for (int j = 0; j < kJoints; ++j) {
    RangeRow& r = ranges_[static_cast<std::size_t>(j)];
    QString joint = jointLabel(j);
    if (!joint.isEmpty()) joint[0] = joint[0].toUpper();
    r.label->setText(tr("%1 (°)").arg(joint));
    r.to->setText(tr("to"));
    r.min_deg->setPlaceholderText(tr("minimum"));
    r.max_deg->setPlaceholderText(tr("maximum"));
    r.min_deg->setAccessibleName(tr("%1 minimum, degrees").arg(jointLabel(j)));
    r.max_deg->setAccessibleName(tr("%1 maximum, degrees").arg(jointLabel(j)));
  }
  spasm_label_->setText(tr("&Spasm sensitivity"));
  const std::array<QString, 3> levels{tr("low"), tr("medium"), tr("high")};
  for (int i = 0; i < spasm_->count(); ++i) spasm_->setItemText(i, levels[static_cast<std::size_t>(i)]);
  updateSpasmHint();
  notes_label_->setText(tr("N&otes"));
  save_->setText(tr("Save"));
  discard_->setText(tr("Discard changes"));
  archive_->setText(tr("Archive"));
  archive_->setToolTip(
      tr("Hide the patient from the list and refuse new sessions; every recorded session stays in "
         "the reports. Nothing is deleted; Restore undoes it."));
  restore_->setText(tr("Restore"));
  restore_->setToolTip(tr("Make the archived patient active again"));
  if (mode_ == Mode::New) heading_->setText(tr("New patient"));
  if (mode_ == Mode::Edit) heading_->setText(tr("Patient %1").arg(QString::fromStdString(loaded_.identifier)));
  setArchiveButtons();
}

void PatientEditor::updateSpasmHint() {
  const Vec3 t = session::spasmThresholds_Nm(selectedData<session::SpasmSensitivity>(spasm_));
  spasm_hint_->setText(
      tr("A session pauses on a spasm above %1 / %2 / %3 N·m (shoulder / elbow / wrist).")
          .arg(QLocale().toString(t[0], 'f', 1), QLocale().toString(t[1], 'f', 1), QLocale().toString(t[2], 'f', 1)));
}

void PatientEditor::showNone() {
  mode_ = Mode::None;
  id_.reset();
  clearMessages();
  status_->clear();
  form_->setVisible(false);
  hint_->setVisible(true);
}

void PatientEditor::startNew() {
  mode_ = Mode::New;
  id_.reset();
  archived_at_.reset();
  loaded_ = PatientData{};
  fill(loaded_);
  clearMessages();
  status_->clear();
  retranslate();
  hint_->setVisible(false);
  form_->setVisible(true);
  identifier_->setFocus();
}

void PatientEditor::showPatient(std::int64_t id) {
  clearMessages();
  status_->clear();
  try {
    const auto& actor = station_.actor();
    if (!actor) return;
    const PatientRecord p = station_.services().patients().get(*actor, id);
    mode_ = Mode::Edit;
    id_ = id;
    loaded_ = p.data;
    archived_at_ = p.archived_at;
    fill(loaded_);
  } catch (const AccessError& e) {
    showNone();
    hint_->setText(e.text());
    return;
  } catch (const DatabaseError& e) {
    showNone();
    hint_->setText(errorText(e));
    return;
  }
  retranslate();
  hint_->setVisible(false);
  form_->setVisible(true);
}

void PatientEditor::fill(const PatientData& d) {
  loaded_text_.clear();
  const auto setNumber = [this](QLineEdit* e, std::optional<double> v) {
    e->setText(v ? numberText(*v) : QString());
    loaded_text_[e] = e->text();
  };
  identifier_->setText(QString::fromStdString(d.identifier));
  name_->setText(QString::fromStdString(d.name));
  birth_date_->setText(d.birth_date ? QString::fromStdString(*d.birth_date) : QString());
  selectData(sex_, d.sex);
  setNumber(height_, d.height_m);
  setNumber(mass_, d.mass_kg);
  selectData(side_, d.affected_side);
  for (int j = 0; j < kJoints; ++j) {
    const auto& r = d.prescribed_range[static_cast<std::size_t>(j)];
    setNumber(ranges_[static_cast<std::size_t>(j)].min_deg, r ? std::optional(radToDeg(r->min_rad)) : std::nullopt);
    setNumber(ranges_[static_cast<std::size_t>(j)].max_deg, r ? std::optional(radToDeg(r->max_rad)) : std::nullopt);
  }
  selectData(spasm_, d.spasm_sensitivity);
  notes_->setPlainText(QString::fromStdString(d.notes));
  loaded_snapshot_ = formSnapshot();
}

QString PatientEditor::formSnapshot() const {
  // The combos by their data: a language switch changes their texts, not the form.
  QStringList parts{identifier_->text(),
                    name_->text(),
                    birth_date_->text(),
                    sex_->currentData().toString(),
                    height_->text(),
                    mass_->text(),
                    side_->currentData().toString(),
                    spasm_->currentData().toString(),
                    notes_->toPlainText()};
  for (const RangeRow& r : ranges_) parts << r.min_deg->text() << r.max_deg->text();
  return parts.join(QChar(0x1f));
}

QString PatientEditor::shownIdentifier() const {
  return mode_ == Mode::Edit ? QString::fromStdString(loaded_.identifier) : identifier_->text().trimmed();
}

bool PatientEditor::hasUnsavedChanges() const { return mode_ != Mode::None && formSnapshot() != loaded_snapshot_; }

std::optional<PatientData> PatientEditor::readForm() {
  PatientData d = loaded_;
  bool ok = true;
  // A number field: empty is "not given"; untouched keeps the stored value exactly.
  const auto number = [&](QLineEdit* e, PatientField field, std::optional<double> stored) -> std::optional<double> {
    const auto it = loaded_text_.find(e);
    if (it != loaded_text_.end() && it->second == e->text()) return stored;
    if (e->text().trimmed().isEmpty()) return std::nullopt;
    const auto v = parseNumber(e->text());
    if (!v) {
      messages_[field]->setMessage(tr("'%1' is not a number").arg(e->text().trimmed()));
      ok = false;
    }
    return v;
  };
  d.identifier = normalizePatientIdentifier(identifier_->text());
  d.name = name_->text().trimmed().toStdString();
  const QString born = birth_date_->text().trimmed();
  d.birth_date = born.isEmpty() ? std::nullopt : std::optional(born.toStdString());
  d.sex = selectedData<database::Sex>(sex_);
  d.height_m = number(height_, PatientField::Height, loaded_.height_m);
  d.mass_kg = number(mass_, PatientField::Mass, loaded_.mass_kg);
  d.affected_side = selectedData<database::AffectedSide>(side_);
  for (int j = 0; j < kJoints; ++j) {
    const RangeRow& r = ranges_[static_cast<std::size_t>(j)];
    const auto& stored = loaded_.prescribed_range[static_cast<std::size_t>(j)];
    const PatientField field = rangeField(j);
    const bool untouched = loaded_text_[r.min_deg] == r.min_deg->text() && loaded_text_[r.max_deg] == r.max_deg->text();
    if (untouched) {
      d.prescribed_range[static_cast<std::size_t>(j)] = stored;
      continue;
    }
    const bool min_empty = r.min_deg->text().trimmed().isEmpty();
    const bool max_empty = r.max_deg->text().trimmed().isEmpty();
    if (min_empty && max_empty) {
      d.prescribed_range[static_cast<std::size_t>(j)].reset();
      continue;
    }
    if (min_empty || max_empty) {
      messages_[field]->setMessage(tr("give both the minimum and the maximum, or leave both empty"));
      ok = false;
      continue;
    }
    const auto lo = parseNumber(r.min_deg->text());
    const auto hi = parseNumber(r.max_deg->text());
    if (!lo || !hi) {
      messages_[field]->setMessage(tr("'%1' is not a number").arg((!lo ? r.min_deg : r.max_deg)->text().trimmed()));
      ok = false;
      continue;
    }
    d.prescribed_range[static_cast<std::size_t>(j)] = JointRange{degToRad(*lo), degToRad(*hi)};
  }
  d.spasm_sensitivity = selectedData<session::SpasmSensitivity>(spasm_);
  d.notes = notes_->toPlainText().toStdString();
  if (!ok) return std::nullopt;
  return d;
}

void PatientEditor::clearMessages() {
  for (auto& [field, message] : messages_) message->clear();
  form_message_->clear();
}

void PatientEditor::showError(const CodedError& error) {
  const auto field = fieldOfError(error);
  FieldMessage* where = field && messages_.count(*field) != 0 ? messages_[*field] : form_message_;
  where->setMessage(errorText(error));
  if (field == PatientField::Identifier) identifier_->setFocus();
  if (field == PatientField::Name) name_->setFocus();
  if (field == PatientField::BirthDate) birth_date_->setFocus();
  if (field == PatientField::Height) height_->setFocus();
  if (field == PatientField::Mass) mass_->setFocus();
  for (int j = 0; j < kJoints; ++j)
    if (field == rangeField(j)) ranges_[static_cast<std::size_t>(j)].min_deg->setFocus();
}

bool PatientEditor::save() {
  if (mode_ == Mode::None) return false;
  clearMessages();
  status_->clear();
  const auto& actor = station_.actor();
  if (!actor) return false;
  const std::optional<PatientData> form = readForm();
  if (!form) return false;
  QString done;
  try {
    PatientService& patients = station_.services().patients();
    if (mode_ == Mode::New) {
      const std::int64_t id = patients.add(*actor, *form);
      mode_ = Mode::Edit;
      id_ = id;
      done = tr("Patient %1 created.").arg(QString::fromStdString(form->identifier));
    } else {
      // Only what the therapist changed, applied to the record as it is stored now.
      std::vector<PatientField> changed_here;
      for (const std::string& name : changedPatientFields(loaded_, *form))
        if (const auto f = fieldOfChangeName(name)) changed_here.push_back(*f);
      const auto changed = patients.modify(*actor, *id_, [&](PatientData& d) {
        for (const PatientField f : changed_here) copyField(f, *form, d);
      });
      done = changed.empty() ? tr("Nothing changed.")
                             : tr("Saved (%n field(s) changed).", nullptr, static_cast<int>(changed.size()));
    }
  } catch (const AccessError& e) {
    form_message_->setMessage(QString::fromUtf8(e.what()));
    return false;
  } catch (const DatabaseError& e) {  // validation, duplicate identifier, storage: nothing was written
    showError(e);
    return false;
  }
  const std::int64_t id = *id_;
  showPatient(id);  // what is stored now, including another station's edits of other fields
  status_->setText(done);
  Q_EMIT patientChanged(id);
  return true;
}

void PatientEditor::discard() {
  if (mode_ == Mode::New) {
    showNone();
    Q_EMIT newDiscarded();
    return;
  }
  if (id_) showPatient(*id_);
}

void PatientEditor::setArchived(bool archive) {
  if (mode_ != Mode::Edit || !id_) return;
  const auto& actor = station_.actor();
  if (!actor) return;
  clearMessages();
  try {
    station_.services().patients().setArchived(*actor, *id_, archive);
  } catch (const AccessError& e) {
    form_message_->setMessage(QString::fromUtf8(e.what()));
    return;
  } catch (const DatabaseError& e) {  // already archived / restored elsewhere
    form_message_->setMessage(errorText(e));
    return;
  }
  const std::int64_t id = *id_;
  showPatient(id);
  status_->setText(archive ? tr("Patient archived: no new session can be started; its sessions stay in the reports.")
                           : tr("Patient restored."));
  Q_EMIT patientChanged(id);
}

void PatientEditor::setArchiveButtons() {
  const bool editing = mode_ == Mode::Edit;
  archive_->setVisible(editing && !archived_at_);
  restore_->setVisible(editing && archived_at_.has_value());
  archived_note_->setVisible(editing && archived_at_.has_value());
  if (archived_at_) {
    const QDateTime at = QDateTime::fromString(QString::fromStdString(*archived_at_), Qt::ISODateWithMs);
    archived_note_->setText(tr("Archived since %1: no new session can be started; its sessions stay in the reports.")
                                .arg(at.isValid() ? QLocale().toString(at.toLocalTime().date(), QLocale::ShortFormat)
                                                  : QString::fromStdString(*archived_at_)));
  }
}

}  // namespace ulel::app
