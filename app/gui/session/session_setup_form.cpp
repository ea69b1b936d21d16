#include "gui/session/session_page.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QStyle>
#include <QTableWidget>

#include "gui/session/robot_precheck.hpp"
#include "session/session_choices.hpp"

namespace ulel::app {

void SessionPage::reloadChoices() {
  const QSignalBlocker bp(patient_), bq(protocol_);
  const QString protocol = protocol_->currentData().toString();
  patient_->clear();
  protocol_->clear();
  if (!station().actor()) return;  // logged off: nothing to offer
  try {
    for (const auto& p : patientChoices(station().database(), *station().actor()))
      patient_->addItem(
          QStringLiteral("%1 — %2").arg(QString::fromStdString(p.identifier), QString::fromStdString(p.name)),
          QVariant::fromValue<qlonglong>(p.id));
    for (const auto& p : protocolChoices(station().database(), *station().actor()))
      protocol_->addItem(QStringLiteral("%1 — %2").arg(QString::fromStdString(p.id), QString::fromStdString(p.name)),
                         QString::fromStdString(p.id));
  } catch (const std::exception& e) {
    message_ = tr("The patients and protocols could not be read: %1").arg(QString::fromStdString(e.what()));
  }
  if (station().currentPatient()) {
    const int i = patient_->findData(QVariant::fromValue<qlonglong>(*station().currentPatient()));
    if (i >= 0) patient_->setCurrentIndex(i);
  }
  const int i = protocol_->findData(protocol);
  if (i >= 0) protocol_->setCurrentIndex(i);
}

SessionRequest SessionPage::request(QString* robot_error) const {
  SessionRequest r;
  const QVariant pid = patient_->currentData();
  if (pid.isValid() && station().actor()) {
    try {
      // Gone since the list was read: none, and the pre-check says "choose a patient".
      r.patient_identifier =
          patientIdentifierOf(station().database(), *station().actor(), pid.toLongLong()).value_or(std::string());
    } catch (const std::exception&) {
      // unreadable: the same
    }
  }
  r.protocol_id = protocol_->currentData().toString().toStdString();
  r.clock = clock_;
  if (robotChosen()) {
    // The station's robot, as the CLI's `session run --backend can` makes it from its options.
    try {
      applyCanBackendChoice(robotChoice(robotSettings()), r);
      auto& can = std::get<CanRobotBackend>(r.backend);
      can.open_bus = robot_bus_;
      can.drives_on_sync_clock = robot_sync_clock_;
      can.confirm_reference_pose = robot_reference_->isChecked();
      return r;
    } catch (const std::exception&) {
      if (robot_error != nullptr) *robot_error = sessionErrorText(std::current_exception());
      r.device.reset();
    }
  }
  SimulatedArmBackend arm;
  // The subject: a fixed entry's key, or what the therapist typed (H,M).
  const int si = subject_->findText(subject_->currentText());
  const QString key = si >= 0 ? subject_->itemData(si).toString() : subject_->currentText().trimmed();
  if (!key.isEmpty()) arm.subject = key.toStdString();
  arm.spasticity_gain_Nmsprad = spasticity_->value();
  r.backend = arm;
  return r;
}

void SessionPage::markField(SessionField field) {
  // The simulated arm's rows, the robot's choice, the patient or the protocol box: a red frame until the
  // next pre-check.
  QWidget* marked = nullptr;
  switch (field) {
    case SessionField::Patient:
      marked = patient_;
      break;
    case SessionField::Protocol:
      marked = protocol_;
      break;
    case SessionField::Subject:
      marked = subject_;
      break;
    case SessionField::Spasticity:
      marked = spasticity_;
      break;
    case SessionField::Interface:
    case SessionField::Period:
    case SessionField::DeviceConfig:
    case SessionField::Backend:
      marked = backend_;
      break;
    default:
      break;
  }
  for (QWidget* w : std::initializer_list<QWidget*>{patient_, protocol_, backend_, subject_, spasticity_}) {
    w->setProperty("invalid", w == marked);
    w->setStyleSheet(w == marked ? QStringLiteral("border: 2px solid #c62828;") : QString());
  }
}

void SessionPage::setFormEnabled(bool enabled) {
  // While a session runs the form is fixed: its place goes to the controls and the alarms.
  setup_box_->setVisible(enabled);
  precheck_box_->setVisible(enabled);
  for (QWidget* w : std::initializer_list<QWidget*>{patient_, protocol_, backend_, subject_, spasticity_, spasms_})
    w->setEnabled(enabled);
  showBackendRows();
}

}  // namespace ulel::app
