// The demo clinic's history (gui/shell/demo_clinic.hpp) tells a believable recovery, read back
// from the stored sessions: the demo exercise moves the elbow faster than the spastic reflex's
// threshold (0.3 rad/s), so the simulated spasticity shows in the passive resistance, and over the
// weeks the elbow's viscosity, its interaction torque and its tracking error (RTE) come down. Every
// session completes without a safety trip, a spasm hold or torque saturation.
#include <gtest/gtest.h>

#include <algorithm>

#include "gui/shell/demo_clinic.hpp"
#include "gui_fixture.hpp"
#include "session/session_service.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/sessions.hpp"

namespace ulel::app::testing {
namespace {

using ShellDemoHistoryTest = GuiTest;

TEST_F(ShellDemoHistoryTest, TheHistoryShowsTheSpasticityEasingWithNoSafetyTrip) {
  database::Database& db = station_->database();
  (void)seedDemoClinic(station_->services(), Actor::setupMode());
  database::SessionRepository sessions(db);
  int histories = 0;
  for (const auto& p : database::PatientRepository(db).list()) {
    auto rows = sessions.listByPatient(p.id);
    for (const auto& r : rows) {
      EXPECT_EQ(r.status, session::SessionStatus::Completed) << p.data.name << " session " << r.id;
      for (const auto& e : sessions.events(r.id)) {
        EXPECT_NE(e.kind, session::EventKind::SafetyTrip) << p.data.name << ": " << e.message;
        EXPECT_NE(e.kind, session::EventKind::Alarm) << p.data.name << ": " << e.message;
        EXPECT_FALSE(e.code.starts_with("spasm.")) << p.data.name << ": " << e.message;
        EXPECT_NE(e.code, "safety.torque_saturated") << p.data.name << ": " << e.message;
      }
    }
    if (rows.size() < 6) continue;  // the two long histories
    ++histories;
    std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.started_at < b.started_at; });
    const database::JointResult& first = rows.front().joints[1];
    const database::JointResult& last = rows.back().joints[1];
    // The reflex was there at the start and shows in the fitted passive viscosity of the elbow.
    ASSERT_TRUE(first.viscosity_Nms_per_rad && last.viscosity_Nms_per_rad)
        << p.data.name << ": " << first.passive_fit_note.value_or("") << " / " << last.passive_fit_note.value_or("");
    EXPECT_GT(*first.viscosity_Nms_per_rad, 0.3) << p.data.name << ": a clearly spastic first session";
    EXPECT_LT(*last.viscosity_Nms_per_rad, 0.6 * *first.viscosity_Nms_per_rad) << p.data.name;
    ASSERT_TRUE(first.tau_h_peak_Nm && last.tau_h_peak_Nm);
    EXPECT_LT(*last.tau_h_peak_Nm, *first.tau_h_peak_Nm) << p.data.name;
    ASSERT_TRUE(first.rte_percent && last.rte_percent);
    EXPECT_LT(*last.rte_percent, *first.rte_percent) << p.data.name;
    ASSERT_TRUE(first.mcv_Nm && last.mcv_Nm);
    EXPECT_LT(*last.mcv_Nm, *first.mcv_Nm) << p.data.name;
  }
  EXPECT_EQ(histories, 2);

  // The next session, as the tour runs it (the demo exercise, demoNextSpasticity's arm), continues the recovery:
  // the elbow's viscosity a little below the last session's, not a sudden drop to a reflex-free arm.
  EXPECT_FALSE(demoNextSpasticity("P-1063")) << "no past session";
  EXPECT_FALSE(demoNextSpasticity("P-0000")) << "not a demo patient";
  const auto louise = database::PatientRepository(db).getByIdentifier("P-1042");
  auto rows = sessions.listByPatient(louise.id);
  ASSERT_FALSE(rows.empty());
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.started_at < b.started_at; });
  const std::optional<double> last_viscosity = rows.back().joints[1].viscosity_Nms_per_rad;
  const std::optional<double> spasticity = demoNextSpasticity("P-1042");
  ASSERT_TRUE(spasticity && last_viscosity);
  SessionRequest request;
  request.patient_identifier = "P-1042";
  request.protocol_id = kDemoSessionProtocol;
  request.clock = session::ClockMode::Lockstep;
  SimulatedArmBackend arm;
  arm.spasticity_gain_Nmsprad = *spasticity;
  request.backend = arm;
  SessionService service(db, Actor::setupMode(), request);
  ASSERT_EQ(service.start(), session::CommandRefusal::None);
  const SessionOutcome next = service.finish();
  ASSERT_EQ(next.summary.status, session::SessionStatus::Completed);
  const std::optional<double> next_viscosity =
      database::SessionRepository(db).get(next.session_id).joints[1].viscosity_Nms_per_rad;
  ASSERT_TRUE(next_viscosity);
  EXPECT_LT(*next_viscosity, 1.1 * *last_viscosity);
  EXPECT_GT(*next_viscosity, 0.75 * *last_viscosity) << "the reflex is still there";
}

}  // namespace
}  // namespace ulel::app::testing
