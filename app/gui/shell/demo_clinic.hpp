#pragma once
// The demo clinic: realistic data to look at the station with (the tour, demonstrations,
// training): four patients, the shipped example protocols (protocols/examples/*.json, embedded
// at :/protocols/examples) plus a short elbow exercise, and a history of past sessions: two or
// three a week over the last four weeks, dated in the past, the simulated arm's spasticity (the
// stretch reflex's gain, up to 2 N·m·s/rad) easing from one to the next with the odd setback, so
// the trends (viscosity, τh, RTE, MCV) show a believable recovery along a date axis, every session
// completing with no spasm hold or safety trip. Each is run now, in full,
// in lockstep through the SessionService on the simulated arm (the real engine, recorder and
// metrics); only its stored start and end times are those of its day (SessionRequest::record_clock).
//
// Accounts: seeding creates NO account. A demo password shipped in the code would be a
// password every station shares; the clinic's first admin must choose one. The data is added
// as `actor`, who must be allowed ManagePatients, ManageProtocols and RunSessions (the audit
// rows and the sessions name them). The tour (`ulel gui --tour DIR`) runs it in a scratch
// database of its own, with accounts whose passwords are random and never shown.
//
// Idempotent: patients and protocols that exist are kept as they are; sessions are run only
// for a patient that has none yet.
#include <QString>
#include <QStringList>
#include <optional>
#include <string>

#include "access/access_control.hpp"
#include "storage/station_services.hpp"

namespace ulel::app {

struct DemoClinicSummary {
  int patients_added = 0;
  int protocols_added = 0;
  int sessions_run = 0;
};

/// The example protocol files embedded in the app (":/protocols/examples/<id>.json"), by name.
[[nodiscard]] QStringList exampleProtocolResources();
/// The short exercise the demo sessions run (about 35 s of session time each; the elbow
/// faster than the simulated stretch reflex's threshold).
inline constexpr const char* kDemoSessionProtocol = "demo-elbow-short";

/// The simulated arm's spasticity (N·m·s/rad) for a demo patient's next session: her last demo session's, eased
/// a little (5 %), so a session run after the seeding (the tour's) continues her recovery. nullopt for a patient
/// that is not one of the demo clinic's, or has no past session.
[[nodiscard]] std::optional<double> demoNextSpasticity(const std::string& patient_identifier);

/// Seeds `db` as described above. Throws AccessDenied if `actor` may not, UsageError /
/// database errors if a step is refused (what was stored before stays).
DemoClinicSummary seedDemoClinic(StationServices& services, const Actor& actor);

}  // namespace ulel::app
