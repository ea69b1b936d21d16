#include "gui/session/session_page.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QtConcurrent>

#include "gui/session/robot_precheck.hpp"

namespace ulel::app {

void SessionPage::setRobotBus(std::function<hardware::can::SocketCanTransport()> open_bus, bool drives_on_sync_clock) {
  robot_bus_ = std::move(open_bus);
  robot_sync_clock_ = drives_on_sync_clock;
  robot_report_.reset();
}

StationRobot SessionPage::robotSettings() const { return tour_robot_ ? *tour_robot_ : station().settings().robot; }

bool SessionPage::robotChosen() const {
  return backend_->currentData().toString() == backendKey(session::BackendKind::Canopen);
}

void SessionPage::reloadBackends() {
  robot_settings_ = robotSettings();
  const int i = backend_->findData(backendKey(session::BackendKind::Canopen));
  if (robot_settings_.can && i < 0) {
    // A station with a robot: the therapist runs it, the simulated arm stays for training.
    backend_->addItem(tr("The station's robot (CANopen drives)"), backendKey(session::BackendKind::Canopen));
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
  robot_check_->setEnabled(robot && !robot_check_running_ && !robotStarting() && !service());
  robot_progress_->setVisible(robot && (robot_check_running_ || robotStarting()));
  robot_reference_->setVisible(robot);
  robot_reference_->setEnabled(robot && !service() && !robotStarting());
  // The drives' rows are five lines each: room for the robot's row and a drive at a glance (it scrolls).
  precheck_list_->setMinimumHeight(robot ? 330 : 120);
  precheck_list_->setMaximumHeight(robot ? 520 : 170);
}

void SessionPage::checkRobot() {
  if (service() || robotStarting() || !robotChosen()) return;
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

}  // namespace ulel::app
