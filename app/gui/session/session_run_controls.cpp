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
#include <QLocale>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <cmath>

#include "gui/session/live_plot.hpp"
#include "gui/session/session_alarms.hpp"
#include "gui/session/session_progress.hpp"
#include "text/enum_text.hpp"
#include "text/event_text.hpp"
#include "text/joint_text.hpp"
#include "ulel/session/command_rules.hpp"
#include "ulel/session/spasm_detector.hpp"
#include "ulel/sim/spasm_injection.hpp"

namespace ulel::app {

namespace {

using session::CommandRefusal;
using session::Phase;
using session::SessionCommand;

QString refusalText(SessionCommand c, CommandRefusal r) {
  StoredEvent e;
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

}  // namespace

bool SessionPage::finishing() const noexcept {
  const SessionController::Stage s = controller_->stage();
  return (s == SessionController::Stage::StoppingRobot || s == SessionController::Stage::Saving) && !discarding_;
}

void SessionPage::startSession() {
  if (service() || robotStarting() || controller_->busy()) return;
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
  // The controller's worker makes the service on a connection of its own: it validates and prepares again (a
  // second station may have taken the robot since) and stores nothing unless it all holds. For the station's
  // robot that is the drives' start-up (NMT, SDO configuration, referencing, switch-on with bounded waits),
  // seconds on a real bus. The page answers meanwhile; nothing moves until start(): the brakes stay on.
  starting_ = true;
  started_by_ = station().actor()->therapistId();
  message_ = std::holds_alternative<CanRobotBackend>(r.backend)
                 ? tr("Starting the robot: the drives are switched on with their brakes on; nothing moves yet.")
                 : tr("Preparing the session…");
  markField(SessionField::None);
  for (QWidget* w : std::initializer_list<QWidget*>{patient_, protocol_, backend_}) w->setEnabled(false);
  (void)controller_->prepare(station().database().path(), *station().actor(), std::move(r));
  showBackendRows();
  refreshButtons();
  refreshStatus();
}

void SessionPage::showPrepareError(const std::exception_ptr& error) {
  SessionField field = SessionField::None;
  const QString text = sessionErrorText(error, &field);
  markField(field);
  try {
    std::rethrow_exception(error);
  } catch (const SessionBackendError& e) {
    precheck_.backend = {PreCheckItem::Status::Failed, e.text()};
    message_ = tr("The robot is not ready: %1").arg(e.text());
    return;
  } catch (const SessionRequestError&) {
    message_ = text;
    return;
  } catch (const AccessError&) {
    message_ = text;
    return;
  } catch (...) {
  }
  message_ = tr("The session could not be prepared: %1").arg(text);
}

void SessionPage::sessionPrepared() {
  starting_ = false;
  if (!station().actor() || station().actor()->therapistId() != started_by_) {
    // Logged off (or another therapist logged in) during the start-up: no session for nobody. The service ends
    // Ready, without motion, and its end is stored (on the worker).
    discarding_ = true;
    controller_->finish();
    message_ = tr("The session was not started: the therapist logged off while the robot started up.");
    refreshButtons();
    refreshStatus();
    return;
  }
  {
    const QSignalBlocker quiet(robot_reference_);
    robot_reference_->setChecked(false);  // a confirmation is for this session's start only
  }
  SessionService* const svc = service();
  station().setActiveSession(svc);
  outcome_.reset();
  outcome_box_->setVisible(false);
  alarms_->clear();
  plot_->clear();
  const SessionSetup& setup = svc->setup();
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
  progress_ = std::make_unique<SessionProgressTracker>(svc->prescription(), *setup.trajectory);
  display_dropped_reported_ = 0;
  last_t_s_ = 0.0;
  message_.clear();
  setFormEnabled(false);
  const CommandRefusal refusal = controller_->start();
  if (refusal != CommandRefusal::None) showRefusal(SessionCommand::Start, refusal);
  timer_.start();
  showBackendRows();
  refreshButtons();
  refreshStatus();
}

void SessionPage::command(SessionCommand c) {
  SessionService* const svc = service();
  if (svc == nullptr) return;
  if (finishing()) {
    // The engine has ended; while the worker stops the robot, the emergency stop is still taken (the service
    // answers at once and the brakes are already being engaged): nothing to show over the busy state.
    if (c == SessionCommand::EmergencyStop) (void)svc->emergencyStop();
    return;
  }
  CommandRefusal r = CommandRefusal::None;
  switch (c) {
    case SessionCommand::Pause:
      r = svc->pause();
      break;
    case SessionCommand::Resume:
      r = svc->resume();
      break;
    case SessionCommand::Stop:
      r = svc->stop();
      break;
    case SessionCommand::EmergencyStop:
      r = svc->emergencyStop();
      break;
    case SessionCommand::Start:
      r = svc->start();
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
  SessionService* const svc = service();
  if (svc == nullptr || finishing() || discarding_) return;
  samples_.clear();
  events_.clear();
  svc->drainTelemetry(samples_);
  svc->drainEvents(events_);
  // The decimation the service's display tap uses (every 10th cycle at 1 ms, every cycle at 10 ms).
  plot_->append(samples_.data(), samples_.size(), svc->displayStride());
  for (const auto& s : samples_) progress_->add(s);
  if (!samples_.empty()) last_t_s_ = samples_.back().t_s;
  for (const auto& e : events_) {
    (void)alarms_->add(e);
    // A command the RT thread refused (the phase changed after the button was pressed).
    if (e.code == session::EventCode::CommandRefused) showRefusal(e.command, e.refusal);
  }
  // In real time, a display sample the GUI did not take in time is a timing alarm (lockstep runs
  // faster than any display: there the plots show what they can, by design).
  const std::uint64_t dropped = svc->droppedDisplaySamples();
  if (svc->clockMode() == session::ClockMode::WallClock && dropped > display_dropped_reported_) {
    alarms_->addTiming(last_t_s_, tr("The display missed %n telemetry samples", nullptr,
                                     static_cast<int>(dropped - display_dropped_reported_)));
    display_dropped_reported_ = dropped;
  }
  plot_->refresh();
  refreshButtons();
  refreshStatus();
  // Ended: everything it sent is drained (the tap's rings only fill before the end). The worker stops the
  // robot and stores the end.
  if (svc->state() == ServiceState::Ended && samples_.empty() && events_.empty()) finishSession();
}

void SessionPage::finishSession() {
  timer_.stop();
  controller_->finish();
  refreshButtons();
  refreshStatus();
}

void SessionPage::showFinishStage(SessionController::Stage stage) {
  if (discarding_) return;
  if (stage == SessionController::Stage::StoppingRobot) message_ = tr("Stopping the robot…");
  if (stage == SessionController::Stage::Saving) message_ = tr("Saving the session…");
  refreshButtons();
  refreshStatus();
}

void SessionPage::sessionEnded(const std::optional<SessionOutcome>& outcome, const QString& error) {
  station().setActiveSession(nullptr);
  progress_.reset();
  setFormEnabled(true);
  if (discarding_) {  // a session that never started, for a therapist gone: no outcome to show
    discarding_ = false;
    refreshButtons();
    refreshStatus();
    return;
  }
  outcome_ = outcome;
  message_.clear();
  if (!error.isEmpty())
    message_ = tr("The end of the session could not be stored: %1. The next start of the station marks it "
                  "interrupted.")
                   .arg(error);
  robot_report_.reset();
  if (robotChosen()) checkRobot();  // the drives as the session left them
  if (outcome_) showOutcome();
  refreshButtons();
  refreshStatus();
  Q_EMIT sessionFinished();
}

void SessionPage::refreshButtons() {
  SessionService* const svc = service();
  const bool stopping = controller_->stage() == SessionController::Stage::StoppingRobot;
  const bool live = svc != nullptr && !finishing() && !discarding_ &&
                    (svc->state() == ServiceState::Ready || svc->state() == ServiceState::Running);
  const bool busy = svc != nullptr || robotStarting() || controller_->busy();
  start_->setEnabled(!busy && precheck_.ready());
  start_->setToolTip(start_->isEnabled() || busy ? QString() : tr("The pre-check has not passed"));
  busy_->setVisible(robotStarting() || finishing());
  const Phase phase = svc != nullptr ? svc->phase() : Phase::Idle;
  // The engine's own rule table (command_rules.hpp) says which command applies in this phase.
  auto apply = [&](QPushButton* b, SessionCommand c) {
    const CommandRefusal r = svc == nullptr ? CommandRefusal::NotStarted
                             : !live        ? CommandRefusal::SessionEnded
                                            : session::commandRefusal(c, phase);
    b->setEnabled(r == CommandRefusal::None);
    b->setToolTip(r == CommandRefusal::None ? QString() : refusalText(c, r));
  };
  apply(pause_, SessionCommand::Pause);
  apply(resume_, SessionCommand::Resume);
  apply(stop_, SessionCommand::Stop);
  // Live until the drives report disabled: while the worker stops the robot too.
  estop_->setEnabled(live || (stopping && svc != nullptr && !svc->backendStopped()));
}

void SessionPage::refreshStatus() {
  SessionService* const svc = service();
  if (svc != nullptr && progress_) {
    const SessionProgress p = progress_->progress();
    phase_->setText(tr("Phase: %1").arg(phaseText(svc->phase())));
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
  if (svc != nullptr) {
    t = tr("Display: %1 samples shown, %2 missed; events dropped: %3. Clock: %4.")
            .arg(plot_->samplesShown())
            .arg(plot_->missedSamples())
            .arg(svc->droppedDisplayEvents())
            .arg(svc->clockMode() == session::ClockMode::WallClock ? tr("real time (1 kHz)") : tr("lockstep (test)"));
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

}  // namespace ulel::app
