#include "gui/session/session_page.hpp"

// The screenshot tour only (`ulel gui --tour DIR`, the tests' tours): a lockstep session on the simulated arm,
// then the station's robot as three simulated drives on a socketpair. No production path comes here.
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QThread>

#include <sys/socket.h>
#include <unistd.h>

#include "gui/session/session_alarms.hpp"
#include "gui/shell/demo_clinic.hpp"
#include "ulel/hardware/canopen_sim/failure_injection.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"

namespace ulel::app {

void SessionPage::tour(TourCamera& camera) {
  // A short lockstep session: before the start, mid-session (paused, plots filled), after the end.
  const session::ClockMode clock = clock_;
  setClockMode(session::ClockMode::Lockstep);
  activated();
  // The tour's session runs on the simulated arm, whatever robot this computer's station has.
  backend_->setCurrentIndex(backend_->findData(backendKey(session::BackendKind::Sim)));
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
    (void)wait([this] { return !robotStarting(); }, 60000);  // the controller's worker makes the service
    // Pause once the exercise has filled most of the 10 s window, so the shot shows full plots.
    double pause_at_s = 12.0;
    if (service() != nullptr) {
      const auto& trajectory = *service()->setup().trajectory;
      pause_at_s = std::min(trajectory.exerciseEnd_s() - 1.0, trajectory.rampInEnd_s() + 12.0);
    }
    const bool exercising = wait(
        [this, pause_at_s] {
          frame();
          return service() == nullptr || (service()->phase() == session::Phase::Exercise && last_t_s_ >= pause_at_s);
        },
        60000);
    if (exercising && service() != nullptr) {
      pause_->click();
      (void)wait(
          [this] {
            frame();
            return service() == nullptr || service()->phase() == session::Phase::Paused;
          },
          20000);
      frame();
      camera.shoot(QStringLiteral("session-running"));
      resume_->click();
    } else {
      camera.shoot(QStringLiteral("session-running"));  // a protocol too short to pause in: as it is
    }
    (void)wait([this] { return service() == nullptr && !controller_->busy(); }, 600000);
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
  backend_->setCurrentIndex(backend_->findData(backendKey(session::BackendKind::Canopen)));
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
