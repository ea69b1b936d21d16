#include "gui/session/session_page.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QListWidget>
#include <QLocale>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QStyle>
#include <QTableWidget>
#include <QThread>
#include <QTime>
#include <QVBoxLayout>
#include <QtConcurrent>
#include <cmath>

#include <sys/socket.h>
#include <unistd.h>

#include "cli/cli_support.hpp"
#include "gui/session/live_plot.hpp"
#include "gui/session/robot_precheck.hpp"
#include "gui/session/session_alarms.hpp"
#include "gui/session/session_progress.hpp"
#include "gui/shell/demo_clinic.hpp"
#include "gui/station.hpp"
#include "session/session_notes.hpp"
#include "session/session_setup.hpp"
#include "text/enum_text.hpp"
#include "text/error_text.hpp"
#include "text/event_text.hpp"
#include "text/joint_text.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/hardware/canopen_sim/failure_injection.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"
#include "ulel/session/command_rules.hpp"
#include "ulel/session/spasm_detector.hpp"
#include "ulel/sim/spasm_injection.hpp"

namespace ulel::app {

namespace {

constexpr int kTouchTarget_px = 56;  // >= 48 px: a gloved finger
using session::CommandRefusal;
using session::Phase;
using session::SessionCommand;

QPushButton* touchButton(QWidget* parent, const QString& name, QStyle::StandardPixmap icon) {
  auto* b = new QPushButton(parent);
  b->setObjectName(name);
  b->setIcon(parent->style()->standardIcon(icon));
  b->setIconSize(QSize(28, 28));
  b->setMinimumHeight(kTouchTarget_px);
  b->setMinimumWidth(96);
  return b;
}

QString refusalText(SessionCommand c, CommandRefusal r) {
  database::StoredEvent e;
  e.code = "command.refused";
  e.command = session::toString(c);
  e.refusal = session::toString(r);
  e.message = std::string("command refused: ") + session::toString(c) + " (" + session::describe(r) + ")";
  return eventText(e);
}

QString clock(double s) {
  const int total = static_cast<int>(std::lround(std::max(0.0, s)));
  return QStringLiteral("%1:%2").arg(total / 60).arg(total % 60, 2, 10, QLatin1Char('0'));
}

QIcon statusIcon(const QWidget* w, PreCheckItem::Status s) {
  switch (s) {
    case PreCheckItem::Status::Passed:
      return w->style()->standardIcon(QStyle::SP_DialogApplyButton);
    case PreCheckItem::Status::Failed:
      return w->style()->standardIcon(QStyle::SP_MessageBoxCritical);
    case PreCheckItem::Status::Pending:
      break;
  }
  return w->style()->standardIcon(QStyle::SP_BrowserReload);
}

}  // namespace

SessionPage::SessionPage(Station& st, QWidget* parent) : StationPage(st, parent) {
  setObjectName(QStringLiteral("sessionPage"));
  samples_.reserve(4096);  // the display tap's ring: one drain never exceeds it
  events_.reserve(512);

  // ---- Left: setup, pre-check, controls, status, alarms, timing, outcome (scrolls at 800 px) ----
  auto* left = new QWidget(this);
  auto* lv = new QVBoxLayout(left);
  lv->setContentsMargins(4, 4, 4, 4);
  lv->setSizeConstraint(QLayout::SetMinimumSize);  // never squeezed below the hints: it scrolls instead

  setup_box_ = new QGroupBox(left);
  auto* form = form_ = new QFormLayout(setup_box_);
  patient_ = new QComboBox(setup_box_);
  patient_->setObjectName(QStringLiteral("sessionPatient"));
  protocol_ = new QComboBox(setup_box_);
  protocol_->setObjectName(QStringLiteral("sessionProtocol"));
  backend_ = new QComboBox(setup_box_);
  backend_->setObjectName(QStringLiteral("sessionBackend"));
  backend_->addItem(QString(), QStringLiteral("sim"));  // the station's robot follows when set (reloadBackends)
  subject_ = new QComboBox(setup_box_);
  subject_->setObjectName(QStringLiteral("sessionSubject"));
  subject_->setEditable(true);  // also "H,M": height m, mass kg
  subject_->addItem(QString(), QString());
  subject_->addItem(QStringLiteral("A"), QStringLiteral("A"));
  subject_->addItem(QStringLiteral("B"), QStringLiteral("B"));
  subject_->addItem(QString(), QStringLiteral("none"));
  spasticity_ = new QDoubleSpinBox(setup_box_);
  spasticity_->setObjectName(QStringLiteral("sessionSpasticity"));
  spasticity_->setRange(0.0, 5.0);
  spasticity_->setDecimals(2);
  spasticity_->setSingleStep(0.1);
  spasms_ = new QLineEdit(setup_box_);
  spasms_->setObjectName(QStringLiteral("sessionSpasms"));
  patient_label_ = new QLabel(setup_box_);
  protocol_label_ = new QLabel(setup_box_);
  backend_label_ = new QLabel(setup_box_);
  subject_label_ = new QLabel(setup_box_);
  spasticity_label_ = new QLabel(setup_box_);
  spasms_label_ = new QLabel(setup_box_);
  for (QWidget* w : std::initializer_list<QWidget*>{patient_, protocol_, backend_, subject_, spasticity_, spasms_})
    w->setMinimumHeight(40);
  // The station's robot (read-only here: an admin sets it in the settings), its check and its progress.
  robot_label_ = new QLabel(setup_box_);
  auto* robot_box = new QWidget(setup_box_);
  robot_box->setObjectName(QStringLiteral("sessionRobotBox"));
  auto* rv = new QVBoxLayout(robot_box);
  rv->setContentsMargins(0, 0, 0, 0);
  robot_ = new QLabel(robot_box);
  robot_->setObjectName(QStringLiteral("sessionRobotDescription"));
  robot_->setWordWrap(true);
  robot_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  robot_check_ = touchButton(robot_box, QStringLiteral("sessionRobotCheck"), QStyle::SP_BrowserReload);
  robot_progress_ = new QProgressBar(robot_box);
  robot_progress_->setObjectName(QStringLiteral("sessionRobotProgress"));
  robot_progress_->setRange(0, 0);  // busy: the check reads the drives one after the other
  robot_progress_->setTextVisible(false);
  robot_progress_->setVisible(false);
  auto* rh = new QHBoxLayout();
  rh->addWidget(robot_check_);
  rh->addWidget(robot_progress_, 1);
  // Incremental encoders: drives not referenced since their power-on are referenced at Start, at the
  // reference pose the therapist confirms here (one session; robot_precheck.hpp referenceItem).
  robot_reference_ = new QCheckBox(robot_box);
  robot_reference_->setObjectName(QStringLiteral("sessionRobotConfirmReference"));
  robot_reference_->setMinimumHeight(48);
  rv->addWidget(robot_);
  rv->addLayout(rh);
  rv->addWidget(robot_reference_);
  form->addRow(patient_label_, patient_);
  form->addRow(protocol_label_, protocol_);
  form->addRow(backend_label_, backend_);
  form->addRow(robot_label_, robot_box);
  form->addRow(subject_label_, subject_);
  form->addRow(spasticity_label_, spasticity_);
  form->addRow(spasms_label_, spasms_);
  lv->addWidget(setup_box_);

  precheck_box_ = new QGroupBox(left);
  auto* pv = new QVBoxLayout(precheck_box_);
  precheck_list_ = new QListWidget(precheck_box_);
  precheck_list_->setObjectName(QStringLiteral("preCheckList"));
  precheck_list_->setWordWrap(true);
  precheck_list_->setSelectionMode(QAbstractItemView::NoSelection);
  precheck_list_->setMinimumHeight(120);
  precheck_list_->setMaximumHeight(170);
  pv->addWidget(precheck_list_);
  lv->addWidget(precheck_box_);

  auto* buttons = new QHBoxLayout();
  start_ = touchButton(left, QStringLiteral("sessionStart"), QStyle::SP_MediaPlay);
  pause_ = touchButton(left, QStringLiteral("sessionPause"), QStyle::SP_MediaPause);
  resume_ = touchButton(left, QStringLiteral("sessionResume"), QStyle::SP_MediaSeekForward);
  stop_ = touchButton(left, QStringLiteral("sessionStop"), QStyle::SP_MediaStop);
  for (QPushButton* b : {start_, pause_, resume_, stop_}) buttons->addWidget(b);
  lv->addLayout(buttons);
  estop_ = touchButton(left, QStringLiteral("sessionEmergencyStop"), QStyle::SP_BrowserStop);
  estop_->setMinimumHeight(64);
  estop_->setIconSize(QSize(32, 32));
  estop_->setStyleSheet(QStringLiteral(
      "QPushButton#sessionEmergencyStop { background: #c62828; color: white; font-weight: bold; font-size: 14pt;"
      " border: 3px solid #7f0000; border-radius: 8px; }"
      "QPushButton#sessionEmergencyStop:disabled { background: #e0e0e0; color: #757575; border-color: #bdbdbd; }"));
  lv->addWidget(estop_);

  auto* status = new QGridLayout();
  phase_ = new QLabel(left);
  phase_->setObjectName(QStringLiteral("sessionPhase"));
  QFont big = phase_->font();
  big.setBold(true);
  big.setPointSizeF(big.pointSizeF() * 1.2);
  phase_->setFont(big);
  set_rep_ = new QLabel(left);
  set_rep_->setObjectName(QStringLiteral("sessionSetRepetition"));
  time_left_ = new QLabel(left);
  time_left_->setObjectName(QStringLiteral("sessionTimeLeft"));
  status->addWidget(phase_, 0, 0, 1, 2);
  status->addWidget(set_rep_, 1, 0);
  status->addWidget(time_left_, 1, 1);
  message_label_ = new QLabel(left);
  message_label_->setObjectName(QStringLiteral("sessionMessage"));
  message_label_->setWordWrap(true);

  alarm_box_ = new QGroupBox(left);
  auto* av = new QVBoxLayout(alarm_box_);
  alarm_count_ = new QLabel(alarm_box_);
  alarm_count_->setObjectName(QStringLiteral("alarmCount"));
  alarms_ = new SessionAlarmModel(this);
  alarm_list_ = new QListView(alarm_box_);
  alarm_list_->setObjectName(QStringLiteral("alarmList"));
  alarm_list_->setModel(alarms_);
  alarm_list_->setWordWrap(true);
  alarm_list_->setIconSize(QSize(24, 24));
  alarm_list_->setMinimumHeight(110);
  alarm_list_->setStyleSheet(QStringLiteral("QListView::item { min-height: 40px; }"));
  auto* ab = new QHBoxLayout();
  acknowledge_ = touchButton(alarm_box_, QStringLiteral("acknowledgeAlarm"), QStyle::SP_DialogYesButton);
  acknowledge_all_ = touchButton(alarm_box_, QStringLiteral("acknowledgeAllAlarms"), QStyle::SP_DialogApplyButton);
  ab->addWidget(acknowledge_);
  ab->addWidget(acknowledge_all_);
  av->addWidget(alarm_count_);
  av->addWidget(alarm_list_);
  av->addLayout(ab);
  lv->addWidget(alarm_box_);

  timing_box_ = new QGroupBox(left);
  auto* tv = new QVBoxLayout(timing_box_);
  timing_ = new QLabel(timing_box_);
  timing_->setObjectName(QStringLiteral("timingStatistics"));
  timing_->setWordWrap(true);
  tv->addWidget(timing_);
  lv->addWidget(timing_box_);

  outcome_box_ = new QGroupBox(left);
  outcome_box_->setObjectName(QStringLiteral("sessionOutcomeBox"));
  auto* ov = new QVBoxLayout(outcome_box_);
  outcome_label_ = new QLabel(outcome_box_);
  outcome_label_->setObjectName(QStringLiteral("sessionOutcome"));
  outcome_label_->setWordWrap(true);
  outcome_table_ = new QTableWidget(kJoints, 4, outcome_box_);
  outcome_table_->setObjectName(QStringLiteral("outcomeTable"));
  outcome_table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  outcome_table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  outcome_table_->setMinimumHeight(120);
  outcome_table_->setMaximumHeight(140);
  ov->addWidget(outcome_label_);
  ov->addWidget(outcome_table_);
  // The therapist's note on the session that has just ended.
  note_label_ = new QLabel(outcome_box_);
  note_ = new QPlainTextEdit(outcome_box_);
  note_->setObjectName(QStringLiteral("sessionNoteEdit"));
  note_->setTabChangesFocus(true);
  note_->setMinimumHeight(64);
  note_->setMaximumHeight(96);
  note_label_->setBuddy(note_);
  note_save_ = touchButton(outcome_box_, QStringLiteral("sessionNoteSave"), QStyle::SP_DialogSaveButton);
  note_status_ = new QLabel(outcome_box_);
  note_status_->setObjectName(QStringLiteral("sessionNoteStatus"));
  note_status_->setWordWrap(true);
  auto* note_row = new QHBoxLayout();
  note_row->addWidget(note_, 1);
  auto* note_side = new QVBoxLayout();
  note_side->addWidget(note_save_);
  note_side->addWidget(note_status_, 1);
  note_row->addLayout(note_side);
  ov->addWidget(note_label_);
  ov->addLayout(note_row);
  connect(note_save_, &QPushButton::clicked, this, &SessionPage::saveNote);
  outcome_box_->setVisible(false);
  lv->addStretch(1);

  auto* scroll = new QScrollArea(this);
  scroll->setWidget(left);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(440);
  scroll->setMaximumWidth(520);

  plot_ = new LivePlot(this);
  plot_->setObjectName(QStringLiteral("livePlot"));
  auto* h = new QHBoxLayout(this);
  h->setContentsMargins(0, 0, 0, 0);
  h->addWidget(scroll);
  // Right: where the session is (always in view, above the plots), the outcome, the plots.
  auto* right = new QVBoxLayout();
  right->addLayout(status);
  right->addWidget(message_label_);
  right->addWidget(outcome_box_);
  right->addWidget(plot_, 1);
  h->addLayout(right, 1);

  connect(patient_, &QComboBox::currentIndexChanged, this, [this](int) {
    if (service_) return;
    const QVariant id = patient_->currentData();
    station().setCurrentPatient(id.isValid() ? std::optional<std::int64_t>(id.toLongLong()) : std::nullopt);
    runPreCheck();
  });
  connect(protocol_, &QComboBox::currentIndexChanged, this, [this](int) { runPreCheck(); });
  connect(backend_, &QComboBox::currentIndexChanged, this, [this](int) {
    showBackendRows();
    if (robotChosen() && !robot_report_ && !robot_check_running_) checkRobot();
    runPreCheck();
  });
  connect(robot_check_, &QPushButton::clicked, this, [this] { checkRobot(); });
  connect(robot_reference_, &QCheckBox::toggled, this, [this] { runPreCheck(); });
  connect(&st, &Station::settingsChanged, this, [this] {
    if (service_ || robotSettings() == robot_settings_) return;
    robot_report_.reset();  // another robot, or the same one differently configured
    reloadBackends();
    if (robotChosen()) checkRobot();
    runPreCheck();
  });
  connect(subject_, &QComboBox::currentTextChanged, this, [this](const QString&) { runPreCheck(); });
  connect(spasticity_, &QDoubleSpinBox::valueChanged, this, [this](double) { runPreCheck(); });
  connect(spasms_, &QLineEdit::textChanged, this, [this](const QString&) { runPreCheck(); });
  connect(start_, &QPushButton::clicked, this, [this] { startSession(); });
  connect(pause_, &QPushButton::clicked, this, [this] { command(SessionCommand::Pause); });
  connect(resume_, &QPushButton::clicked, this, [this] { command(SessionCommand::Resume); });
  connect(stop_, &QPushButton::clicked, this, [this] { command(SessionCommand::Stop); });
  connect(estop_, &QPushButton::clicked, this, [this] { command(SessionCommand::EmergencyStop); });
  connect(acknowledge_, &QPushButton::clicked, this, [this] {
    const QModelIndex current = alarm_list_->currentIndex();
    // Without a choice, the first alarm still waiting (the list is sorted by priority).
    int row = current.isValid() ? current.row() : -1;
    if (row < 0 || alarms_->data(alarms_->index(row), SessionAlarmModel::AcknowledgedRole).toBool()) {
      row = -1;
      for (int r = 0; r < alarms_->rowCount() && row < 0; ++r)
        if (!alarms_->data(alarms_->index(r), SessionAlarmModel::AcknowledgedRole).toBool()) row = r;
    }
    (void)alarms_->acknowledge(row);
  });
  connect(acknowledge_all_, &QPushButton::clicked, this, [this] { (void)alarms_->acknowledgeAll(); });
  connect(alarms_, &SessionAlarmModel::unacknowledgedCountChanged, this, [this](int) { refreshStatus(); });
  connect(&st, &Station::currentPatientChanged, this, [this] {
    if (service_ || !station().currentPatient()) return;
    const int i = patient_->findData(QVariant::fromValue<qlonglong>(*station().currentPatient()));
    if (i >= 0 && i != patient_->currentIndex()) patient_->setCurrentIndex(i);
  });
  connect(&st, &Station::actorChanged, this, [this] { runPreCheck(); });
  timer_.setInterval(kFrame_ms);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, [this] { frame(); });
  reloadBackends();
  retranslate();
  refreshButtons();
}

SessionPage::~SessionPage() {
  timer_.stop();
  progress_.reset();
  if (service_) {
    // The window closes during a session: emergency stop, and its end is stored (the service's
    // destructor does both; the station forgets it first).
    station().setActiveSession(nullptr);
    service_.reset();
  }
}

void SessionPage::retranslate() {
  setup_box_->setTitle(tr("Session"));
  patient_label_->setText(tr("Patient"));
  protocol_label_->setText(tr("Protocol"));
  backend_label_->setText(tr("Robot"));
  backend_->setItemText(0, tr("Simulated arm (training, demonstration)"));
  if (const int i = backend_->findData(QStringLiteral("can")); i >= 0)
    backend_->setItemText(i, tr("The station's robot (CANopen drives)"));
  backend_->setToolTip(tr("An administrator sets the station's real robot in the settings."));
  robot_label_->setText(tr("Real robot"));
  robot_->setText(robotDescription(robotSettings()));
  robot_->setToolTip(tr("Set by an administrator in the settings."));
  robot_check_->setText(tr("Check the robot"));
  robot_check_->setToolTip(
      tr("Reads every drive (identity, NMT and CiA 402 state, limit switches, faults) without moving anything"));
  robot_progress_->setAccessibleName(tr("Checking the robot"));
  robot_reference_->setText(tr("At the reference pose"));
  robot_reference_->setToolTip(
      tr("Tick when the exoskeleton stands at its reference pose: drives not yet referenced "
         "since their power-on are referenced there at Start (this session only)"));
  subject_label_->setText(tr("Simulated arm"));
  subject_->setItemText(0, tr("The patient's height and mass"));
  subject_->setItemText(1, tr("A"));
  subject_->setItemText(2, tr("B"));
  subject_->setItemText(3, tr("No arm"));
  subject_->setToolTip(
      tr("A or B (the thesis's subjects), the patient's height and mass, no arm, or "
         "height,mass such as 1.75,70"));
  spasticity_label_->setText(tr("Spasticity (N·m·s/rad)"));
  spasticity_->setToolTip(tr("Stretch-reflex gain of the simulated arm above 0.3 rad/s; 0: none"));
  spasms_label_->setText(tr("Simulated spasms"));
  spasms_->setPlaceholderText(tr("e.g. 12:elbow:4 (s:joint:N·m[:s])"));
  spasms_->setToolTip(
      tr("Spasms the simulated arm makes, separated by spaces: time s, joint, torque N·m, "
         "optionally duration s"));
  precheck_box_->setTitle(tr("Pre-check"));
  start_->setText(tr("Start"));
  pause_->setText(tr("Pause"));
  resume_->setText(tr("Resume"));
  stop_->setText(tr("Stop"));
  stop_->setToolTip(tr("Controlled stop: the arm returns to the rest pose, then the brakes engage"));
  estop_->setText(tr("EMERGENCY STOP (F12)"));
  estop_->setToolTip(tr("Zero torque and brakes at once, then the session stops. Shortcut: F12."));
  estop_->setAccessibleName(tr("Emergency stop"));
  alarm_box_->setTitle(tr("Alarms"));
  acknowledge_->setText(tr("Acknowledge"));
  acknowledge_all_->setText(tr("Acknowledge all"));
  timing_box_->setTitle(tr("Timing"));
  outcome_box_->setTitle(tr("Outcome"));
  note_label_->setText(tr("Therapist's &note on this session (in the progress report):"));
  note_->setPlaceholderText(tr("How the patient tolerated the exercise, pain, fatigue, what to change next time…"));
  note_save_->setText(tr("Save note"));
  outcome_table_->setHorizontalHeaderLabels({tr("RTE (%)"), tr("MCV (N·m)"), tr("τh RMS (N·m)"), tr("τh peak (N·m)")});
  QStringList joints;
  for (int j = 0; j < kJoints; ++j) joints << jointLabel(j);
  outcome_table_->setVerticalHeaderLabels(joints);
  plot_->retranslate();
  showPreCheck();
  refreshButtons();
  refreshStatus();
  if (outcome_) showOutcome();
}

void SessionPage::activated() {
  if (service_ || robot_starting_) return;  // nothing changes under a running session
  reloadChoices();
  reloadBackends();
  startDatabaseCheck();
  if (robotChosen()) checkRobot();  // the drives may have changed since (power, faults, cabling)
  runPreCheck();
}

void SessionPage::setRobotBus(std::function<hardware::can::SocketCanTransport()> open_bus, bool drives_on_sync_clock) {
  robot_bus_ = std::move(open_bus);
  robot_sync_clock_ = drives_on_sync_clock;
  robot_report_.reset();
}

StationRobot SessionPage::robotSettings() const { return tour_robot_ ? *tour_robot_ : station().settings().robot; }

bool SessionPage::robotChosen() const { return backend_->currentData().toString() == QLatin1String("can"); }

void SessionPage::reloadBackends() {
  robot_settings_ = robotSettings();
  const int i = backend_->findData(QStringLiteral("can"));
  if (robot_settings_.can && i < 0) {
    // A station with a robot: the therapist runs it, the simulated arm stays for training.
    backend_->addItem(tr("The station's robot (CANopen drives)"), QStringLiteral("can"));
    backend_->setCurrentIndex(backend_->count() - 1);
  } else if (!robot_settings_.can && i >= 0) {
    backend_->removeItem(i);
  }
  robot_->setText(robotDescription(robot_settings_));
  showBackendRows();
}

void SessionPage::showBackendRows() {
  const bool robot = robotChosen();
  form_->setRowVisible(robot_label_, robot);
  for (QWidget* w : std::initializer_list<QWidget*>{subject_, spasticity_, spasms_}) form_->setRowVisible(w, !robot);
  robot_check_->setEnabled(robot && !robot_check_running_ && !robot_starting_ && !service_);
  robot_progress_->setVisible(robot && (robot_check_running_ || robot_starting_));
  robot_reference_->setVisible(robot);
  robot_reference_->setEnabled(robot && !service_ && !robot_starting_);
  // The drives' rows are five lines each: room for the robot's row and a drive at a glance (it scrolls).
  precheck_list_->setMinimumHeight(robot ? 330 : 120);
  precheck_list_->setMaximumHeight(robot ? 520 : 170);
}

void SessionPage::checkRobot() {
  if (service_ || robot_starting_ || !robotChosen()) return;
  if (robot_check_running_) {
    robot_check_again_ = true;
    return;
  }
  QString error;
  const SessionRequest r = request(&error);
  const auto* can = std::get_if<CanRobotBackend>(&r.backend);
  if (!error.isEmpty() || can == nullptr) {
    runPreCheck();
    return;
  }
  // SDO reads with bounded timeouts, a second or more without drives: a worker thread.
  robot_check_running_ = true;
  robot_report_.reset();
  auto* watcher = new QFutureWatcher<RobotCheckReport>(this);
  connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher] {
    robot_report_ = watcher->result();
    robot_check_running_ = false;
    watcher->deleteLater();
    showBackendRows();
    if (robot_check_again_) {
      robot_check_again_ = false;
      checkRobot();
      return;
    }
    runPreCheck();
  });
  watcher->setFuture(QtConcurrent::run(&checkCanRobot, *can));
  showBackendRows();
  runPreCheck();
}

void SessionPage::reloadChoices() {
  const QSignalBlocker bp(patient_), bq(protocol_);
  const QString protocol = protocol_->currentData().toString();
  patient_->clear();
  protocol_->clear();
  try {
    for (const auto& p : database::PatientRepository(station().database()).list())
      patient_->addItem(
          QStringLiteral("%1 — %2").arg(QString::fromStdString(p.data.identifier), QString::fromStdString(p.data.name)),
          QVariant::fromValue<qlonglong>(p.id));
    for (const auto& p : database::ProtocolStore(station().database()).list())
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
  if (pid.isValid()) {
    try {
      r.patient_identifier = database::PatientRepository(station().database()).get(pid.toLongLong()).data.identifier;
    } catch (const std::exception&) {
      // gone since the list was read: the pre-check says "choose a patient"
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
    } catch (const UsageError& e) {
      if (robot_error != nullptr) *robot_error = e.cause() ? errorText(*e.cause()) : e.text();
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

void SessionPage::runPreCheck() {
  if (service_) return;
  QString robot_error;
  SessionRequest r = request(&robot_error);
  precheck_ = checkSessionRequest(station().database(), station().actor(), r);
  if (robotChosen()) {
    if (!robot_error.isEmpty()) {
      precheck_.backend = {PreCheckItem::Status::Failed, tr("The station's robot settings: %1").arg(robot_error)};
    } else if (robot_check_running_ || !robot_report_) {
      precheck_.drives = pendingDriveRows();
    } else {
      precheck_.drives = driveRows(*robot_report_);
      if (const auto* can = std::get_if<CanRobotBackend>(&r.backend); can != nullptr && !precheck_.drives.empty())
        precheck_.drives.push_back({tr("Referencing"), referenceItem(*robot_report_, can->confirm_reference_pose,
                                                                     can->can.robot.reference_pose_rad)});
      // The bus is free (the row is still pending): the robot check decides it.
      if (precheck_.backend.status == PreCheckItem::Status::Pending) precheck_.backend = robotItem(*robot_report_);
    }
  }
  // The simulated spasms (their own parser, the CLI's --spasm).
  const QStringList specs = robotChosen() ? QStringList() : spasms_->text().split(QLatin1Char(' '), Qt::SkipEmptyParts);
  if (!specs.isEmpty() && precheck_.range.passed()) {
    try {
      sim::SpasmSchedule schedule;
      for (const QString& s : specs) schedule.add(sim::parseSpasm(s.toStdString()));
    } catch (const std::invalid_argument& e) {
      precheck_.range = {PreCheckItem::Status::Failed, tr("Simulated spasms: %1").arg(QString::fromUtf8(e.what()))};
    }
  }
  // The database's health from the last check (activated() starts one: it reads the whole file).
  precheck_.database = db_check_running_ || !db_checked_
                           ? PreCheckItem{PreCheckItem::Status::Pending, tr("Checking the database…")}
                           : databaseItem(db_problem_);
  showPreCheck();
  refreshButtons();
}

void SessionPage::startDatabaseCheck() {
  // PRAGMA quick_check reads the whole file: a worker thread with its own connection.
  if (db_check_running_) {
    db_check_again_ = true;
    return;
  }
  db_check_running_ = true;
  precheck_.database = {PreCheckItem::Status::Pending, tr("Checking the database…")};
  auto* watcher = new QFutureWatcher<std::optional<std::string>>(this);
  connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher] {
    db_problem_ = watcher->result();
    db_checked_ = true;
    db_check_running_ = false;
    watcher->deleteLater();
    if (db_check_again_) {
      db_check_again_ = false;
      startDatabaseCheck();
    }
    if (!service_) precheck_.database = databaseItem(db_problem_);
    showPreCheck();
    refreshButtons();
  });
  watcher->setFuture(QtConcurrent::run(&databaseProblem, station().database().path()));
}

void SessionPage::showPreCheck() {
  precheck_list_->clear();
  std::vector<std::pair<QString, const PreCheckItem*>> list = {{tr("Access"), &precheck_.access},
                                                               {tr("Range"), &precheck_.range},
                                                               {tr("Duration"), &precheck_.duration},
                                                               {tr("Robot"), &precheck_.backend}};
  // The real robot's drives right after the robot's row. REFERENCING (h19-homing): the "referenced"
  // row goes after them (PreCheck::drives).
  for (const auto& d : precheck_.drives) list.emplace_back(d.name, &d.item);
  list.emplace_back(tr("Database"), &precheck_.database);
  for (const auto& [name, item] : list) {
    const QString state = item->status == PreCheckItem::Status::Passed   ? tr("OK")
                          : item->status == PreCheckItem::Status::Failed ? tr("NOT READY")
                                                                         : tr("checking");
    auto* it = new QListWidgetItem(statusIcon(this, item->status),
                                   tr("%1 — %2: %3").arg(name, state, item->text.isEmpty() ? tr("…") : item->text),
                                   precheck_list_);
    it->setData(Qt::UserRole, static_cast<int>(item->status));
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

void SessionPage::startSession() {
  if (service_ || robot_starting_) return;
  runPreCheck();
  if (!precheck_.ready()) {
    message_ = tr("The pre-check has not passed: the session cannot start.");
    refreshStatus();
    return;
  }
  SessionRequest r = request();
  if (auto* arm = std::get_if<SimulatedArmBackend>(&r.backend)) {
    for (const QString& s : spasms_->text().split(QLatin1Char(' '), Qt::SkipEmptyParts))
      arm->spasms.add(sim::parseSpasm(s.toStdString()));  // checked by the pre-check
  }
  if (std::holds_alternative<CanRobotBackend>(r.backend)) {
    // The drives' start-up (NMT, SDO configuration, referencing, switch-on with bounded waits) takes seconds on a
    // real bus: a worker thread makes the service, on a connection of its own (one per thread), and the page
    // answers meanwhile. Nothing moves until start(): the brakes stay on.
    robot_starting_ = true;
    message_ = tr("Starting the robot: the drives are switched on with their brakes on; nothing moves yet.");
    for (QWidget* w : std::initializer_list<QWidget*>{patient_, protocol_, backend_}) w->setEnabled(false);
    showBackendRows();
    refreshButtons();
    refreshStatus();
    struct Prepared {
      std::unique_ptr<database::Database> db;
      std::unique_ptr<SessionService> service;
      std::exception_ptr error;
    };
    auto* watcher = new QFutureWatcher<std::shared_ptr<Prepared>>(this);
    const std::optional<std::int64_t> started_by = station().actor()->therapistId();
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, started_by] {
      const std::shared_ptr<Prepared> p = watcher->result();
      watcher->deleteLater();
      robot_starting_ = false;
      if (!p->error && (!station().actor() || station().actor()->therapistId() != started_by)) {
        // Logged off (or another therapist logged in) during the start-up: no session for nobody. The service
        // ends Ready, without motion, and its end is stored.
        p->service.reset();
        p->db.reset();
        message_ = tr("The session was not started: the therapist logged off while the robot started up.");
        setFormEnabled(true);
        refreshButtons();
        refreshStatus();
        return;
      }
      if (p->error) {
        setFormEnabled(true);
        showPrepareError(p->error);
        showPreCheck();
        refreshButtons();
        refreshStatus();
        return;
      }
      sessionPrepared(std::move(p->service), std::move(p->db));
    });
    watcher->setFuture(
        QtConcurrent::run([path = station().database().path(), actor = *station().actor(), r = std::move(r)] {
          auto p = std::make_shared<Prepared>();
          try {
            p->db = std::make_unique<database::Database>(path);
            p->service = std::make_unique<SessionService>(*p->db, actor, r);
          } catch (...) {
            p->error = std::current_exception();
            p->service.reset();
            p->db.reset();
          }
          return p;
        }));
    return;
  }
  std::unique_ptr<SessionService> service;
  try {
    // Validates and prepares again (a second station may have taken the robot since): nothing is
    // stored unless it all holds; then the row exists, brakes on, waiting for start().
    service = std::make_unique<SessionService>(station().database(), *station().actor(), r);
  } catch (...) {
    showPrepareError(std::current_exception());
    showPreCheck();
    refreshStatus();
    return;
  }
  sessionPrepared(std::move(service), nullptr);
}

void SessionPage::showPrepareError(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const UsageError& e) {
    message_ = e.cause() ? errorText(*e.cause()) : QString::fromStdString(e.what());
  } catch (const SessionBackendError& e) {
    precheck_.backend = {PreCheckItem::Status::Failed, e.text()};
    message_ = tr("The robot is not ready: %1").arg(e.text());
  } catch (const std::exception& e) {
    message_ = tr("The session could not be prepared: %1").arg(QString::fromStdString(e.what()));
  } catch (...) {
    message_ = tr("The session could not be prepared: %1").arg(tr("unknown error"));
  }
}

void SessionPage::sessionPrepared(std::unique_ptr<SessionService> service, std::unique_ptr<database::Database> db) {
  service_db_ = std::move(db);
  service_ = std::move(service);
  {
    const QSignalBlocker quiet(robot_reference_);
    robot_reference_->setChecked(false);  // a confirmation is for this session's start only
  }
  station().setActiveSession(service_.get());
  outcome_.reset();
  outcome_box_->setVisible(false);
  alarms_->clear();
  plot_->clear();
  const SessionSetup& setup = service_->setup();
  std::array<bool, kJoints> moving{};
  for (int j = 0; j < kJoints; ++j)
    moving[static_cast<std::size_t>(j)] = setup.prescription.joints[static_cast<std::size_t>(j)].has_value();
  plot_->setJointsShown(moving);
  if (setup.safety.spasm.enabled) {
    auto detector = std::make_shared<session::SpasmDetector>(setup.safety.spasm);
    plot_->setSpasmBand(setup.safety.spasm.threshold_Nm,
                        [detector](const Vec3& q) { return detector->expectedTorque_Nm(q); });
  } else {
    plot_->setSpasmBand(std::nullopt);
  }
  progress_ = std::make_unique<SessionProgressTracker>(service_->prescription(), *setup.trajectory);
  display_dropped_reported_ = 0;
  last_t_s_ = 0.0;
  message_.clear();
  setFormEnabled(false);
  const CommandRefusal refusal = service_->start();
  if (refusal != CommandRefusal::None) showRefusal(SessionCommand::Start, refusal);
  timer_.start();
  showBackendRows();
  refreshButtons();
  refreshStatus();
}

void SessionPage::command(SessionCommand c) {
  if (!service_) return;
  CommandRefusal r = CommandRefusal::None;
  switch (c) {
    case SessionCommand::Pause:
      r = service_->pause();
      break;
    case SessionCommand::Resume:
      r = service_->resume();
      break;
    case SessionCommand::Stop:
      r = service_->stop();
      break;
    case SessionCommand::EmergencyStop:
      r = service_->emergencyStop();
      break;
    case SessionCommand::Start:
      r = service_->start();
      break;
  }
  if (r != CommandRefusal::None) {
    showRefusal(c, r);
  } else {
    message_.clear();
  }
  refreshStatus();
}

void SessionPage::showRefusal(SessionCommand c, CommandRefusal r) {
  message_ = refusalText(c, r);
  refreshStatus();
}

void SessionPage::frame() {
  if (!service_) return;
  samples_.clear();
  events_.clear();
  service_->drainTelemetry(samples_);
  service_->drainEvents(events_);
  const std::uint64_t stride = static_cast<std::uint64_t>(std::lround(1000.0 / SessionService::kDisplayRate_Hz));
  plot_->append(samples_.data(), samples_.size(), stride);
  for (const auto& s : samples_) progress_->add(s);
  if (!samples_.empty()) last_t_s_ = samples_.back().t_s;
  for (const auto& e : events_) {
    (void)alarms_->add(e);
    // A command the RT thread refused (the phase changed after the button was pressed).
    if (e.code == session::EventCode::CommandRefused) showRefusal(e.command, e.refusal);
  }
  // In real time, a display sample the GUI did not take in time is a timing alarm (lockstep runs
  // faster than any display: there the plots show what they can, by design).
  const std::uint64_t dropped = service_->droppedDisplaySamples();
  if (service_->clockMode() == session::ClockMode::WallClock && dropped > display_dropped_reported_) {
    alarms_->addTiming(last_t_s_, tr("The display missed %n telemetry samples", nullptr,
                                     static_cast<int>(dropped - display_dropped_reported_)));
    display_dropped_reported_ = dropped;
  }
  plot_->refresh();
  refreshButtons();
  refreshStatus();
  // Ended: everything it sent is drained (the tap's rings only fill before the end). Store the end.
  if (service_->state() == ServiceState::Ended && samples_.empty() && events_.empty()) finishSession();
}

void SessionPage::finishSession() {
  timer_.stop();
  try {
    outcome_ = service_->finish();
  } catch (const std::exception& e) {
    message_ = tr("The end of the session could not be stored: %1. The next start of the station marks it "
                  "interrupted.")
                   .arg(QString::fromStdString(e.what()));
  }
  station().setActiveSession(nullptr);
  progress_.reset();
  service_.reset();  // the device lock goes with it
  service_db_.reset();
  setFormEnabled(true);
  robot_report_.reset();
  if (robotChosen()) checkRobot();  // the drives as the session left them
  if (outcome_) showOutcome();
  refreshButtons();
  refreshStatus();
  Q_EMIT sessionFinished();
}

void SessionPage::showOutcome() {
  const SessionOutcome& o = *outcome_;
  QString status, reason;
  switch (o.summary.status) {
    case session::SessionStatus::Completed:
      status = tr("Completed");
      break;
    case session::SessionStatus::Stopped:
      status = tr("Stopped");
      break;
    case session::SessionStatus::Faulted:
      status = tr("Faulted");
      break;
    default:
      status = sessionStatusText(o.summary.status);
  }
  if (o.summary.status != session::SessionStatus::Completed) {
    // Why: the first safety trip, else the operator's stop or emergency stop.
    for (const auto& e : o.events)
      if (e.kind == session::EventKind::SafetyTrip) {
        reason = eventText(e);
        break;
      }
    if (reason.isEmpty())
      for (const auto& e : o.events)
        if (e.code == "command.accepted" && (e.command == "stop" || e.command == "emergency-stop"))
          reason = eventText(e);
  }
  QString text =
      tr("Session %1: %2 after %3 s.").arg(o.session_id).arg(status, QLocale().toString(o.summary.duration_s, 'f', 1));
  if (!reason.isEmpty()) text += QLatin1Char(' ') + tr("Reason: %1").arg(reason);
  outcome_label_->setText(text);
  outcome_box_->setVisible(true);
  auto cell = [](const std::optional<double>& v, int decimals) {
    auto* item = new QTableWidgetItem(v ? QLocale().toString(*v, 'f', decimals) : QStringLiteral("—"));
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
  };
  if (note_->property("session").toLongLong() != o.session_id) {  // a new outcome: its stored note, if any
    note_->setProperty("session", QVariant::fromValue<qlonglong>(o.session_id));
    note_->setPlainText(o.record.note ? QString::fromStdString(o.record.note->text) : QString());
    note_status_->clear();
  }
  for (int j = 0; j < kJoints; ++j) {
    const auto& r = o.record.joints[static_cast<std::size_t>(j)];
    outcome_table_->setItem(j, 0, cell(r.rte_percent, 2));
    outcome_table_->setItem(j, 1, cell(r.mcv_Nm, 2));
    outcome_table_->setItem(j, 2, cell(r.tau_h_rms_Nm, 3));
    outcome_table_->setItem(j, 3, cell(r.tau_h_peak_Nm, 3));
  }
}

void SessionPage::saveNote() {
  if (!outcome_ || !station().actor()) return;
  try {
    (void)writeSessionNote(station().access(), station().database(), *station().actor(), outcome_->session_id,
                           note_->toPlainText().toStdString());
    outcome_->record = database::SessionRepository(station().database()).get(outcome_->session_id);
    note_status_->setText(tr("Saved at %1.").arg(QLocale().toString(QTime::currentTime(), QLocale::ShortFormat)));
  } catch (const AccessError& e) {
    note_status_->setText(e.text());
  } catch (const database::DatabaseError& e) {
    note_status_->setText(errorText(e));
  }
}

void SessionPage::refreshButtons() {
  const bool live =
      service_ && (service_->state() == ServiceState::Ready || service_->state() == ServiceState::Running);
  start_->setEnabled(!service_ && !robot_starting_ && precheck_.ready());
  start_->setToolTip(start_->isEnabled() || service_ || robot_starting_ ? QString()
                                                                        : tr("The pre-check has not passed"));
  const Phase phase = service_ ? service_->phase() : Phase::Idle;
  // The engine's own rule table (command_rules.hpp) says which command applies in this phase.
  auto apply = [&](QPushButton* b, SessionCommand c) {
    const CommandRefusal r = !service_ ? CommandRefusal::NotStarted
                             : !live   ? CommandRefusal::SessionEnded
                                       : session::commandRefusal(c, phase);
    b->setEnabled(r == CommandRefusal::None);
    b->setToolTip(r == CommandRefusal::None ? QString() : refusalText(c, r));
  };
  apply(pause_, SessionCommand::Pause);
  apply(resume_, SessionCommand::Resume);
  apply(stop_, SessionCommand::Stop);
  estop_->setEnabled(live);
}

void SessionPage::refreshStatus() {
  if (service_ && progress_) {
    const SessionProgress p = progress_->progress();
    phase_->setText(tr("Phase: %1").arg(phaseText(service_->phase())));
    if (p.set > 0 && p.repetition > 0) {
      set_rep_->setText(
          p.active_joint >= 0
              ? tr("Set %1 of %2, repetition %3 of %4 (%5)")
                    .arg(p.set)
                    .arg(p.sets)
                    .arg(p.repetition)
                    .arg(p.repetitions)
                    .arg(jointLabel(p.active_joint))
              : tr("Set %1 of %2, repetition %3 of %4").arg(p.set).arg(p.sets).arg(p.repetition).arg(p.repetitions));
    } else if (p.set > 0) {
      set_rep_->setText(tr("Set %1 of %2: rest").arg(p.set).arg(p.sets));
    } else {
      set_rep_->setText(tr("Sets: %1, repetitions: %2").arg(p.sets).arg(p.repetitions));
    }
    time_left_->setText(tr("Time left: about %1 (min:s)").arg(clock(p.time_left_s)));
  } else {
    phase_->setText(outcome_ ? tr("Phase: session over") : tr("Phase: no session"));
    set_rep_->setText(QString());
    time_left_->setText(precheck_.duration_s && !outcome_ ? tr("Planned: %1 (min:s)").arg(clock(*precheck_.duration_s))
                                                          : QString());
  }
  message_label_->setText(message_);
  const int waiting = alarms_->unacknowledgedCount();
  alarm_count_->setText(waiting > 0 ? tr("%n alarm(s) waiting for acknowledgement", nullptr, waiting)
                                    : tr("No alarm waiting"));
  acknowledge_->setEnabled(waiting > 0);
  acknowledge_all_->setEnabled(waiting > 0);
  // Timing: live from the display path; the engine's statistics once the session is over.
  QString t;
  if (service_) {
    t = tr("Display: %1 samples shown, %2 missed; events dropped: %3. Clock: %4.")
            .arg(plot_->samplesShown())
            .arg(plot_->missedSamples())
            .arg(service_->droppedDisplayEvents())
            .arg(service_->clockMode() == session::ClockMode::WallClock ? tr("real time (1 kHz)")
                                                                        : tr("lockstep (test)"));
  } else if (outcome_) {
    const auto& tm = outcome_->summary.timing;
    t = tr("%1 cycles, %2 overruns; wake-up latency p99 %3 µs, max %4 µs; compute p50 %5 µs, max %6 µs; "
           "telemetry samples dropped: %7, events dropped: %8; display samples shown: %9.")
            .arg(tm.cycles)
            .arg(tm.overruns)
            .arg(QLocale().toString(tm.latency_p99_us, 'f', 0), QLocale().toString(tm.latency_max_us, 'f', 0),
                 QLocale().toString(tm.compute_p50_us, 'f', 1), QLocale().toString(tm.compute_max_us, 'f', 1))
            .arg(tm.dropped_samples)
            .arg(tm.dropped_events)
            .arg(plot_->samplesShown());
  } else {
    t = tr("No session yet.");
  }
  timing_->setText(t);
}

void SessionPage::tour(TourCamera& camera) {
  // A short lockstep session: before the start, mid-session (paused, plots filled), after the end.
  const session::ClockMode clock = clock_;
  setClockMode(session::ClockMode::Lockstep);
  activated();
  // The tour's session runs on the simulated arm, whatever robot this computer's station has.
  backend_->setCurrentIndex(backend_->findData(QStringLiteral("sim")));
  if (patient_->currentIndex() < 0 && patient_->count() > 0) patient_->setCurrentIndex(0);
  // On the demo clinic: her next session, the demo exercise on an arm a little less spastic than last time, so
  // the session continues the trends the review page shows.
  if (const int i = protocol_->findData(QString::fromLatin1(kDemoSessionProtocol)); i >= 0)
    protocol_->setCurrentIndex(i);
  if (const auto spasticity = demoNextSpasticity(request().patient_identifier)) spasticity_->setValue(*spasticity);
  auto wait = [](const std::function<bool()>& pred, int timeout_ms) {
    QElapsedTimer t;
    t.start();
    while (!pred() && t.elapsed() < timeout_ms) {
      QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
      QThread::msleep(5);
    }
    return pred();
  };
  (void)wait([this] { return !db_check_running_; }, 20000);
  camera.shoot(QStringLiteral("session-precheck"));
  if (precheck_.ready()) {
    start_->click();
    // Pause once the exercise has filled most of the 10 s window, so the shot shows full plots.
    double pause_at_s = 12.0;
    if (service_) {
      const auto& trajectory = *service_->setup().trajectory;
      pause_at_s = std::min(trajectory.exerciseEnd_s() - 1.0, trajectory.rampInEnd_s() + 12.0);
    }
    const bool exercising = wait(
        [this, pause_at_s] {
          frame();
          return !service_ || (service_->phase() == Phase::Exercise && last_t_s_ >= pause_at_s);
        },
        60000);
    if (exercising && service_) {
      pause_->click();
      (void)wait(
          [this] {
            frame();
            return !service_ || service_->phase() == Phase::Paused;
          },
          20000);
      frame();
      camera.shoot(QStringLiteral("session-running"));
      resume_->click();
    } else {
      camera.shoot(QStringLiteral("session-running"));  // a protocol too short to pause in: as it is
    }
    (void)wait([this] { return !service_; }, 600000);
    for (int i = 0; i < alarms_->rowCount(); ++i) alarm_list_->setCurrentIndex(alarms_->index(i));
    if (outcome_) {  // the therapist's note, as she would write it
      note_->setPlainText(tr("Tolerated the exercise well; no pain reported. Slight fatigue in the last set."));
      saveNote();
    }
    camera.shoot(QStringLiteral("session-outcome"));
  }
  tourRobot(camera, wait);
  setClockMode(clock);
}

void SessionPage::tourRobot(TourCamera& camera, const std::function<bool(const std::function<bool()>&, int)>& wait) {
  // The station's real robot: three simulated drives (the core plant behind CANopen) on a socketpair,
  // as `ulel drives simulate` would answer on a CAN interface. Nothing goes into the settings.
  int fds[2];
  if (::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds) != 0) return;
  hardware::canopen_sim::SimulatedDrivesConfig dc;
  dc.sync_clock = true;
  hardware::canopen_sim::SimulatedDrives drives(hardware::can::SocketCanTransport::adopt(fds[1]), dc,
                                                hardware::can::monotonicNowNs());
  drives.start();
  const int fd = fds[0];
  tour_robot_ = StationRobot{true, QStringLiteral("can0"), QString(), 0};
  setRobotBus([fd] { return hardware::can::SocketCanTransport::adopt(::dup(fd)); }, true);
  reloadBackends();
  backend_->setCurrentIndex(backend_->findData(QStringLiteral("can")));
  retranslate();
  const auto checked = [this] { return !robot_check_running_ && robot_report_.has_value(); };
  checkRobot();
  camera.shoot(QStringLiteral("session-robot-checking"));
  (void)wait(checked, 20000);
  camera.shoot(QStringLiteral("session-robot-check"));
  // A drive in fault: the check names it, Start stays disabled.
  hardware::canopen_sim::inject(drives, {hardware::canopen_sim::FailureKind::DriveFault, 1},
                                hardware::can::monotonicNowNs());
  checkRobot();
  (void)wait(checked, 20000);
  camera.shoot(QStringLiteral("session-robot-fault"));
  drives.stop();
  tour_robot_.reset();
  setRobotBus({}, false);
  reloadBackends();
  retranslate();
  runPreCheck();
  ::close(fd);
}

}  // namespace ulel::app
