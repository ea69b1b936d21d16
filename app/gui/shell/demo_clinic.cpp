#include "gui/shell/demo_clinic.hpp"

#include <QDir>
#include <QFile>
#include <array>
#include <chrono>
#include <optional>

#include "session/session_service.hpp"
#include "ulel/angles.hpp"
#include "ulel/protocols/protocol_file.hpp"

// Resources of a static library: registered by hand before the first use.
static void initProtocolExamples() { Q_INIT_RESOURCE(protocol_examples); }

namespace ulel::app {

namespace {

// Fast enough for the spastic stretch reflex to show: the elbow peaks at 34 °/s (0.6 rad/s,
// twice the simulated reflex's 0.3 rad/s threshold) in the middle of each stroke, under the
// clinical cap of 45 °/s; near the elbow's relaxed angle (107°), so the passive stiffness adds
// little to the interaction torque the spasm rule watches.
constexpr const char* kDemoProtocolJson = R"({
  "format": "ulel-protocol", "version": 1,
  "id": "demo-elbow-short", "name": "Short elbow flexion/extension 40°–95°",
  "notes": "Four elbow cycles of 6 s, the first at 70 % of the excursion: a short exercise for demonstrations, brisk enough to show the stretch reflex of a spastic elbow.",
  "mode": "sequential",
  "joints": {"elbow": {"min_deg": 40, "max_deg": 95, "period_s": 6}},
  "repetitions": 4, "sets": 1, "rest_between_sets_s": 0,
  "progressive_range": {"start_fraction": 0.7, "cycles": 1},
  "controller": "aitsmc", "observer": "smo",
  "rest_pose_deg": [10, 40, 0],
  "ramp_in": {"min_duration_s": 3, "max_speed_degps": 15, "max_accel_degps2": 30},
  "ramp_out": {"min_duration_s": 3, "max_speed_degps": 15, "max_accel_degps2": 30}
})";

/// One past session of the demo history: how many days before today it was, at what time of
/// day (UTC), and the spastic stretch-reflex gain of the simulated arm that day (N·m·s/rad).
struct PastSession {
  int days_ago;
  int hour, minute;
  double spasticity;
};

struct DemoPatient {
  const char* identifier;
  const char* name;
  const char* birth_date;
  database::Sex sex;
  double height_m, mass_kg;
  database::AffectedSide side;
  std::array<std::optional<std::array<double, 2>>, kJoints> range_deg;
  const char* notes;
  session::SpasmSensitivity sensitivity;
  /// The patient's past sessions, oldest first: two or three a week over the last weeks, the
  /// spasticity easing with the odd setback, so the trends show plausible progress. Empty: none.
  std::vector<PastSession> history;
};

std::vector<DemoPatient> demoPatients() {
  return {
      {"P-1042",
       "Louise Bernard",
       "1954-03-12",
       database::Sex::Female,
       1.62,
       61.0,
       database::AffectedSide::Right,
       {std::array<double, 2>{5, 80}, std::array<double, 2>{20, 105}, std::nullopt},
       "Ischaemic stroke (left MCA), 7 weeks ago. Right elbow flexor spasticity, MAS 1+.",
       session::SpasmSensitivity::High,
       // Mondays and Thursdays for four weeks: MAS 1+ easing towards 1, a setback in week 2.
       {{29, 9, 30, 3.0},
        {26, 9, 30, 2.8},
        {22, 9, 45, 2.5},
        {19, 9, 30, 2.6},
        {15, 10, 0, 2.2},
        {12, 9, 30, 1.9},
        {8, 9, 30, 1.7},
        {5, 9, 45, 1.5}}},
      {"P-1057",
       "Marc Lefèvre",
       "1961-07-30",
       database::Sex::Male,
       1.78,
       82.0,
       database::AffectedSide::Left,
       {std::array<double, 2>{0, 85}, std::array<double, 2>{20, 110}, std::array<double, 2>{-30, 30}},
       "Traumatic brain injury, 4 months ago. Cooperative; tires after 20 minutes.",
       session::SpasmSensitivity::Medium,
       // Three weeks, Tuesdays and Fridays, afternoons.
       {{25, 14, 0, 3.2}, {21, 14, 15, 2.9}, {18, 14, 0, 2.5}, {14, 14, 30, 2.3}, {11, 14, 0, 1.9}, {7, 14, 0, 1.6}}},
      {"P-1063",
       "Amina Diallo",
       "1979-11-02",
       database::Sex::Female,
       1.68,
       64.0,
       database::AffectedSide::Right,
       {std::nullopt, std::array<double, 2>{25, 100}, std::array<double, 2>{-25, 25}},
       "Post-operative elbow stiffness (radial head fracture). No spasticity.",
       session::SpasmSensitivity::Low,
       {}},
      {"P-1071",
       "Thomas Nguyen",
       "1988-05-21",
       database::Sex::Male,
       1.74,
       70.0,
       database::AffectedSide::Both,
       {std::nullopt, std::array<double, 2>{20, 100}, std::nullopt},
       "Incomplete cervical spinal cord injury (C6).",
       session::SpasmSensitivity::Medium,
       // Started last week.
       {{6, 11, 0, 1.2}, {3, 11, 0, 1.1}}},
  };
}

PatientData patientData(const DemoPatient& p) {
  PatientData d;
  d.identifier = p.identifier;
  d.name = p.name;
  d.birth_date = p.birth_date;
  d.sex = p.sex;
  d.height_m = p.height_m;
  d.mass_kg = p.mass_kg;
  d.affected_side = p.side;
  for (int j = 0; j < kJoints; ++j)
    if (const auto& r = p.range_deg[static_cast<std::size_t>(j)])
      d.prescribed_range[static_cast<std::size_t>(j)] = JointRange{degToRad((*r)[0]), degToRad((*r)[1])};
  d.notes = p.notes;
  d.spasm_sensitivity = p.sensitivity;
  return d;
}

/// Validated against the default device, then stored (as `ulel protocol import` does).
bool addProtocol(ProtocolService& protocols, const std::string& json, const Actor& actor) {
  const protocols::Prescription pr = protocols::parseProtocol(json);
  for (const auto& stored : protocols.list(actor))
    if (stored.id == pr.id) return false;
  protocols.add(actor, pr, ProtocolOrigin::Imported);
  return true;
}

}  // namespace

QStringList exampleProtocolResources() {
  static const bool registered = (initProtocolExamples(), true);
  (void)registered;
  QStringList files;
  const QDir dir(QStringLiteral(":/protocols/examples"));
  for (const QString& name : dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
    files << dir.filePath(name);
  return files;
}

std::optional<double> demoNextSpasticity(const std::string& patient_identifier) {
  for (const DemoPatient& p : demoPatients()) {
    if (patient_identifier != p.identifier) continue;
    if (p.history.empty()) return std::nullopt;
    return 0.95 * p.history.back().spasticity;
  }
  return std::nullopt;
}

DemoClinicSummary seedDemoClinic(StationServices& services, const Actor& actor) {
  // Each service checks the actor's permission before its first write: an actor who may not
  // manage protocols, patients or run sessions is refused before anything is stored.
  DemoClinicSummary summary;
  for (const QString& file : exampleProtocolResources()) {
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly)) continue;
    if (addProtocol(services.protocols(), f.readAll().toStdString(), actor)) ++summary.protocols_added;
  }
  if (addProtocol(services.protocols(), kDemoProtocolJson, actor)) ++summary.protocols_added;

  PatientService& patients = services.patients();
  for (const DemoPatient& p : demoPatients()) {
    std::int64_t id = 0;
    try {
      id = patients.byIdentifier(actor, QString::fromStdString(p.identifier)).id;
    } catch (const NotFoundError&) {
      id = patients.add(actor, patientData(p));
      ++summary.patients_added;
    }
    if (!services.reports().sessions(actor, id).empty()) continue;
    // Each past session runs now, in full (lockstep, the real engine and recorder), and is stored
    // with the date it had: its record clock runs from that day's start time.
    using std::chrono::system_clock;
    const auto today = std::chrono::floor<std::chrono::days>(system_clock::now());
    std::uint64_t seed = 1;
    for (const PastSession& past : p.history) {
      const system_clock::time_point started =
          today - std::chrono::days(past.days_ago) + std::chrono::hours(past.hour) + std::chrono::minutes(past.minute);
      SessionRequest request;
      request.patient_identifier = p.identifier;
      request.protocol_id = kDemoSessionProtocol;
      request.clock = session::ClockMode::Lockstep;
      SimulatedArmBackend arm;  // the patient's height and mass
      arm.spasticity_gain_Nmsprad = past.spasticity;
      arm.seed = seed++;
      request.backend = arm;
      const auto run_from = std::chrono::steady_clock::now();
      request.record_clock = [started, run_from] {
        return started +
               std::chrono::duration_cast<system_clock::duration>(std::chrono::steady_clock::now() - run_from);
      };
      SessionService service(services.database(), actor, request);
      (void)service.start();
      (void)service.finish();
      ++summary.sessions_run;
    }
  }
  return summary;
}

}  // namespace ulel::app
