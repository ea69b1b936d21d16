#include "gui/session/session_page.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QStyle>
#include <QTableWidget>
#include <QVBoxLayout>

#include "gui/session/live_plot.hpp"
#include "gui/session/robot_precheck.hpp"
#include "gui/session/session_alarms.hpp"
#include "gui/session/session_progress.hpp"
#include "gui/station.hpp"
#include "text/joint_text.hpp"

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

}  // namespace

SessionPage::SessionPage(Station& st, QWidget* parent)
    : StationPage(st, parent), controller_(std::make_unique<SessionController>()) {
  setObjectName(QStringLiteral("sessionPage"));
  connect(controller_.get(), &SessionController::prepared, this, [this] { sessionPrepared(); });
  connect(controller_.get(), &SessionController::prepareFailed, this, [this](const std::exception_ptr& error) {
    starting_ = false;
    setFormEnabled(true);
    showPrepareError(error);
    showPreCheck();
    refreshButtons();
    refreshStatus();
  });
  connect(controller_.get(), &SessionController::phase, this,
          [this](SessionController::Stage stage) { showFinishStage(stage); });
  connect(controller_.get(), &SessionController::finished, this,
          [this](const std::optional<SessionOutcome>& outcome, const QString& error) { sessionEnded(outcome, error); });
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
  backend_->addItem(QString(),
                    backendKey(session::BackendKind::Sim));  // the station's robot follows when set (reloadBackends)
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
  busy_ = new QProgressBar(left);
  busy_->setObjectName(QStringLiteral("sessionBusy"));
  busy_->setRange(0, 0);  // the worker prepares or finishes the session
  busy_->setTextVisible(false);
  busy_->setMaximumHeight(12);
  busy_->setVisible(false);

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
  right->addWidget(busy_);
  right->addWidget(outcome_box_);
  right->addWidget(plot_, 1);
  h->addLayout(right, 1);

  connect(patient_, &QComboBox::currentIndexChanged, this, [this](int) {
    if (service()) return;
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
    if (service() || robotStarting() || robotSettings() == robot_settings_) return;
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
    if (service() || !station().currentPatient()) return;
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
  // The window closes during a session: emergency stop, and its end is stored (the service's
  // destructor does both, after the controller's worker, if one runs; the station forgets it first).
  if (service() != nullptr) {
    const QSignalBlocker quiet(&station());  // the window around the page is going too
    station().setActiveSession(nullptr);
  }
  controller_->disconnect(this);
  controller_.reset();
}

void SessionPage::retranslate() {
  setup_box_->setTitle(tr("Session"));
  patient_label_->setText(tr("Patient"));
  protocol_label_->setText(tr("Protocol"));
  backend_label_->setText(tr("Robot"));
  backend_->setItemText(0, tr("Simulated arm (training, demonstration)"));
  if (const int i = backend_->findData(backendKey(session::BackendKind::Canopen)); i >= 0)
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
  if (service() || robotStarting()) return;  // nothing changes under a running session
  reloadChoices();
  reloadBackends();
  startDatabaseCheck();
  if (robotChosen()) checkRobot();  // the drives may have changed since (power, faults, cabling)
  runPreCheck();
}

}  // namespace ulel::app
