#include "gui/shell/settings_page.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include "gui/page_widgets.hpp"
#include "gui/session/robot_precheck.hpp"
#include "gui/shell/station_worker.hpp"
#include "gui/station.hpp"
#include "session/session_request_error.hpp"
#include "text/error_text.hpp"
#include "ulel/hardware/can_device_config_file.hpp"

namespace ulel::app {

namespace {
constexpr int kControlHeight_px = 40;

/// Sets the text of the label of `field`'s row in `form`.
void setRowLabel(const QFormLayout* form, QWidget* field, const QString& text) {
  if (auto* label = qobject_cast<QLabel*>(form->labelForField(field))) label->setText(text);
}
}  // namespace

SettingsPage::SettingsPage(Station& station, QWidget* parent) : StationPage(station, parent) {
  setObjectName(QStringLiteral("settings"));
  auto* layout = new QVBoxLayout(this);
  heading_ = makePageHeading(this);
  auto* form_box = new QWidget(this);
  form_box->setMaximumWidth(900);  // readable line lengths on a wide screen
  form_ = new QFormLayout(form_box);
  form_->setContentsMargins(0, 0, 0, 0);
  language_ = new QComboBox(this);
  language_->setObjectName(QStringLiteral("languageCombo"));
  language_->setMinimumHeight(kControlHeight_px);
  // Each language in its own name (a French speaker finds "Français" in an English UI).
  language_->addItem(QStringLiteral("English"), QStringLiteral("en"));
  language_->addItem(QStringLiteral("Français"), QStringLiteral("fr"));
  logoff_ = new QSpinBox(this);
  logoff_->setObjectName(QStringLiteral("autoLogoffSpin"));
  logoff_->setRange(1, 240);
  logoff_->setMinimumHeight(kControlHeight_px);
  rate_ = new QComboBox(this);
  rate_->setObjectName(QStringLiteral("recordingRateCombo"));
  rate_->setMinimumHeight(kControlHeight_px);
  rate_->addItem(QString(), 100);
  rate_->addItem(QString(), 1000);
  units_ = new QLabel(this);
  units_->setObjectName(QStringLiteral("unitsLabel"));
  units_->setWordWrap(true);
  form_->addRow(new QLabel(form_box), language_);
  form_->addRow(new QLabel(form_box), logoff_);
  form_->addRow(new QLabel(form_box), rate_);
  form_->addRow(new QLabel(form_box), units_);
  note_ = new QLabel(this);
  note_->setWordWrap(true);

  // The clinic's identity: the reports' header (the database's, for every front end).
  clinic_box_ = new QGroupBox(this);
  clinic_box_->setObjectName(QStringLiteral("clinicBox"));
  clinic_box_->setMaximumWidth(900);
  clinic_form_ = new QFormLayout(clinic_box_);
  clinic_name_ = new QLineEdit(clinic_box_);
  clinic_name_->setObjectName(QStringLiteral("clinicNameEdit"));
  clinic_name_->setMinimumHeight(kControlHeight_px);
  clinic_name_->setMaxLength(static_cast<int>(kMaxClinicNameCharacters) + 20);  // the rule says too long
  clinic_contact_ = new QLineEdit(clinic_box_);
  clinic_contact_->setObjectName(QStringLiteral("clinicContactEdit"));
  clinic_contact_->setMinimumHeight(kControlHeight_px);
  clinic_contact_->setMaxLength(static_cast<int>(kMaxClinicContactCharacters) + 20);
  auto* save_row =
      makeSaveRow(clinic_save_, clinic_box_, QStringLiteral("clinicSaveButton"), QStringLiteral("clinicStatus"));
  clinic_form_->addRow(new QLabel(clinic_box_), clinic_name_);
  clinic_form_->addRow(new QLabel(clinic_box_), clinic_contact_);
  clinic_form_->addRow(save_row);

  // The station's robot: what the Run-session screen offers besides the simulated arm.
  robot_box_ = new QGroupBox(this);
  robot_box_->setObjectName(QStringLiteral("robotBox"));
  robot_box_->setMaximumWidth(900);
  robot_form_ = new QFormLayout(robot_box_);
  robot_kind_ = new QComboBox(robot_box_);
  robot_kind_->setObjectName(QStringLiteral("robotBackendCombo"));
  robot_kind_->addItem(QString(), QString::fromUtf8(session::toString(session::BackendKind::Sim)));
  robot_kind_->addItem(QString(), QString::fromUtf8(session::toString(session::BackendKind::Canopen)));
  robot_interface_ = new QLineEdit(robot_box_);
  robot_interface_->setObjectName(QStringLiteral("robotInterfaceEdit"));
  robot_device_ = new QLineEdit(robot_box_);
  robot_device_->setObjectName(QStringLiteral("robotDeviceConfigEdit"));
  robot_period_ = new QComboBox(robot_box_);
  robot_period_->setObjectName(QStringLiteral("robotPeriodCombo"));
  robot_period_->addItem(QString(), 0);
  for (int ms : hardware::kCanPeriodsMs) robot_period_->addItem(QString(), ms);
  for (QWidget* w : std::initializer_list<QWidget*>{robot_kind_, robot_interface_, robot_device_, robot_period_})
    w->setMinimumHeight(kControlHeight_px);
  auto* robot_save_row =
      makeSaveRow(robot_save_, robot_box_, QStringLiteral("robotSaveButton"), QStringLiteral("robotStatus"));
  robot_worker_ = new StationWorker(station.databasePath(), PasswordCost::Interactive, this);
  robot_form_->addRow(new QLabel(robot_box_), robot_kind_);
  robot_form_->addRow(new QLabel(robot_box_), robot_interface_);
  robot_form_->addRow(new QLabel(robot_box_), robot_device_);
  robot_form_->addRow(new QLabel(robot_box_), robot_period_);
  robot_form_->addRow(robot_save_row);

  layout->addWidget(heading_);
  layout->addWidget(form_box);
  layout->addWidget(note_);
  layout->addWidget(clinic_box_);
  layout->addWidget(robot_box_);
  layout->addStretch(1);

  connect(language_, &QComboBox::currentIndexChanged, this, &SettingsPage::apply);
  connect(logoff_, &QSpinBox::valueChanged, this, &SettingsPage::apply);
  connect(rate_, &QComboBox::currentIndexChanged, this, &SettingsPage::apply);
  connect(&station, &Station::settingsChanged, this, &SettingsPage::load);
  connect(&station, &Station::actorChanged, this, &SettingsPage::loadClinic);
  connect(clinic_save_.button, &QPushButton::clicked, this, &SettingsPage::saveClinic);
  for (QLineEdit* e : {clinic_name_, clinic_contact_})
    connect(e, &QLineEdit::returnPressed, this, &SettingsPage::saveClinic);
  connect(robot_kind_, &QComboBox::currentIndexChanged, this, [this](int) { showRobotFields(); });
  connect(robot_save_.button, &QPushButton::clicked, this, &SettingsPage::saveRobot);
  connect(&station, &Station::actorChanged, this, &SettingsPage::loadRobot);
  connect(&station, &Station::activeSessionChanged, this, [this](bool) { loadRobot(); });
  load();
  loadClinic();
  loadRobot();
}

QHBoxLayout* SettingsPage::makeSaveRow(SaveRow& row, QWidget* box, const QString& button_name,
                                       const QString& status_name) {
  row.button = new QPushButton(box);
  row.button->setObjectName(button_name);
  row.button->setMinimumHeight(kControlHeight_px);
  row.status = new QLabel(box);
  row.status->setObjectName(status_name);
  row.status->setWordWrap(true);
  auto* layout = new QHBoxLayout();
  layout->addWidget(row.button);
  layout->addWidget(row.status, 1);
  return layout;
}

QString SettingsPage::title() const { return tr("Settings"); }

void SettingsPage::retranslate() {
  heading_->setText(tr("Settings"));
  setRowLabel(form_, language_, tr("Language"));
  setRowLabel(form_, logoff_, tr("Automatic log-off after inactivity"));
  logoff_->setSuffix(tr(" min"));
  setRowLabel(form_, rate_, tr("Recording rate of the stored series"));
  rate_->setItemText(0, tr("100 Hz (every 10th control cycle)"));
  rate_->setItemText(1, tr("1000 Hz (every control cycle, lossless)"));
  setRowLabel(form_, units_, tr("Units"));
  units_->setText(
      tr("Angles in degrees (°), speeds in degrees per second (°/s), torques in N·m. "
         "Fixed: the station computes in SI units and always shows degrees."));
  note_->setText(
      tr("Changes apply at once and are kept for your user account on this computer. "
         "The log-off never happens while a session runs."));
  clinic_box_->setTitle(tr("Clinic (the header of every progress report)"));
  setRowLabel(clinic_form_, clinic_name_, tr("Clinic name"));
  setRowLabel(clinic_form_, clinic_contact_, tr("Address and phone"));
  clinic_name_->setPlaceholderText(tr("e.g. Rehabilitation Centre Saint-Jacques"));
  clinic_contact_->setPlaceholderText(tr("one line, e.g. 12 rue des Lilas, Lyon · 04 72 00 00 00"));
  clinic_save_.button->setText(tr("Save clinic"));
  if (!clinic_save_.error)
    clinic_save_.status->setText(mayEditClinic() ? tr("Kept in the station's database: the PDF reports of every user, "
                                                      "and of 'ulel report --pdf', show it.")
                                                 : tr("Only an administrator can change the clinic."));
  robot_box_->setTitle(tr("Robot of this station"));
  setRowLabel(robot_form_, robot_kind_, tr("Robot"));
  robot_kind_->setItemText(0, tr("Simulated arm only (no real robot)"));
  robot_kind_->setItemText(1, tr("CANopen drives on a CAN interface"));
  setRowLabel(robot_form_, robot_interface_, tr("CAN interface"));
  robot_interface_->setPlaceholderText(tr("e.g. can0 (empty: the device file's, else can0)"));
  setRowLabel(robot_form_, robot_device_, tr("Device configuration file"));
  robot_device_->setPlaceholderText(tr("e.g. /etc/ulel/device-config.json (empty: the built-in default)"));
  setRowLabel(robot_form_, robot_period_, tr("Control period"));
  robot_period_->setItemText(0, tr("The device file's (else 1 ms)"));
  for (int i = 1; i < robot_period_->count(); ++i)
    robot_period_->setItemText(i, tr("%1 ms").arg(robot_period_->itemData(i).toInt()));
  robot_save_.button->setText(tr("Save robot"));
  if (!robot_save_.error) {
    robot_save_.status->setText(station().activeSession() != nullptr ? tr("Not while a session runs.")
                                : mayEditRobot()
                                    ? tr("Checked as a session uses it, then kept on this computer. The Run-session "
                                         "screen offers it and checks the drives before every session.")
                                    : tr("Only an administrator can change the station's robot."));
  }
}

void SettingsPage::tour(TourCamera& camera) {
  camera.shoot(objectName());
  if (!mayEditRobot()) return;
  robot_kind_->setCurrentIndex(1);
  robot_interface_->setText(QStringLiteral("can0"));
  robot_device_->setText(QStringLiteral("/etc/ulel/device-config.json"));
  robot_period_->setCurrentIndex(robot_period_->findData(1));
  camera.shoot(QStringLiteral("settings-robot"));
  loadRobot();  // as kept: nothing saved
}

bool SettingsPage::mayEditRobot() const {
  const auto& actor = station().actor();
  if (!actor || station().activeSession() != nullptr) return false;
  return actor->isSetupMode() || roleAllows(actor->account()->role, Permission::ManageDeviceConfig);
}

void SettingsPage::loadRobot() {
  const QSignalBlocker b1(robot_kind_), b2(robot_period_);
  const StationRobot& r = station().settings().robot;
  robot_kind_->setCurrentIndex(r.can ? 1 : 0);
  robot_interface_->setText(r.interface);
  robot_device_->setText(r.device_config);
  robot_period_->setCurrentIndex(std::max(0, robot_period_->findData(r.period_ms)));
  robot_save_.error = false;
  showRobotFields();
  retranslate();
}

void SettingsPage::showRobotFields() {
  const bool editable = mayEditRobot() && !robot_worker_->busy();
  const bool can = robot_kind_->currentIndex() == 1;
  robot_kind_->setEnabled(editable);
  for (QLineEdit* e : {robot_interface_, robot_device_}) e->setReadOnly(!editable);
  robot_period_->setEnabled(editable);
  for (QWidget* w : std::initializer_list<QWidget*>{robot_interface_, robot_device_, robot_period_})
    robot_form_->setRowVisible(w, can);
  robot_save_.button->setEnabled(editable);
}

void SettingsPage::saveRobot() {
  if (!mayEditRobot() || robot_worker_->busy()) return;
  StationRobot r;
  r.can = robot_kind_->currentIndex() == 1;
  if (!r.can) {
    robotSaved(r);
    return;
  }
  r.interface = robot_interface_->text().trimmed();
  r.device_config = robot_device_->text().trimmed();
  r.period_ms = robot_period_->currentData().toInt();
  // As a session will use it: the device file loads (the failing field named), the period is one of 1, 2, 5, 10 ms.
  // Saved by an administrator, the file is approved: every account that may run sessions may run them on it
  // (DeviceApprovalService::approveStationRobot; an edit of the file needs saving here again). The file is read
  // and the approval written on the worker (its own connection): the page answers meanwhile, its controls disabled.
  const Actor by = *station().actor();
  const CanBackendChoice choice = robotChoice(r);
  robot_save_.error = false;
  robot_save_.status->setText(tr("Checking the device file and saving…"));
  robot_worker_->run(
      [by, choice](StationServices& services) { (void)services.devices().approveStationRobot(by, choice); },
      [this, r](std::exception_ptr error) {
        if (error) {
          showRobotFields();
          robot_save_.error = true;
          robot_save_.status->setText(tr("Not saved: %1").arg(robotSaveError(error)));
          return;
        }
        robotSaved(r);
      });
  showRobotFields();
}

QString SettingsPage::robotSaveError(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const SessionRequestError& e) {  // the device file does not load, the period is not allowed
    return e.text();
  } catch (const AccessError& e) {  // no longer an administrator
    return e.text();
  } catch (const CodedError& e) {  // the approval could not be stored
    return errorText(e);
  } catch (const std::exception& e) {
    return QString::fromStdString(e.what());
  } catch (...) {
    return tr("unexpected error");
  }
}

void SettingsPage::robotSaved(const StationRobot& r) {
  StationSettings s = station().settings();
  s.robot = r;
  station().setSettings(s);
  robot_save_.error = false;
  retranslate();
  showRobotFields();
  if (r.can && !r.device_config.isEmpty()) {
    robot_save_.status->setText(
        tr("Saved: %1. The device file is approved: therapists may run sessions on it. After any "
           "change to the file, save it here again.")
            .arg(robotDescription(r)));
  } else {
    robot_save_.status->setText(r.can ? tr("Saved: %1.").arg(robotDescription(r))
                                      : tr("Saved: sessions on this station run on the simulated arm only."));
  }
}

bool SettingsPage::mayEditClinic() const {
  const auto& actor = station().actor();
  if (!actor) return false;
  return actor->isSetupMode() || roleAllows(actor->account()->role, Permission::ManageClinic);
}

void SettingsPage::loadClinic() {
  std::optional<StoredClinicIdentity> stored;
  if (const auto& actor = station().actor()) {
    try {
      stored = station().services().reports().clinic(*actor);
    } catch (const std::exception& e) {  // not readable: the fields stay empty
      qWarning("ulel gui: the clinic's identity could not be read: %s", e.what());
    }
  }
  clinic_name_->setText(stored ? QString::fromStdString(stored->identity.name) : QString());
  clinic_contact_->setText(stored ? QString::fromStdString(stored->identity.contact) : QString());
  const bool editable = mayEditClinic();
  clinic_name_->setReadOnly(!editable);
  clinic_contact_->setReadOnly(!editable);
  clinic_save_.button->setEnabled(editable);
  clinic_save_.error = false;
  retranslate();
}

void SettingsPage::saveClinic() {
  const auto& actor = station().actor();
  if (!actor || !mayEditClinic()) return;
  const ClinicIdentity identity{clinic_name_->text().toStdString(), clinic_contact_->text().toStdString()};
  try {
    station().services().reports().setClinic(*actor, [&](ClinicIdentity& c) { c = identity; });
    clinic_save_.error = false;
    retranslate();
    clinic_save_.status->setText(tr("Saved: the reports are headed “%1”.").arg(clinic_name_->text()));
  } catch (const AccessError& e) {
    clinic_save_.error = true;
    clinic_save_.status->setText(e.text());
  } catch (const DatabaseError& e) {
    clinic_save_.error = true;
    clinic_save_.status->setText(errorText(e));
  }
}

void SettingsPage::load() {
  const QSignalBlocker b1(language_), b2(logoff_), b3(rate_);
  const auto& s = station().settings();
  language_->setCurrentIndex(std::max(0, language_->findData(s.language)));
  logoff_->setValue(s.auto_logoff_min);
  rate_->setCurrentIndex(s.recording_rate_hz >= 1000 ? 1 : 0);
}

void SettingsPage::apply() {
  StationSettings s = station().settings();
  s.language = language_->currentData().toString();
  s.auto_logoff_min = logoff_->value();
  s.recording_rate_hz = rate_->currentData().toInt();
  station().setSettings(s);
}

}  // namespace ulel::app
