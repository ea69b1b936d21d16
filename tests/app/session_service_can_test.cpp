// The SessionService on the real robot's backend (CanRobotBackend): the CANopen master against the
// simulated drives (SimulatedDrives on the SYNC clock, in their own thread) on a socketpair, in lockstep.
// A whole session is stored like a simulated one, starts from the pose the drives MEASURE (not the
// protocol's rest pose), and matches the same session on the simulated robot started there; each injected
// drive failure ends in the master's safe stop and the engine's, stored as session events with their codes.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

#include "access/access_control.hpp"
#include "cli/session_field_flags.hpp"
#include "cli_fixture.hpp"
#include "session/can_backend_choice.hpp"
#include "session/session_service.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/device_lock.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/hardware/canopen_robot.hpp"
#include "ulel/hardware/canopen_sim/failure_injection.hpp"
#include "ulel/hardware/canopen_sim/simulated_drives.hpp"
#include "ulel/protocols/protocol_file.hpp"
#include "ulel/sim/human_arm.hpp"

namespace ulel::test {
namespace {

using app::SessionService;
using hardware::canopen_sim::FailureKind;
using session::CommandRefusal;
using session::Phase;
using namespace std::chrono_literals;

constexpr const char* kPassword = "correct horse battery";

class SessionServiceCanTest : public CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    addPatient("P-1");
    for (const auto& [id, reps] : {std::pair{"short", "1"}, std::pair{"long", "20"}}) {
      const auto r =
          ulel({"protocol", "add", "--id", id, "--name", id, "--joint", "elbow:30:80:8", "--repetitions", reps});
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    db_conn_ = std::make_unique<database::Database>(db_);
    app::AccessControl access(*db_conn_, database::PasswordCost::Minimum);
    (void)access.addAccount(app::Actor::setupMode(), {"admin", "Admin", kPassword, database::Role::Admin});
    const app::Actor admin = access.login("admin", kPassword);
    (void)access.addAccount(admin, {"anna", "Anna", kPassword, database::Role::Therapist});
    actor_ = std::make_unique<app::Actor>(access.login("anna", kPassword));
    rest_ = protocols::parseProtocol(database::ProtocolStore(*db_conn_).get("short").document_json).rest_pose_rad;
    // Where the arm is when the session starts: not the rest pose (the ramp-in has to start here).
    start_ = rest_ + Vec3(0.05, 0.12, -0.04);
  }
  void TearDown() override {
    if (drives_) drives_->stop();
    drives_.reset();
    if (master_fd_ >= 0) ::close(master_fd_);
    actor_.reset();
    db_conn_.reset();
    CliFixture::TearDown();
  }

  // The drives carry the arm the simulated robot carries for P-1 (1.71 m, 74 kg), parked at start_. gap_ns:
  // the master's silence (wall time) after which the drives' clock follows CLOCK_MONOTONIC.
  void startDrives(std::int64_t gap_ns = hardware::canopen_sim::kSyncClockGapNs) {
    int fds[2];
    ASSERT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0);
    master_fd_ = fds[0];
    hardware::canopen_sim::SimulatedDrivesConfig dc;
    dc.plant.arm = sim::HumanArmConfig::fromAnthropometry(1.71, 74.0);
    dc.q0_rad = start_;
    dc.sync_clock = true;
    dc.sync_clock_gap_ns = gap_ns;
    drives_ = std::make_unique<hardware::canopen_sim::SimulatedDrives>(hardware::can::SocketCanTransport::adopt(fds[1]),
                                                                       dc, hardware::can::monotonicNowNs());
    drives_->start();
  }

  // confirm: the therapist confirms that the arm is at the reference pose, here the drives' arm's start_
  // (the incremental encoders are referenced there before the session).
  app::SessionRequest canRequest(const std::string& protocol, bool confirm = true) const {
    app::SessionRequest r;
    r.patient_identifier = "P-1";
    r.protocol_id = protocol;
    r.clock = session::ClockMode::Lockstep;
    app::CanRobotBackend can;
    can.can.interface = "socketpair";
    can.drives_on_sync_clock = true;
    can.confirm_reference_pose = confirm;
    can.can.robot.reference_pose_rad = start_;
    const int fd = master_fd_;  // a duplicate per session: the drives stay on the bus between sessions
    can.open_bus = [fd] { return hardware::can::SocketCanTransport::adopt(::dup(fd)); };
    r.backend = can;
    return r;
  }

  long long count(const std::string& sql) const {
    database::Statement q(*db_conn_, sql);
    return q.step() ? q.columnInt64(0) : -1;
  }

  static bool waitForPhase(const SessionService& s, Phase phase, std::chrono::seconds timeout = 120s) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (s.phase() == phase) return true;
      std::this_thread::sleep_for(200us);
    }
    return false;
  }

  std::unique_ptr<database::Database> db_conn_;
  std::unique_ptr<app::Actor> actor_;
  std::unique_ptr<hardware::canopen_sim::SimulatedDrives> drives_;
  int master_fd_ = -1;
  Vec3 rest_ = Vec3::Zero(), start_ = Vec3::Zero();
};

TEST_F(SessionServiceCanTest, AWholeLockstepSessionOverCanIsStoredAndStartsFromTheMeasuredPose) {
  startDrives();
  app::SessionOutcome can;
  {
    SessionService service(*db_conn_, *actor_, canRequest("short"));
    // The station's device lock names the bus while the session lives.
    EXPECT_THROW((void)database::DeviceLock::acquire(db_, "canopen", "socketpair", "test"), database::DeviceBusyError);
    ASSERT_EQ(service.start(), CommandRefusal::None);
    can = service.finish();
  }
  drives_->stop();
  ASSERT_EQ(can.summary.status, session::SessionStatus::Completed);
  EXPECT_EQ(can.record.backend, "canopen");
  EXPECT_NO_THROW((void)database::DeviceLock::acquire(db_, "canopen", "socketpair", "test")) << "released at the end";
  EXPECT_EQ(can.record.samples_stored, (can.summary.samples + 9) / 10);
  EXPECT_FALSE(std::isnan(can.summary.rte_percent[1]));
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_EQ(drives_->cia402State(j), session::DriveState::SwitchOnDisabled) << j;
    EXPECT_TRUE(drives_->brakeEngaged(j)) << j;
  }

  // The pre-checks fault a session whose trajectory does not start within start_tolerance_rad of the arm:
  // the arm was farther than that from the rest pose, so the trajectory was planned from the measured pose.
  ASSERT_GT((start_ - rest_).cwiseAbs().maxCoeff(), 2.0 * session::EngineConfig{}.start_tolerance_rad);
  EXPECT_FALSE(std::any_of(can.events.begin(), can.events.end(),
                           [](const database::StoredEvent& e) { return e.code == "prechecks.not_at_start"; }));
  // The same session on the simulated robot, its arm started where the drives' arm was.
  app::SessionRequest sim;
  sim.patient_identifier = "P-1";
  sim.protocol_id = "short";
  app::SimulatedArmBackend arm;
  arm.start_pose_rad = start_;
  sim.backend = arm;
  const auto run = [&](const app::SessionRequest& r) {
    SessionService service(*db_conn_, *actor_, r);
    EXPECT_EQ(service.start(), CommandRefusal::None);
    return service.finish();
  };
  const app::SessionOutcome direct = run(sim);
  ASSERT_EQ(direct.summary.status, session::SessionStatus::Completed);
  EXPECT_EQ(can.summary.samples, direct.summary.samples);

  // Differences: the drives' per-mille torque resolution and the periods of zero torque while each drive
  // switches to Operation enabled.
  for (int j = 0; j < kJoints; ++j) {
    std::printf("joint %d: RTE %.4f / %.4f %%, MCV %.4f / %.4f N·m\n", j, can.summary.rte_percent[j],
                direct.summary.rte_percent[j], can.summary.mcv_Nm[j], direct.summary.mcv_Nm[j]);
    if (std::isnan(direct.summary.rte_percent[j])) {
      EXPECT_TRUE(std::isnan(can.summary.rte_percent[j])) << j;
      continue;
    }
    EXPECT_NEAR(can.summary.rte_percent[j], direct.summary.rte_percent[j], 0.05) << j;
    EXPECT_NEAR(can.summary.mcv_Nm[j], direct.summary.mcv_Nm[j], 0.02 * direct.summary.mcv_Nm[j] + 0.01) << j;
  }
  // Stored like the simulated one: the same events, code by code.
  ASSERT_EQ(can.events.size(), direct.events.size());
  for (std::size_t i = 0; i < can.events.size(); ++i) EXPECT_EQ(can.events[i].code, direct.events[i].code) << i;
}

TEST_F(SessionServiceCanTest, ASessionLeftWaitingLongerThanTheDrivesConsumerTimeStillStartsAndCompletes) {
  // The drives' clock follows the wall clock once the master has been silent for 1 s, as a real drive's does:
  // a master that left the bus alone between activation and the first cycle would have the drives' heartbeat
  // consumer (0x1016) expire, the drives quick-stop (0x6007) and send EMCY 0x8130, and the session fault at Start.
  startDrives(1'000'000'000);
  SessionService service(*db_conn_, *actor_, canRequest("short"));
  ASSERT_EQ(service.state(), app::ServiceState::Ready);
  // The therapist waits: the 1 s, then three consumer times of the drives' own clock go by before Start.
  const std::int64_t consumer_ns = hardware::CanopenRobotConfig{}.drive_consumer_ms * 1'000'000LL;
  const std::int64_t ready_at_ns = drives_->now();
  const auto give_up = std::chrono::steady_clock::now() + 120s;
  while (drives_->now() - ready_at_ns < 1'000'000'000 + 3 * consumer_ns && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(1ms);
  ASSERT_GE(drives_->now() - ready_at_ns, 1'000'000'000 + 3 * consumer_ns);
  EXPECT_EQ(service.state(), app::ServiceState::Ready);
  EXPECT_EQ(drives_->counters().master_heartbeat_timeouts, 0U);
  EXPECT_EQ(drives_->counters().emcys_sent, 0U);
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_EQ(drives_->cia402State(j), session::DriveState::SwitchedOn) << j;
    EXPECT_TRUE(drives_->brakeEngaged(j)) << j << ": brakes on while waiting";
  }
  ASSERT_EQ(service.start(), CommandRefusal::None);
  const app::SessionOutcome o = service.finish();
  drives_->stop();
  EXPECT_EQ(o.summary.status, session::SessionStatus::Completed);
  EXPECT_EQ(o.record.status, session::SessionStatus::Completed);
  EXPECT_EQ(drives_->counters().master_heartbeat_timeouts, 0U);
  EXPECT_FALSE(std::any_of(o.events.begin(), o.events.end(), [](const database::StoredEvent& e) {
    return e.kind == session::EventKind::SafetyTrip;
  })) << "no pre-check failure, no backend-health trip";
  if (o.summary.status != session::SessionStatus::Completed)
    for (const auto& e : o.events) std::printf("event t=%.4f s %s: %s\n", e.t_s, e.code.c_str(), e.message.c_str());
}

TEST_F(SessionServiceCanTest, APoseOutsideTheSessionRangeIsRefusedAndTheDrivesAreSwitchedOffAgain) {
  // The elbow within its limit switches (a valid reference pose) but inside the safety margin before them.
  start_ = rest_;
  start_[1] = model::defaultDeviceConfig().joints[1].q_max_rad - 0.01;
  startDrives();
  try {
    SessionService refused(*db_conn_, *actor_, canRequest("short"));
    ADD_FAILURE() << "expected a SessionRequestError";
  } catch (const app::SessionRequestError& e) {
    EXPECT_EQ(e.field(), app::SessionField::StartPose);
    EXPECT_EQ(e.code(), "session.start_pose.outside_range");
  }
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 0);
  EXPECT_NO_THROW((void)database::DeviceLock::acquire(db_, "canopen", "socketpair", "test"));
  drives_->stop();
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_EQ(drives_->cia402State(j), session::DriveState::SwitchOnDisabled) << j;
    EXPECT_TRUE(drives_->brakeEngaged(j)) << j;
  }
}

TEST_F(SessionServiceCanTest, AnEmergencyStopEndsWithTheBrakesEngagedWhateverTheDrivesQuickStopOption) {
  // 0x605A = 2 (ramp, then Switch on disabled) and 6 (ramp, then stay in Quick stop active): either way the
  // e-stop ends with every brake engaged in time, without the engine's brake-not-engaged alarm.
  for (const std::int16_t option : {std::int16_t{2}, std::int16_t{6}}) {
    SCOPED_TRACE(option);
    startDrives();
    app::SessionRequest r = canRequest("long");
    std::get<app::CanRobotBackend>(r.backend).can.robot.quick_stop_option = option;
    SessionService service(*db_conn_, *actor_, r);
    ASSERT_EQ(service.start(), CommandRefusal::None);
    ASSERT_TRUE(waitForPhase(service, Phase::Exercise));
    EXPECT_EQ(service.emergencyStop(), CommandRefusal::None);
    const app::SessionOutcome o = service.finish();
    drives_->stop();
    EXPECT_NE(o.summary.status, session::SessionStatus::Completed);
    EXPECT_TRUE(std::any_of(o.events.begin(), o.events.end(),
                            [](const database::StoredEvent& e) { return e.command == "emergency-stop"; }));
    for (const auto& e : o.events) EXPECT_NE(e.code, "safety.brake_not_engaged") << e.t_s << " s: " << e.message;
    for (int j = 0; j < kJoints; ++j) {
      EXPECT_EQ(drives_->cia402State(j), session::DriveState::SwitchOnDisabled) << j;
      EXPECT_TRUE(drives_->brakeEngaged(j)) << j;
    }
    drives_.reset();
  }
}

// No session starts unreferenced: drives fresh from power-on (incremental encoders) refuse a session without the
// therapist's confirmation of the reference pose, naming the joint and what to do; nothing is stored and the drives
// are left disabled. Confirmed, the session runs and the drives stay referenced: the next session, by a new master
// on the same drives, needs no confirmation.
TEST_F(SessionServiceCanTest, UnreferencedDrivesRefuseTheSessionUntilTheReferencePoseIsConfirmed) {
  startDrives();
  try {
    SessionService refused(*db_conn_, *actor_, canRequest("short", false));
    FAIL() << "expected a SessionRequestError";
  } catch (const app::SessionRequestError& e) {
    const std::string text = e.text().toStdString();
    EXPECT_NE(text.find("shoulder drive (node 1) is not referenced"), std::string::npos) << text;
    EXPECT_NE(text.find("confirm it"), std::string::npos) << text;  // what to do, in the domain's words
    EXPECT_EQ(text.find("--"), std::string::npos) << "no command-line flag in the service's text: " << text;
    EXPECT_EQ(e.field(), app::SessionField::ReferencePose);
    EXPECT_EQ(e.code(), "session.reference.not_referenced");
    // The command line names its option for the field.
    EXPECT_EQ(app::sessionUsageError(e, true).text().toStdString(), "--confirm-reference-pose: " + text);
  }
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 0);
  EXPECT_NO_THROW((void)database::DeviceLock::acquire(db_, "canopen", "socketpair", "test"));
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_FALSE(drives_->referenced(j)) << j;
    EXPECT_EQ(drives_->cia402State(j), session::DriveState::SwitchOnDisabled) << j;
  }
  const app::SessionOutcome first = [&] {
    SessionService service(*db_conn_, *actor_, canRequest("short", true));
    EXPECT_EQ(service.start(), CommandRefusal::None);
    return service.finish();
  }();
  EXPECT_EQ(first.summary.status, session::SessionStatus::Completed);
  for (int j = 0; j < kJoints; ++j) EXPECT_TRUE(drives_->referenced(j)) << j;
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 1);
  EXPECT_FALSE(std::any_of(first.events.begin(), first.events.end(),
                           [](const database::StoredEvent& e) { return e.code == "prechecks.not_referenced"; }));
  // The next session at once (well within the drives' 30 s SYNC-clock gap): its master's start-up resets the drives'
  // communication, and their clock follows CLOCK_MONOTONIC again until its first SYNC, so boot-ups, heartbeats and
  // the CiA 402 transitions come as from real drives (before, the clock stood at the last session's last SYNC and
  // this start-up timed out).
  const app::SessionOutcome second = [&] {
    SessionService service(*db_conn_, *actor_, canRequest("short", false));
    EXPECT_EQ(service.start(), CommandRefusal::None);
    return service.finish();
  }();
  EXPECT_EQ(second.summary.status, session::SessionStatus::Completed);
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 2);
  for (int j = 0; j < kJoints; ++j) EXPECT_TRUE(drives_->referenced(j)) << j;
}

// A homing error on a drive: the session is refused with the drive named, nothing stored.
TEST_F(SessionServiceCanTest, AHomingErrorRefusesTheSessionNamingTheDrive) {
  startDrives();
  hardware::canopen_sim::inject(*drives_, hardware::canopen_sim::parseFailure("homing-error:2", {1, 2, 3}), 0);
  try {
    SessionService refused(*db_conn_, *actor_, canRequest("short", true));
    FAIL() << "expected a SessionBackendError";
  } catch (const app::SessionBackendError& e) {
    const std::string text = e.text().toStdString();
    EXPECT_NE(text.find("homing error"), std::string::npos) << text;
    EXPECT_NE(text.find("node 2"), std::string::npos) << text;
  }
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 0);
  EXPECT_FALSE(drives_->referenced(1));
}

TEST_F(SessionServiceCanTest, LockstepWithDrivesOnTheirOwnClockIsRefused) {
  startDrives();
  app::SessionRequest r = canRequest("short");
  std::get<app::CanRobotBackend>(r.backend).drives_on_sync_clock = false;
  try {
    SessionService refused(*db_conn_, *actor_, r);
    ADD_FAILURE() << "expected a SessionRequestError";
  } catch (const app::SessionRequestError& e) {
    EXPECT_EQ(e.field(), app::SessionField::ClockMode);
    EXPECT_EQ(e.code(), "session.clock.lockstep_needs_sync_drives");
  }
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 0);
  EXPECT_EQ(drives_->nmtState(0), hardware::canopen::NmtState::PreOperational) << "the drives were not touched";
}

// The station's robot always runs on its device file, a configuration other than the built-in default, which needs
// ManageDeviceConfig (admins). An admin's approval of the file (AccessControl::approveDeviceConfig, what Settings do
// on saving the station's robot) lets a therapist run sessions on exactly that file: a re-indented copy still, an
// edited one no longer; a refusal stores nothing and says why.
TEST_F(SessionServiceCanTest, ATherapistRunsTheRobotOnItsDeviceFileOnceAnAdminApprovedItAndNotOnceItIsEdited) {
  startDrives();
  std::ifstream example(std::string(ULEL_SOURCE_DIR) + "/hardware/examples/device-config.json");
  ASSERT_TRUE(example.good());
  std::stringstream read;
  read << example.rdbuf();
  std::string text = read.str();
  // The example's own CAN side is the thesis's EPOS2 drives; the simulated drives here are EPOS4s on a socketpair.
  const std::size_t can_at = text.find(",\n  \"can\": {");
  ASSERT_NE(can_at, std::string::npos);
  text.replace(can_at, std::string::npos,
               ",\n  \"can\": {\"interface\": \"socketpair\", \"max_missed_cycles\": 3}\n}\n");
  const auto write = [&](const std::string& name, const std::string& content) {
    std::ofstream(path(name)) << content;
    return path(name);
  };
  std::string reindented = text;
  for (std::size_t at = 0; (at = reindented.find('\n', at)) != std::string::npos; at += 3)
    reindented.insert(at + 1, "  ");
  std::string edited = text;
  edited.replace(edited.find("\"max_missed_cycles\": 3"), 22, "\"max_missed_cycles\": 4");
  const std::string file = write("station-device.json", text);
  // The request the station makes from its settings: the device file's model and CAN side, then the test's bus.
  const auto requestOn = [&](const std::string& device_file) {
    app::SessionRequest r = canRequest("short");
    app::CanBackendChoice choice;
    choice.device_config_path = device_file;
    choice.drives_on_sync_clock = true;
    app::SessionRequest loaded;
    app::applyCanBackendChoice(choice, loaded);
    EXPECT_TRUE(loaded.device.has_value());
    r.device = loaded.device;
    auto& can = std::get<app::CanRobotBackend>(r.backend);
    const Vec3 reference = can.can.robot.reference_pose_rad;
    can.can = std::get<app::CanRobotBackend>(loaded.backend).can;
    can.can.robot.reference_pose_rad = reference;
    return r;
  };
  const auto refusal = [&](const app::SessionRequest& r) -> std::string {
    try {
      SessionService service(*db_conn_, *actor_, r);
    } catch (const app::AccessDenied& e) {
      return e.what();
    }
    return "(not refused)";
  };
  const std::string before = refusal(requestOn(file));
  EXPECT_NE(before.find("not approved"), std::string::npos) << before;
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 0);
  EXPECT_FALSE(drives_->referenced(0)) << "refused before the drives were touched";

  app::AccessControl access(*db_conn_, database::PasswordCost::Minimum);
  const std::string document = std::get<app::CanRobotBackend>(requestOn(file).backend).can.document;
  EXPECT_THROW(access.approveDeviceConfig(*actor_, document), app::AccessDenied) << "a therapist may not approve";
  access.approveDeviceConfig(access.login("admin", kPassword), document);
  EXPECT_EQ(count("SELECT COUNT(*) FROM audit_log WHERE action = 'device_config.approve'"), 1);

  const app::SessionOutcome o = [&] {
    SessionService service(*db_conn_, *actor_, requestOn(write("reindented.json", reindented)));
    EXPECT_EQ(service.start(), CommandRefusal::None);
    return service.finish();
  }();
  EXPECT_EQ(o.summary.status, session::SessionStatus::Completed);
  EXPECT_EQ(o.record.backend, "canopen");

  const std::string after_edit = refusal(requestOn(write("edited.json", edited)));
  EXPECT_NE(after_edit.find("not approved"), std::string::npos) << after_edit;
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 1);
  // A request whose device is not its document's (the model changed after loading) is not covered by the approval.
  app::SessionRequest changed = requestOn(file);
  changed.device->max_session_s = 1800.0;
  EXPECT_NE(refusal(changed).find("may not"), std::string::npos);
}

struct FailureCase {
  FailureKind kind;
  int drive;
  bool joint_event;  // the backend-health trip names the drive's joint
};

class SessionServiceCanFailure : public SessionServiceCanTest, public ::testing::WithParamInterface<FailureCase> {};

TEST_P(SessionServiceCanFailure, EndsInTheSafeStopAndIsStoredWithItsEventCodes) {
  const FailureCase c = GetParam();
  startDrives();
  SessionService service(*db_conn_, *actor_, canRequest("long"));
  ASSERT_EQ(service.start(), CommandRefusal::None);
  ASSERT_TRUE(waitForPhase(service, Phase::Exercise));
  hardware::canopen_sim::inject(*drives_, {c.kind, c.drive}, drives_->now());
  ASSERT_TRUE(service.waitUntilEnded(120s));
  const app::SessionOutcome o = service.finish();
  drives_->stop();
  EXPECT_EQ(o.summary.status, session::SessionStatus::Faulted);
  EXPECT_EQ(o.record.status, session::SessionStatus::Faulted);
  // The stored trip: code safety.backend_health (the engine's safe stop on the master's unhealthy sample).
  const auto trip = std::find_if(o.events.begin(), o.events.end(), [](const database::StoredEvent& e) {
    return e.kind == session::EventKind::SafetyTrip;
  });
  ASSERT_NE(trip, o.events.end());
  EXPECT_EQ(trip->code, "safety.backend_health") << trip->message;
  if (c.joint_event) {
    EXPECT_EQ(trip->joint, c.drive) << trip->message;
  }
  // Faulted with the brakes on: the transition is stored with its code, and the drives hold the arm.
  EXPECT_TRUE(std::any_of(o.events.begin(), o.events.end(), [](const database::StoredEvent& e) {
    return e.code == "transition" && e.to_phase == "faulted";
  }));
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_TRUE(drives_->brakeEngaged(j)) << j;
    const auto s = drives_->cia402State(j);
    EXPECT_TRUE(s == session::DriveState::QuickStopActive || s == session::DriveState::SwitchOnDisabled ||
                s == session::DriveState::Fault)
        << j << ": " << toString(s);
  }
}

INSTANTIATE_TEST_SUITE_P(Failures, SessionServiceCanFailure,
                         ::testing::Values(FailureCase{FailureKind::DriveFault, 1, true},
                                           FailureCase{FailureKind::Emcy, 2, true},
                                           FailureCase{FailureKind::HeartbeatLoss, 0, false},
                                           FailureCase{FailureKind::BusOff, 0, false}),
                         [](const ::testing::TestParamInfo<FailureCase>& i) {
                           std::string n = hardware::canopen_sim::toString(i.param.kind);
                           std::erase(n, '-');
                           return n;
                         });

}  // namespace
}  // namespace ulel::test
