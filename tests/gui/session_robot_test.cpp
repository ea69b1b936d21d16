// The station's real robot in the GUI: an admin sets it in the settings (kept, checked as a session
// uses it), the Run-session screen offers it, checks the drives off the GUI thread (one pre-check row
// per drive with its identity, NMT and CiA 402 state, limit switches and faults), and runs a lockstep
// session on it through the SessionService, stored with backend 'canopen'. Drives that are absent or
// faulty fail the pre-check with a clear message: Start stays disabled, nothing is stored.
//
// The drives: hardware::canopen_sim::SimulatedDrives on the SYNC clock (lockstep), in their own thread,
// on one end of socketpair(AF_UNIX, SOCK_SEQPACKET); the page's bus is the other end (SessionPage::
// setRobotBus), dup()ed for the check and for the session. No AF_CAN needed.
#include <sys/socket.h>
#include <unistd.h>

#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QSettings>
#include <QTest>
#include <cstdio>
#include <memory>

#include "gui/session/live_plot.hpp"
#include "gui/shell/settings_page.hpp"
#include "session_gui_helpers.hpp"
#include "ulel/hardware/canopen_robot.hpp"
#include "ulel/hardware/canopen_sim/failure_injection.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"
#include "ulel/sim/human_arm.hpp"

namespace ulel::app::testing {
namespace {

using session::DriveState;

class SessionRobotTest : public SessionGuiTest {
 protected:
  void TearDown() override {
    if (drives_) drives_->stop();
    drives_.reset();
    SessionGuiTest::TearDown();
    for (int fd : {master_fd_, peer_fd_})
      if (fd >= 0) ::close(fd);
  }

  /// The socketpair; with_drives: the simulated drives (P-1's arm, at the protocols' rest pose) answer on it.
  void makeBus(bool with_drives) {
    int fds[2];
    ASSERT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0);
    master_fd_ = fds[0];
    if (!with_drives) {
      peer_fd_ = fds[1];  // nobody answers: every SDO request times out
      return;
    }
    hardware::canopen_sim::SimulatedDrivesConfig dc;
    dc.plant.arm = sim::HumanArmConfig::fromAnthropometry(1.70, 68.0);
    // The exoskeleton stands at the device's reference pose, which the therapist confirms before the first session.
    dc.q0_rad = hardware::CanopenRobotConfig{}.reference_pose_rad;
    dc.sync_clock = true;
    drives_ = std::make_unique<hardware::canopen_sim::SimulatedDrives>(hardware::can::SocketCanTransport::adopt(fds[1]),
                                                                       dc, hardware::can::monotonicNowNs());
    drives_->start();
  }

  /// The station's robot set to CAN on "socketpair", the page's bus the socketpair's master end.
  void chooseRobot() {
    const int fd = master_fd_;
    page_->setRobotBus([fd] { return hardware::can::SocketCanTransport::adopt(::dup(fd)); }, true);
    StationSettings s = station_->settings();
    s.robot.can = true;
    s.robot.interface = QStringLiteral("socketpair");
    station_->setSettings(s);  // the page offers the robot, chooses it and checks it
    ASSERT_TRUE(page_->robotChosen());
  }

  QStringList preCheckRows() const {
    QStringList rows;
    auto* list = find<QListWidget>(QStringLiteral("preCheckList"));
    for (int i = 0; list != nullptr && i < list->count(); ++i) rows << list->item(i)->text();
    return rows;
  }
  QString row(const QString& prefix) const {
    for (const QString& r : preCheckRows())
      if (r.startsWith(prefix)) return r;
    return {};
  }

  std::unique_ptr<hardware::canopen_sim::SimulatedDrives> drives_;
  int master_fd_ = -1, peer_fd_ = -1;
};

TEST_F(SessionRobotTest, TheRobotCheckShowsEachDriveAndALockstepSessionRunsOnTheRobotAndIsStored) {
  ASSERT_NO_FATAL_FAILURE(makeBus(true));
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("short")));
  ASSERT_NO_FATAL_FAILURE(chooseRobot());
  // The check runs off the GUI thread: the page answers meanwhile, with its busy indicator.
  EXPECT_TRUE(page_->robotCheckRunning());
  EXPECT_TRUE(find<QProgressBar>(QStringLiteral("sessionRobotProgress"))->isVisible());
  EXPECT_FALSE(button("sessionStart")->isEnabled());
  EXPECT_TRUE(row(QStringLiteral("Drive elbow — checking")).size() > 0) << preCheckRows().join('\n').toStdString();
  ASSERT_TRUE(waitFor([this] { return !page_->robotCheckRunning() && page_->robotReport(); }));
  EXPECT_FALSE(find<QProgressBar>(QStringLiteral("sessionRobotProgress"))->isVisible());

  // The simulated arm's own fields make no sense here: hidden. The robot is described, read-only.
  EXPECT_FALSE(find<QComboBox>(QStringLiteral("sessionSubject"))->isVisible());
  EXPECT_TRUE(find<QLabel>(QStringLiteral("sessionRobotDescription"))->text().contains(QStringLiteral("socketpair")));

  // One row per drive, each from what that drive answered.
  const auto& report = *page_->robotReport();
  ASSERT_TRUE(report.passed()) << row(QStringLiteral("Robot")).toStdString();
  const char* joints[] = {"shoulder", "elbow", "wrist"};
  for (int j = 0; j < kJoints; ++j) {
    const QString r = row(QStringLiteral("Drive %1 — OK: ").arg(QLatin1String(joints[j])));
    ASSERT_FALSE(r.isEmpty()) << j << "\n" << preCheckRows().join('\n').toStdString();
    EXPECT_TRUE(r.contains(QStringLiteral("node %1,").arg(j + 1))) << r.toStdString();
    // The drives are idle: CiA 402 "switch on disabled" (statusword 0x0240 = bits 6 and 9 set), no switch pressed.
    EXPECT_EQ(drives_->cia402State(j), DriveState::SwitchOnDisabled);
    EXPECT_TRUE(r.contains(QStringLiteral("CiA 402: switch on disabled"))) << r.toStdString();
    EXPECT_TRUE(r.contains(QStringLiteral("limit switches: negative released, positive released; no fault")))
        << r.toStdString();
    EXPECT_TRUE(r.contains(QStringLiteral("identity: vendor 0x000000FB"))) << r.toStdString();  // maxon's vendor id
    EXPECT_TRUE(r.contains(QStringLiteral("position not referenced"))) << r.toStdString();      // fresh from power-on
  }
  EXPECT_TRUE(row(QStringLiteral("Robot — OK: 3 drives ready on socketpair")).size() > 0)
      << preCheckRows().join('\n').toStdString();
  EXPECT_EQ(drives_->counters().emcys_sent, 0U);

  // Incremental encoders: no session starts unreferenced. The therapist confirms the reference pose.
  const QString unreferenced = row(QStringLiteral("Referencing — NOT READY: "));
  EXPECT_TRUE(unreferenced.contains(QStringLiteral("Drive shoulder, Drive elbow, Drive wrist not referenced")))
      << preCheckRows().join('\n').toStdString();
  EXPECT_TRUE(unreferenced.contains(QStringLiteral("shoulder 17.2°, elbow 57.3°, wrist 0.0°")))
      << unreferenced.toStdString();
  EXPECT_FALSE(page_->preCheck().ready());
  EXPECT_FALSE(button("sessionStart")->isEnabled());
  auto* confirm = find<QCheckBox>(QStringLiteral("sessionRobotConfirmReference"));
  ASSERT_TRUE(confirm->isVisible());
  confirm->setChecked(true);
  EXPECT_FALSE(row(QStringLiteral("Referencing — OK: ")).isEmpty()) << preCheckRows().join('\n').toStdString();
  EXPECT_TRUE(page_->preCheck().ready()) << preCheckRows().join('\n').toStdString();

  // The session: through the SessionService on the CanRobotBackend, as `session run --backend canopen`. The drives'
  // start-up runs off the GUI thread: right after Start the page answers, Start and the form are disabled, the busy
  // indicator shows, and no service exists yet (its result comes back through the event loop).
  QTest::mouseClick(button("sessionStart"), Qt::LeftButton);
  EXPECT_TRUE(page_->robotStarting());
  EXPECT_EQ(page_->service(), nullptr);
  EXPECT_FALSE(button("sessionStart")->isEnabled());
  EXPECT_FALSE(find<QComboBox>(QStringLiteral("sessionPatient"))->isEnabled());
  EXPECT_TRUE(find<QProgressBar>(QStringLiteral("sessionRobotProgress"))->isVisible());
  EXPECT_TRUE(find<QLabel>(QStringLiteral("sessionMessage"))->text().startsWith(QStringLiteral("Starting the robot")));
  ASSERT_TRUE(waitFor([this] { return !page_->robotStarting(); }));
  ASSERT_NE(page_->service(), nullptr) << find<QLabel>(QStringLiteral("sessionMessage"))->text().toStdString();
  EXPECT_EQ(page_->service()->clockMode(), session::ClockMode::Lockstep);
  EXPECT_TRUE(window_->emergencyStopButton()->isVisible());
  ASSERT_TRUE(waitForOutcome());
  const SessionOutcome& o = *page_->outcome();
  EXPECT_EQ(o.summary.status, session::SessionStatus::Completed);
  if (o.summary.status != session::SessionStatus::Completed)
    for (const auto& e : o.events) std::printf("event t=%.4f s %s: %s\n", e.t_s, e.code.c_str(), e.message.c_str());
  EXPECT_EQ(o.record.backend, "canopen");
  EXPECT_GT(page_->plot()->samplesShown(), 500u);
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 1);
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions WHERE backend = 'canopen' AND status = 'completed' AND patient_id = " +
                  std::to_string(patient_id_)),
            1);
  // The drives ended disabled with the brakes on; the page checks them again for the next session.
  for (int j = 0; j < kJoints; ++j) EXPECT_TRUE(drives_->brakeEngaged(j)) << j;
  ASSERT_TRUE(waitFor([this] { return !page_->robotCheckRunning() && page_->robotReport(); }));
  EXPECT_TRUE(page_->robotReport()->passed());
  // Referenced at that Start, and they stay so; the confirmation was for one session only.
  for (int j = 0; j < kJoints; ++j) EXPECT_TRUE(drives_->referenced(j)) << j;
  EXPECT_FALSE(confirm->isChecked());
  EXPECT_FALSE(row(QStringLiteral("Referencing — OK: every drive is referenced")).isEmpty())
      << preCheckRows().join('\n').toStdString();
}

// Logged off while the drives start up (on the worker thread): the service that comes back is not started for
// nobody; it ends without motion (stored as stopped, as any session that never started), the drives are left
// disabled with their brakes on.
TEST_F(SessionRobotTest, ALogOffDuringTheRobotsStartUpStartsNoSession) {
  ASSERT_NO_FATAL_FAILURE(makeBus(true));
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("short")));
  ASSERT_NO_FATAL_FAILURE(chooseRobot());
  ASSERT_TRUE(waitFor([this] { return !page_->robotCheckRunning() && page_->robotReport(); }));
  find<QCheckBox>(QStringLiteral("sessionRobotConfirmReference"))->setChecked(true);
  ASSERT_TRUE(waitFor([this] { return button("sessionStart")->isEnabled(); }));
  QTest::mouseClick(button("sessionStart"), Qt::LeftButton);
  ASSERT_TRUE(page_->robotStarting());
  ASSERT_TRUE(station_->logOff());
  ASSERT_TRUE(waitFor([this] { return !page_->robotStarting(); }));
  EXPECT_EQ(page_->service(), nullptr);
  EXPECT_EQ(station_->activeSession(), nullptr);
  EXPECT_TRUE(find<QLabel>(QStringLiteral("sessionMessage"))->text().contains(QStringLiteral("logged off")))
      << find<QLabel>(QStringLiteral("sessionMessage"))->text().toStdString();
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions WHERE status = 'completed'"), 0);
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions WHERE status = 'running'"), 0);
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_TRUE(drives_->brakeEngaged(j)) << j;
    EXPECT_NE(drives_->cia402State(j), DriveState::OperationEnabled) << j;
  }
}

TEST_F(SessionRobotTest, AbsentDrivesFailThePreCheckAndNothingStarts) {
  ASSERT_NO_FATAL_FAILURE(makeBus(false));
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("short")));
  ASSERT_NO_FATAL_FAILURE(chooseRobot());
  ASSERT_TRUE(waitFor([this] { return !page_->robotCheckRunning() && page_->robotReport(); }));
  EXPECT_FALSE(page_->preCheck().ready());
  const QString robot = row(QStringLiteral("Robot — NOT READY: "));
  EXPECT_TRUE(robot.contains(QStringLiteral("0 of 3 drives found on socketpair"))) << robot.toStdString();
  EXPECT_TRUE(robot.contains(QStringLiteral("node 1 does not answer"))) << robot.toStdString();
  EXPECT_TRUE(robot.contains(QStringLiteral("check again"))) << robot.toStdString();
  for (const char* joint : {"shoulder", "elbow", "wrist"})
    EXPECT_FALSE(row(QStringLiteral("Drive %1 — NOT READY: ").arg(QLatin1String(joint))).isEmpty()) << joint;
  EXPECT_FALSE(button("sessionStart")->isEnabled());
  QTest::mouseClick(button("sessionStart"), Qt::LeftButton);
  EXPECT_EQ(page_->service(), nullptr);
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 0);
}

TEST_F(SessionRobotTest, AFaultyDriveFailsThePreCheckWithItsFaultAndNothingStarts) {
  ASSERT_NO_FATAL_FAILURE(makeBus(true));
  hardware::canopen_sim::inject(*drives_, {hardware::canopen_sim::FailureKind::DriveFault, 1},
                                hardware::can::monotonicNowNs());
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("short")));
  ASSERT_NO_FATAL_FAILURE(chooseRobot());
  ASSERT_TRUE(waitFor([this] { return !page_->robotCheckRunning() && page_->robotReport(); }));
  EXPECT_FALSE(page_->preCheck().ready());
  // Only the elbow's drive fails, with its state and its fault code (0x2310, over-current).
  EXPECT_FALSE(row(QStringLiteral("Drive shoulder — OK: ")).isEmpty());
  EXPECT_FALSE(row(QStringLiteral("Drive wrist — OK: ")).isEmpty());
  const QString elbow = row(QStringLiteral("Drive elbow — NOT READY: "));
  EXPECT_TRUE(elbow.contains(QStringLiteral("CiA 402: fault"))) << elbow.toStdString();
  EXPECT_TRUE(elbow.contains(QStringLiteral("fault 0x2310"))) << elbow.toStdString();
  const QString robot = row(QStringLiteral("Robot — NOT READY: "));
  EXPECT_TRUE(robot.contains(QStringLiteral("3 of 3 drives found"))) << robot.toStdString();
  EXPECT_TRUE(robot.contains(QStringLiteral("Drive elbow: the drive is in fault"))) << robot.toStdString();
  EXPECT_FALSE(button("sessionStart")->isEnabled());
  QTest::mouseClick(button("sessionStart"), Qt::LeftButton);
  EXPECT_EQ(page_->service(), nullptr);
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 0);
  EXPECT_EQ(drives_->cia402State(1), DriveState::Fault) << "the check reads, never resets";
}

TEST_F(SessionRobotTest, TheRobotsRowsAndControlsSwitchToFrenchLive) {
  ASSERT_NO_FATAL_FAILURE(makeBus(true));
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("short")));
  ASSERT_NO_FATAL_FAILURE(chooseRobot());
  ASSERT_TRUE(waitFor([this] { return !page_->robotCheckRunning() && page_->robotReport(); }));
  EXPECT_EQ(button("sessionRobotCheck")->text(), QStringLiteral("Check the robot"));
  StationSettings s = station_->settings();
  s.language = QStringLiteral("fr");
  station_->setSettings(s);
  QCoreApplication::processEvents();  // LanguageChange events are posted
  EXPECT_EQ(button("sessionRobotCheck")->text(), QStringLiteral("Vérifier le robot"));
  EXPECT_TRUE(find<QLabel>(QStringLiteral("sessionRobotDescription"))
                  ->text()
                  .startsWith(QStringLiteral("Variateurs CANopen sur socketpair")));
  const QString elbow = row(QStringLiteral("Variateur coude — OK : "));
  EXPECT_TRUE(elbow.contains(QStringLiteral("CiA 402 : mise sous tension interdite")))
      << preCheckRows().join('\n').toStdString();
  s.language = QStringLiteral("en");
  station_->setSettings(s);
  QCoreApplication::processEvents();
  EXPECT_EQ(button("sessionRobotCheck")->text(), QStringLiteral("Check the robot"));
}

TEST_F(SessionRobotTest, TheRobotSettingIsAnAdminsCheckedAndKept) {
  auto* page = find<SettingsPage>(QStringLiteral("settings"));
  ASSERT_NE(page, nullptr);
  ASSERT_TRUE(window_->showPage(page));
  auto* kind = find<QComboBox>(QStringLiteral("robotBackendCombo"));
  auto* interface = find<QLineEdit>(QStringLiteral("robotInterfaceEdit"));
  auto* file = find<QLineEdit>(QStringLiteral("robotDeviceConfigEdit"));
  auto* period = find<QComboBox>(QStringLiteral("robotPeriodCombo"));
  auto* save = find<QPushButton>(QStringLiteral("robotSaveButton"));
  auto* status = find<QLabel>(QStringLiteral("robotStatus"));
  ASSERT_TRUE(kind && interface && file && period && save && status);
  // A therapist sees it, read-only.
  EXPECT_FALSE(kind->isEnabled());
  EXPECT_FALSE(save->isEnabled());
  EXPECT_TRUE(status->text().contains(QStringLiteral("Only an administrator"))) << status->text().toStdString();

  station_->logIn(AccessControl(station_->database()).login("admin", kPassword));
  page->activated();
  ASSERT_TRUE(kind->isEnabled());
  kind->setCurrentIndex(kind->findData(QStringLiteral("canopen")));
  EXPECT_TRUE(interface->isVisible());
  interface->setText(QStringLiteral("can1"));
  // A device file that does not load: said inline, nothing kept.
  file->setText(dir_.filePath(QStringLiteral("missing.json")));
  period->setCurrentIndex(period->findData(2));
  QTest::mouseClick(save, Qt::LeftButton);
  ASSERT_TRUE(waitFor([save] { return save->isEnabled(); }));  // read and approved on a worker
  EXPECT_TRUE(status->text().startsWith(QStringLiteral("Not saved: "))) << status->text().toStdString();
  EXPECT_TRUE(status->text().contains(QStringLiteral("missing.json"))) << status->text().toStdString();
  EXPECT_FALSE(station_->settings().robot.can);
  EXPECT_FALSE(QSettings().contains(QStringLiteral("robot/interface")));

  const QString device = QStringLiteral(ULEL_SOURCE_DIR "/hardware/examples/device-config.json");
  file->setText(device);
  QTest::mouseClick(save, Qt::LeftButton);
  ASSERT_TRUE(waitFor([save] { return save->isEnabled(); }));
  EXPECT_TRUE(status->text().startsWith(QStringLiteral("Saved: CANopen drives on can1")))
      << status->text().toStdString();
  EXPECT_TRUE(status->text().contains(QStringLiteral("therapists may run sessions on it")))
      << status->text().toStdString();
  const StationRobot expected{true, QStringLiteral("can1"), device, 2};
  EXPECT_EQ(station_->settings().robot, expected);

  // Kept: a new station on this computer has it, and its session screen offers and describes it.
  ASSERT_NO_FATAL_FAILURE(openStation());
  EXPECT_EQ(station_->settings().robot, expected);
  station_->logIn(AccessControl(station_->database()).login("anna", kPassword));
  SessionPage* session = nullptr;
  for (StationPage* pg : window_->pages())
    if (auto* s = qobject_cast<SessionPage*>(pg)) session = s;
  ASSERT_NE(session, nullptr);
  EXPECT_TRUE(session->robotChosen());
  const QString described = find<QLabel>(QStringLiteral("sessionRobotDescription"))->text();
  EXPECT_TRUE(described.contains(QStringLiteral("CANopen drives on can1"))) << described.toStdString();
  EXPECT_TRUE(described.contains(QStringLiteral("2 ms period"))) << described.toStdString();
  const auto request = session->request();
  ASSERT_TRUE(std::holds_alternative<CanRobotBackend>(request.backend));
  const auto& can = std::get<CanRobotBackend>(request.backend);
  EXPECT_EQ(can.can.interface, "can1");
  EXPECT_DOUBLE_EQ(can.can.robot.period_s, 0.002);
  EXPECT_TRUE(request.device.has_value()) << "the device file's configuration";
  // The admin's save approved the file: a therapist may run sessions on it (without, only ManageDeviceConfig may).
  EXPECT_EQ(count("SELECT COUNT(*) FROM approved_device_configs"), 1);
  const PreCheckItem access = checkSessionRequest(station_->database(), station_->actor(), request).access;
  EXPECT_TRUE(access.passed()) << access.text.toStdString();
  // A device file nobody approved (the settings pointed elsewhere by hand): refused, and why.
  {
    QFile original(device);
    ASSERT_TRUE(original.open(QIODevice::ReadOnly));
    QByteArray edited = original.readAll();
    edited.replace("\"max_session_s\": 3600.0", "\"max_session_s\": 1800.0");
    QFile copy(dir_.filePath(QStringLiteral("edited-device.json")));
    ASSERT_TRUE(copy.open(QIODevice::WriteOnly));
    copy.write(edited);
    copy.close();
    StationSettings by_hand = station_->settings();
    by_hand.robot.device_config = copy.fileName();
    station_->setSettings(by_hand);
    const PreCheckItem refused =
        checkSessionRequest(station_->database(), station_->actor(), session->request()).access;
    EXPECT_FALSE(refused.passed());
    EXPECT_TRUE(refused.text.contains(QStringLiteral("not approved"))) << refused.text.toStdString();
    by_hand.robot.device_config = device;
    station_->setSettings(by_hand);
  }

  // Back to the simulated arm only: the session screen no longer offers the robot.
  station_->logIn(AccessControl(station_->database()).login("admin", kPassword));
  auto* settings = find<SettingsPage>(QStringLiteral("settings"));
  settings->activated();
  auto* kind2 = find<QComboBox>(QStringLiteral("robotBackendCombo"));
  kind2->setCurrentIndex(kind2->findData(QStringLiteral("sim")));
  QTest::mouseClick(find<QPushButton>(QStringLiteral("robotSaveButton")), Qt::LeftButton);
  EXPECT_FALSE(station_->settings().robot.can);
  EXPECT_FALSE(session->robotChosen());
  EXPECT_EQ(QSettings().value(QStringLiteral("robot/backend")).toString(), QStringLiteral("sim"));
}

}  // namespace
}  // namespace ulel::app::testing
