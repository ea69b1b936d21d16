#pragma once
// The session screen on the station's robot for the tests that need its timing: three simulated drives on
// the SYNC clock (lockstep), in their own thread, on one end of socketpair(AF_UNIX, SOCK_SEQPACKET); the page's
// bus is the other end (SessionPage::setRobotBus), dup()ed for the check and the session. And a 10 ms QTimer
// that measures the longest gap between two of its ticks: how long the GUI's event loop did not answer.
#include <sys/socket.h>
#include <unistd.h>

#include <QCheckBox>
#include <QElapsedTimer>
#include <QTimer>
#include <algorithm>
#include <memory>

#include "session_gui_helpers.hpp"
#include "ulel/hardware/canopen_robot.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"
#include "ulel/sim/human_arm.hpp"

namespace ulel::app::testing {

/// Ticks every 10 ms on the GUI thread from start() to stop(); maxGap_ms(): the longest time between two ticks.
class TickGapMeter {
 public:
  TickGapMeter() {
    timer_.setInterval(10);
    timer_.setTimerType(Qt::PreciseTimer);
    QObject::connect(&timer_, &QTimer::timeout, [this] { tick(); });
  }
  void start() {
    clock_.start();
    last_ms_ = 0;
    max_gap_ms_ = 0;
    ticks_ = 0;
    timer_.start();
  }
  void stop() {
    tick();  // the time since the last tick counts too
    timer_.stop();
  }
  [[nodiscard]] qint64 maxGap_ms() const noexcept { return max_gap_ms_; }
  [[nodiscard]] int ticks() const noexcept { return ticks_; }

 private:
  void tick() {
    const qint64 now = clock_.elapsed();
    max_gap_ms_ = std::max(max_gap_ms_, now - last_ms_);
    last_ms_ = now;
    ++ticks_;
  }
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 last_ms_ = 0, max_gap_ms_ = 0;
  int ticks_ = 0;
};

class SessionRobotFixture : public SessionGuiTest {
 protected:
  void TearDown() override {
    if (drives_) drives_->stop();
    drives_.reset();
    SessionGuiTest::TearDown();
    if (master_fd_ >= 0) ::close(master_fd_);
  }

  /// The simulated drives (P-1's arm, standing at the device's reference pose) on the socketpair.
  void makeDrives() {
    int fds[2];
    ASSERT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0);
    master_fd_ = fds[0];
    hardware::canopen_sim::SimulatedDrivesConfig dc;
    dc.plant.arm = sim::HumanArmConfig::fromAnthropometry(1.70, 68.0);
    dc.q0_rad = hardware::CanopenRobotConfig{}.reference_pose_rad;
    dc.sync_clock = true;
    drives_ = std::make_unique<hardware::canopen_sim::SimulatedDrives>(hardware::can::SocketCanTransport::adopt(fds[1]),
                                                                       dc, hardware::can::monotonicNowNs());
    drives_->start();
  }

  /// The station's robot on "socketpair" at this control period, chosen and checked, its pose confirmed.
  void chooseRobot(int period_ms) {
    const int fd = master_fd_;
    page_->setRobotBus([fd] { return hardware::can::SocketCanTransport::adopt(::dup(fd)); }, true);
    StationSettings s = station_->settings();
    s.robot.can = true;
    s.robot.interface = QStringLiteral("socketpair");
    s.robot.period_ms = period_ms;
    station_->setSettings(s);
    ASSERT_TRUE(page_->robotChosen());
    ASSERT_TRUE(waitFor([this] { return !page_->robotCheckRunning() && page_->robotReport(); }));
    find<QCheckBox>(QStringLiteral("sessionRobotConfirmReference"))->setChecked(true);
  }

  std::unique_ptr<hardware::canopen_sim::SimulatedDrives> drives_;
  int master_fd_ = -1;
};

}  // namespace ulel::app::testing
