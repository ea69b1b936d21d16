// The SessionService driven as a GUI drives it: commands from a second thread while the
// session runs (lockstep and wall-clock), live telemetry drained by a consumer thread,
// and the session row, events and audit rows each path leaves in the database. Patients
// and protocols are made with the real `ulel` executable; the service runs in-process.
#include "session/session_service.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "access/access_control.hpp"
#include "cli/cli_support.hpp"
#include "cli_fixture.hpp"
#include "patients/patient_identifier.hpp"
#include "session/display_tap.hpp"
#include "session/session_setup.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/protocols/protocol_file.hpp"
#include "ulel/session/recorder.hpp"

namespace ulel::test {
namespace {

using app::ServiceState;
using app::SessionService;
using session::CommandRefusal;
using session::Phase;
using namespace std::chrono_literals;

constexpr const char* kPassword = "correct horse battery";

class SessionServiceTest : public CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    addPatient("P-1");
    // About 14 s of session time, and a long one (20 cycles, ~170 s) for the commands.
    for (const auto& [id, reps] : {std::pair{"short", "1"}, std::pair{"long", "20"}}) {
      const auto r =
          ulel({"protocol", "add", "--id", id, "--name", id, "--joint", "elbow:30:80:8", "--repetitions", reps});
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    db_conn_ = std::make_unique<database::Database>(db_);
    app::AccessControl access(*db_conn_, database::PasswordCost::Minimum);
    (void)access.addAccount(app::Actor::setupMode(), {"admin", "Admin", kPassword, database::Role::Admin});
    const app::Actor admin = access.login("admin", kPassword);
    therapist_id_ = access.addAccount(admin, {"anna", "Anna", kPassword, database::Role::Therapist});
    actor_ = std::make_unique<app::Actor>(access.login("anna", kPassword));
  }
  void TearDown() override {
    actor_.reset();
    db_conn_.reset();
    CliFixture::TearDown();
  }

  app::SessionRequest request(const std::string& protocol, session::ClockMode clock) const {
    app::SessionRequest r;
    r.patient_identifier = "P-1";
    r.protocol_id = protocol;
    r.clock = clock;
    return r;
  }

  long long count(const std::string& sql) const {
    database::Statement q(*db_conn_, sql);
    return q.step() ? q.columnInt64(0) : -1;
  }
  /// The audit actions on session `id`, oldest first; each must name the therapist.
  std::vector<std::string> auditActions(std::int64_t id) const {
    std::vector<std::string> actions;
    for (const auto& e : database::AuditLog(*db_conn_).list()) {
      if (e.subject != "session:" + std::to_string(id)) continue;
      EXPECT_EQ(e.therapist_id, therapist_id_) << e.action;
      actions.push_back(e.action);
    }
    return actions;
  }
  static bool hasEvent(const app::SessionOutcome& o, const std::string& text) {
    return std::any_of(o.events.begin(), o.events.end(),
                       [&](const auto& e) { return e.message.find(text) != std::string::npos; });
  }
  static bool waitForPhase(const SessionService& s, std::initializer_list<Phase> phases,
                           std::chrono::seconds timeout = 120s) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      const Phase p = s.phase();
      if (std::find(phases.begin(), phases.end(), p) != phases.end()) return true;
      std::this_thread::sleep_for(100us);
    }
    return false;
  }

  std::unique_ptr<database::Database> db_conn_;
  std::unique_ptr<app::Actor> actor_;
  std::int64_t therapist_id_ = 0;
};

TEST_F(SessionServiceTest, PauseResumeAndStopFromASecondThreadDuringALockstepSession) {
  SessionService service(*db_conn_, *actor_, request("long", session::ClockMode::Lockstep));
  EXPECT_EQ(service.state(), ServiceState::Ready);
  EXPECT_EQ(service.pause(), CommandRefusal::NotStarted);  // nothing runs yet
  EXPECT_EQ(count("SELECT status = 'running' FROM sessions WHERE id = " + std::to_string(service.sessionId())), 1);

  std::vector<std::string> failures;
  std::thread operator_thread([&] {
    auto expect = [&](bool ok, const char* what) {
      if (!ok) failures.emplace_back(what);
      return ok;
    };
    if (!expect(service.start() == CommandRefusal::None, "start")) return;
    expect(service.start() == CommandRefusal::AlreadyStarted, "a second start is refused");
    if (!expect(waitForPhase(service, {Phase::Exercise}), "reach exercise")) return;
    expect(service.resume() == CommandRefusal::NotPaused, "resume while exercising is refused");
    if (!expect(service.pause() == CommandRefusal::None, "pause")) return;
    if (!expect(waitForPhase(service, {Phase::Paused}), "reach paused")) return;
    expect(service.pause() == CommandRefusal::AlreadyPaused, "pause while paused is refused");
    if (!expect(service.resume() == CommandRefusal::None, "resume")) return;
    if (!expect(waitForPhase(service, {Phase::Exercise}), "back to exercise")) return;
    if (!expect(service.stop() == CommandRefusal::None, "stop")) return;
    expect(waitForPhase(service, {Phase::Stopping, Phase::Stopped}), "stopping");
  });
  operator_thread.join();
  for (const auto& f : failures) ADD_FAILURE() << "operator thread: " << f;
  ASSERT_TRUE(service.waitUntilEnded(120s));
  EXPECT_EQ(service.state(), ServiceState::Ended);
  EXPECT_EQ(service.resume(), CommandRefusal::SessionEnded);

  const app::SessionOutcome o = service.finish();
  EXPECT_EQ(service.state(), ServiceState::Finished);
  EXPECT_EQ(o.summary.status, session::SessionStatus::Stopped);
  EXPECT_EQ(o.record.status, session::SessionStatus::Stopped);
  EXPECT_EQ(o.record.therapist_id, therapist_id_);
  EXPECT_LT(o.summary.duration_s, 150.0);  // well before the protocol's end
  EXPECT_TRUE(hasEvent(o, "exercise -> paused: pause"));
  EXPECT_TRUE(hasEvent(o, "paused -> exercise: resume"));
  EXPECT_TRUE(hasEvent(o, "stop: ramp-out to the rest pose"));
  EXPECT_TRUE(hasEvent(o, "stopping -> stopped"));
  EXPECT_EQ(auditActions(o.session_id), (std::vector<std::string>{"session.start", "session.pause", "session.resume",
                                                                  "session.stop", "session.stopped"}));
}

TEST_F(SessionServiceTest, EmergencyStopFromAnotherThreadDuringALockstepSession) {
  SessionService service(*db_conn_, *actor_, request("long", session::ClockMode::Lockstep));
  ASSERT_EQ(service.start(), CommandRefusal::None);
  std::atomic<bool> posted{false};
  std::thread estop([&] {
    if (waitForPhase(service, {Phase::Exercise})) posted.store(service.emergencyStop() == CommandRefusal::None);
  });
  estop.join();
  ASSERT_TRUE(posted.load());
  ASSERT_TRUE(service.waitUntilEnded(120s));
  const app::SessionOutcome o = service.finish();
  EXPECT_EQ(o.record.status, session::SessionStatus::Stopped);
  EXPECT_TRUE(hasEvent(o, "exercise -> stopped: emergency stop"));
  EXPECT_FALSE(hasEvent(o, "stop: ramp-out"));  // at once, no ramp
  EXPECT_EQ(auditActions(o.session_id),
            (std::vector<std::string>{"session.start", "session.estop", "session.stopped"}));
}

TEST_F(SessionServiceTest, EmergencyStopFromAnotherThreadDuringAWallClockSession) {
  SessionService service(*db_conn_, *actor_, request("short", session::ClockMode::WallClock));
  ASSERT_EQ(service.start(), CommandRefusal::None);
  std::atomic<bool> posted{false};
  std::thread estop([&] {
    // Wall-clock: the ramp-in starts after 20 ms of pre-checks; never assert how fast.
    if (waitForPhase(service, {Phase::RampIn, Phase::Exercise}, 120s))
      posted.store(service.emergencyStop() == CommandRefusal::None);
  });
  estop.join();
  ASSERT_TRUE(posted.load()) << "phase " << session::toString(service.phase());
  ASSERT_TRUE(service.waitUntilEnded(120s));
  const app::SessionOutcome o = service.finish();
  if (o.record.status == session::SessionStatus::Faulted && hasEvent(o, "deadline-watchdog"))
    GTEST_SKIP() << "the machine was too loaded for the 1 kHz thread (deadline watchdog) before the e-stop";
  EXPECT_EQ(service.phase(), Phase::Stopped);
  EXPECT_EQ(o.record.status, session::SessionStatus::Stopped);
  EXPECT_TRUE(hasEvent(o, "stopped: emergency stop, zero torque, brakes engaged") ||
              hasEvent(o, "stopped: emergency stop"));
  EXPECT_GT(o.record.samples_stored, 0);
  EXPECT_EQ(auditActions(o.session_id),
            (std::vector<std::string>{"session.start", "session.estop", "session.stopped"}));
}

TEST_F(SessionServiceTest, CommandsFromSeveralThreadsAtOnceAreSerialisedAndTheEmergencyStopWins) {
  SessionService service(*db_conn_, *actor_, request("long", session::ClockMode::Lockstep));
  ASSERT_EQ(service.start(), CommandRefusal::None);
  ASSERT_TRUE(waitForPhase(service, {Phase::Exercise}));
  std::atomic<int> accepted_pauses{0}, answers{0};
  std::vector<std::thread> operators;
  for (int t = 0; t < 4; ++t) {
    operators.emplace_back([&, t] {
      for (int i = 0; i < 200; ++i) {
        const CommandRefusal r = (i + t) % 2 == 0 ? service.pause() : service.resume();
        if (r == CommandRefusal::None && (i + t) % 2 == 0) accepted_pauses.fetch_add(1);
        answers.fetch_add(1);
        std::this_thread::yield();
      }
    });
  }
  for (auto& t : operators) t.join();
  EXPECT_EQ(answers.load(), 800);  // every call answered, none waited on the engine for long
  ASSERT_EQ(service.emergencyStop(), CommandRefusal::None);
  ASSERT_TRUE(service.waitUntilEnded(120s));
  const app::SessionOutcome o = service.finish();
  EXPECT_EQ(o.record.status, session::SessionStatus::Stopped);
  EXPECT_TRUE(hasEvent(o, "-> stopped: emergency stop"));
  const std::vector<std::string> actions = auditActions(o.session_id);
  ASSERT_GE(actions.size(), 3u);
  EXPECT_EQ(actions.front(), "session.start");
  EXPECT_EQ(actions.back(), "session.stopped");
  // The e-stop overtakes commands still queued (the mailbox's sticky flag), so its row need not
  // come last; it is there once. No pause is audited beyond those the service accepted.
  EXPECT_EQ(std::count(actions.begin(), actions.end(), std::string("session.estop")), 1);
  const auto pauses = std::count(actions.begin(), actions.end(), std::string("session.pause"));
  EXPECT_GE(pauses, 1);
  EXPECT_LE(pauses, accepted_pauses.load());
}

TEST_F(SessionServiceTest, NoSessionRowWhenTheBackendFailsToActivate) {
  app::SessionRequest r = request("short", session::ClockMode::Lockstep);
  app::SimulatedArmBackend failing;
  failing.fail_activation = true;
  r.backend = failing;
  try {
    SessionService service(*db_conn_, *actor_, r);
    FAIL() << "the service accepted a backend that did not activate";
  } catch (const app::SessionBackendError& e) {
    EXPECT_NE(std::string(e.what()).find("activate"), std::string::npos) << e.what();
  }
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 0);
  EXPECT_EQ(count("SELECT COUNT(*) FROM audit_log WHERE action LIKE 'session.%'"), 0);
  // The device lock went with the failed attempt: the next session on the robot runs.
  {
    SessionService next(*db_conn_, *actor_, request("short", session::ClockMode::Lockstep));
    EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 1);
  }  // destroyed while Ready: stored as stopped, not left running
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions WHERE status = 'stopped'"), 1);
}

TEST_F(SessionServiceTest, RefusedRequestsStoreNothing) {
  app::SessionRequest custom = request("short", session::ClockMode::Lockstep);
  custom.device = model::defaultDeviceConfig();
  EXPECT_THROW(SessionService(*db_conn_, *actor_, custom), app::AccessDenied);  // a therapist: no device configs
  EXPECT_THROW(SessionService(*db_conn_, *actor_, request("missing", session::ClockMode::Lockstep)), app::UsageError);
  app::SessionRequest nobody = request("short", session::ClockMode::Lockstep);
  nobody.patient_identifier = "P-404";
  EXPECT_THROW(SessionService(*db_conn_, *actor_, nobody), app::UsageError);
  app::SessionRequest far = request("short", session::ClockMode::Lockstep);
  app::SimulatedArmBackend outside;
  outside.start_pose_rad = Vec3(0.3, 3.0, 0.0);  // the elbow beyond its range
  far.backend = outside;
  EXPECT_THROW(SessionService(*db_conn_, *actor_, far), app::UsageError);
  EXPECT_EQ(count("SELECT COUNT(*) FROM sessions"), 0);
}

TEST_F(SessionServiceTest, AStopBeforeStartEndsTheSessionStoppedWithoutMotion) {
  SessionService service(*db_conn_, *actor_, request("short", session::ClockMode::Lockstep));
  EXPECT_EQ(service.stop(), CommandRefusal::None);
  ASSERT_TRUE(service.waitUntilEnded(60s));
  const app::SessionOutcome o = service.finish();
  EXPECT_EQ(o.record.status, session::SessionStatus::Stopped);
  EXPECT_TRUE(hasEvent(o, "idle -> stopped: stop"));
  EXPECT_LE(o.summary.samples, 1u);
  EXPECT_EQ(service.start(), CommandRefusal::SessionEnded);
}

TEST_F(SessionServiceTest, ALockstepSessionGivesTheNumbersOfRunLockstep) {
  SessionService service(*db_conn_, *actor_, request("short", session::ClockMode::Lockstep));
  ASSERT_EQ(service.start(), CommandRefusal::None);
  const app::SessionOutcome o = service.finish();
  ASSERT_EQ(o.summary.status, session::SessionStatus::Completed);

  // The same session wired by hand and run synchronously in this thread (no storage).
  const database::Patient patient = app::patientRepository(*db_conn_).getByIdentifier("P-1");
  const protocols::Prescription prescription =
      protocols::parseProtocol(database::ProtocolStore(*db_conn_).get("short").document_json);
  app::SessionSetup setup = app::buildSimulatedSession(patient, prescription, app::SessionOptions{});
  session::EngineConfig ec;
  ec.max_session_s = model::defaultDeviceConfig().max_session_s;
  session::SessionEngine engine(*setup.robot, *setup.controller, setup.observer.get(), setup.plan, setup.safety, ec);
  const session::SessionSummary reference = engine.runLockstep();
  EXPECT_EQ(o.summary.samples, reference.samples);
  // Bit for bit (NaN, a joint without motion, equals NaN here).
  auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  EXPECT_FALSE(std::isnan(o.summary.rte_percent[1]));  // the elbow moved
  for (int j = 0; j < kJoints; ++j) {
    EXPECT_TRUE(same(o.summary.rte_percent[j], reference.rte_percent[j])) << j;
    EXPECT_TRUE(same(o.summary.mcv_Nm[j], reference.mcv_Nm[j])) << j;
    EXPECT_TRUE(same(o.summary.tau_h_rms_Nm[j], reference.tau_h_rms_Nm[j])) << j;
    EXPECT_TRUE(same(o.summary.tau_h_peak_Nm[j], reference.tau_h_peak_Nm[j])) << j;
  }
  EXPECT_EQ(o.summary.timing.dropped_samples, 0u);
  EXPECT_EQ(o.record.samples_stored, (o.summary.samples + 9) / 10);  // every 10th cycle, none lost
}

TEST_F(SessionServiceTest, TelemetryReachesAConsumerThreadAt100HzOfSessionTimeInOrder) {
  SessionService service(*db_conn_, *actor_, request("short", session::ClockMode::Lockstep));
  std::vector<session::TelemetrySample> seen;
  std::vector<session::SessionEvent> events;
  std::atomic<bool> done{false};
  std::thread gui([&] {
    while (!done.load()) {
      service.drainTelemetry(seen);
      service.drainEvents(events);
      std::this_thread::sleep_for(1ms);
    }
  });
  ASSERT_EQ(service.start(), CommandRefusal::None);
  const app::SessionOutcome o = service.finish();
  done.store(true);
  gui.join();
  service.drainTelemetry(seen);
  service.drainEvents(events);

  ASSERT_EQ(o.summary.status, session::SessionStatus::Completed);
  EXPECT_EQ(service.droppedDisplaySamples(), 0u);
  ASSERT_GT(seen.size(), 100u);
  EXPECT_EQ(seen.front().cycle, 0u);
  for (std::size_t i = 1; i < seen.size(); ++i) {
    ASSERT_EQ(seen[i].cycle, seen[i - 1].cycle + 10) << "at " << i;  // monotone, every 10th cycle
    ASSERT_GT(seen[i].t_s, seen[i - 1].t_s);
  }
  const double rate_Hz = static_cast<double>(seen.size() - 1) / (seen.back().t_s - seen.front().t_s);
  EXPECT_GE(rate_Hz, 100.0 - 1e-6);
  EXPECT_EQ(seen.size(), (o.summary.samples + 9) / 10);  // the whole session, nothing missing
  // The events the display saw are the stored ones, in the same order.
  ASSERT_EQ(events.size(), o.events.size());
  for (std::size_t i = 0; i < events.size(); ++i) EXPECT_EQ(std::string(events[i].message.data()), o.events[i].message);
  EXPECT_EQ(std::string(events.front().message.data()), "command: start");
}

/// A sink that only counts what reaches it.
class CountingSink final : public session::SessionSink {
 public:
  void writeSamples(const session::TelemetrySample*, std::size_t count) override { samples += count; }
  void writeEvent(const session::SessionEvent&) override { ++events; }
  void commit() override {}
  void finish(const session::SessionSummary&) override {}
  std::size_t samples = 0, events = 0;
};

TEST(DisplayTap, ADisplayNobodyDrainsDropsItsCopiesAndNeverHoldsBackStorage) {
  CountingSink storage;
  app::DisplayTap tap(storage, 10);
  std::vector<session::TelemetrySample> batch(1000);
  const std::size_t batches = 100;  // 100 s at 1 kHz: 10 000 display samples for a 4096-sample ring
  for (std::size_t b = 0; b < batches; ++b) {
    for (std::size_t i = 0; i < batch.size(); ++i) batch[i].cycle = b * batch.size() + i;
    tap.writeSamples(batch.data(), batch.size());
  }
  EXPECT_EQ(storage.samples, batches * batch.size());  // storage got everything
  EXPECT_EQ(tap.droppedSamples(), batches * batch.size() / 10 - app::DisplayTap::SampleRing::capacity());
  std::vector<session::TelemetrySample> out;
  EXPECT_EQ(tap.drainTelemetry(out), app::DisplayTap::SampleRing::capacity());
  EXPECT_EQ(out.front().cycle, 0u);  // the oldest kept; newer ones were dropped
  EXPECT_EQ(out.back().cycle, (app::DisplayTap::SampleRing::capacity() - 1) * 10);
  EXPECT_THROW(app::DisplayTap(storage, 0), std::invalid_argument);
}

}  // namespace
}  // namespace ulel::test
