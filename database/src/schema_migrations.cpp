// Schema of the ULEL database. Times are ISO-8601 UTC text ("2026-12-13T12:20:53.123Z"),
// quantities SI with the unit in the column name. Tables are STRICT (typed columns).
#include "ulel/database/database.hpp"
#include "ulel/database/schema.hpp"

namespace ulel::database {
namespace {

constexpr const char* kV1People = R"sql(
CREATE TABLE therapists (
  id            INTEGER PRIMARY KEY,
  username      TEXT NOT NULL UNIQUE,
  display_name  TEXT NOT NULL,
  password_hash TEXT NOT NULL,               -- libsodium crypto_pwhash_str (Argon2id, self-describing)
  role          TEXT NOT NULL CHECK (role IN ('therapist', 'admin')),
  active        INTEGER NOT NULL DEFAULT 1 CHECK (active IN (0, 1)),
  created_at    TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
) STRICT;

CREATE TABLE patients (
  id                 INTEGER PRIMARY KEY,
  identifier         TEXT NOT NULL UNIQUE CHECK (length(identifier) > 0),
  name               TEXT NOT NULL CHECK (length(name) > 0),
  birth_date         TEXT,                   -- YYYY-MM-DD
  sex                TEXT NOT NULL CHECK (sex IN ('female', 'male', 'other', 'unspecified')),
  height_m           REAL CHECK (height_m > 0),
  mass_kg            REAL CHECK (mass_kg > 0),
  affected_side      TEXT NOT NULL CHECK (affected_side IN ('left', 'right', 'both', 'none')),
  shoulder_min_rad   REAL, shoulder_max_rad REAL,   -- prescribed range of motion, NULL: device limits
  elbow_min_rad      REAL, elbow_max_rad    REAL,
  wrist_min_rad      REAL, wrist_max_rad    REAL,
  notes              TEXT NOT NULL DEFAULT '',
  created_at         TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  CHECK (shoulder_min_rad IS NULL OR shoulder_min_rad < shoulder_max_rad),
  CHECK (elbow_min_rad IS NULL OR elbow_min_rad < elbow_max_rad),
  CHECK (wrist_min_rad IS NULL OR wrist_min_rad < wrist_max_rad)
) STRICT;

CREATE TABLE protocols (
  id            TEXT PRIMARY KEY CHECK (length(id) > 0),
  name          TEXT NOT NULL,
  document_json TEXT NOT NULL CHECK (json_valid(document_json)),  -- format owned by ulel::protocols
  created_at    TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  created_by    INTEGER REFERENCES therapists(id)
) STRICT;

CREATE TABLE audit_log (
  id           INTEGER PRIMARY KEY,
  at           TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  therapist_id INTEGER REFERENCES therapists(id),
  action       TEXT NOT NULL,                -- e.g. 'patient.create', 'login.failed'
  subject      TEXT NOT NULL DEFAULT '',     -- e.g. 'patient:P-001'
  details      TEXT NOT NULL DEFAULT ''
) STRICT;
CREATE INDEX audit_log_at ON audit_log(at);
)sql";

constexpr const char* kV2Sessions = R"sql(
CREATE TABLE sessions (
  id                 INTEGER PRIMARY KEY,
  patient_id         INTEGER NOT NULL REFERENCES patients(id),
  therapist_id       INTEGER REFERENCES therapists(id),
  protocol_id        TEXT NOT NULL REFERENCES protocols(id),
  backend            TEXT NOT NULL,          -- 'simulation', 'hardware', ...
  started_at         TEXT NOT NULL,
  ended_at           TEXT,
  status             TEXT NOT NULL DEFAULT 'running'
                     CHECK (status IN ('running', 'completed', 'stopped', 'faulted', 'interrupted')),
  duration_s         REAL,
  device_config_json TEXT NOT NULL DEFAULT '{}',
  sample_rate_hz     REAL NOT NULL CHECK (sample_rate_hz > 0),  -- control cycle rate
  stored_rate_hz     REAL NOT NULL CHECK (stored_rate_hz > 0),  -- time-series rate on disk
  sample_encoding    INTEGER NOT NULL CHECK (sample_encoding IN (1, 2)),  -- 1 float32, 2 float64
  controller         TEXT NOT NULL DEFAULT '',
  observer           TEXT NOT NULL DEFAULT '',
  samples_stored     INTEGER NOT NULL DEFAULT 0,  -- committed time-series samples
  samples_produced   INTEGER,                     -- telemetry samples the engine produced (summary)
  last_sample_t_s    REAL                         -- session time of the last committed sample
) STRICT;
CREATE INDEX sessions_patient ON sessions(patient_id, started_at);
CREATE INDEX sessions_running ON sessions(status) WHERE status = 'running';

CREATE TABLE session_joint_results (
  session_id             INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
  joint                  INTEGER NOT NULL CHECK (joint BETWEEN 0 AND 2),
  rte_percent            REAL,
  mcv_Nm                 REAL,
  tau_h_rms_Nm           REAL,
  tau_h_peak_Nm          REAL,
  stiffness_Nm_per_rad   REAL,
  viscosity_Nms_per_rad  REAL,
  PRIMARY KEY (session_id, joint)
) STRICT;

CREATE TABLE session_timing (
  session_id          INTEGER PRIMARY KEY REFERENCES sessions(id) ON DELETE CASCADE,
  latency_p50_us REAL, latency_p99_us REAL, latency_p999_us REAL, latency_max_us REAL,
  compute_p50_us REAL, compute_p99_us REAL, compute_max_us REAL,
  cycles INTEGER NOT NULL, overruns INTEGER NOT NULL, dropped_samples INTEGER NOT NULL,
  realtime_scheduling INTEGER NOT NULL, memory_locked INTEGER NOT NULL
) STRICT;

CREATE TABLE session_events (
  id          INTEGER PRIMARY KEY,
  session_id  INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
  t_s         REAL NOT NULL,
  kind        TEXT NOT NULL CHECK (kind IN ('transition', 'safety_trip', 'alarm', 'command', 'info')),
  joint       INTEGER CHECK (joint BETWEEN 0 AND 2),
  value       REAL NOT NULL DEFAULT 0,
  limit_value REAL NOT NULL DEFAULT 0,
  message     TEXT NOT NULL
) STRICT;
CREATE INDEX session_events_session ON session_events(session_id, t_s);

-- Time series in chunks; encoding documented in ulel/database/sample_encoding.hpp.
CREATE TABLE session_samples (
  id            INTEGER PRIMARY KEY,
  session_id    INTEGER NOT NULL REFERENCES sessions(id) ON DELETE CASCADE,
  first_cycle   INTEGER NOT NULL,
  sample_count  INTEGER NOT NULL CHECK (sample_count > 0),
  cycle_stride  INTEGER NOT NULL CHECK (cycle_stride > 0),
  t_first_s     REAL NOT NULL,
  dt_s          REAL NOT NULL,
  encoding      INTEGER NOT NULL CHECK (encoding IN (1, 2)),
  channels      BLOB NOT NULL,
  marks         BLOB NOT NULL,
  UNIQUE (session_id, first_cycle)
) STRICT;
)sql";

// Patient identifiers unique without regard to case (patient_identifier.hpp): the key is
// computed by the application (Unicode NFC + case folding) for every new row. Existing rows
// get SQLite's lower() (A-Z only), and an old row whose key collides with an earlier row's
// keeps a key made unique with its row id, so the migration never fails and nothing is lost;
// such a row is found by its exact identifier.
constexpr const char* kV3PatientKeys = R"sql(
ALTER TABLE patients ADD COLUMN identifier_key TEXT;
UPDATE patients SET identifier_key = lower(identifier);
UPDATE patients SET identifier_key = identifier_key || '#' || id
  WHERE EXISTS (SELECT 1 FROM patients AS earlier
                WHERE earlier.identifier_key = patients.identifier_key AND earlier.id < patients.id);
CREATE UNIQUE INDEX patients_identifier_key ON patients(identifier_key);
)sql";

// Accounts hardening and a tamper-evident audit trail.
// therapists: lockout state, and can_login = 0 for system accounts (the demo's) that never log in.
// account_policy: the lockout rule (one row). audit_log: each row stores the previous row's hash and
// its own, hash = BLAKE2b-256(prev_hash, at, therapist_id, action, subject, details) computed by the
// SQL function ulel_audit_hash (registered on every connection, see audit.hpp); rows written before
// this migration are chained here in id order. audit_head holds the last id, hash and the number of
// entries, so deleting or appending rows at the end is detected too. Triggers make audit_log
// append-only and accept only rows that extend the chain.
constexpr const char* kV4AccountsAudit = R"sql(
ALTER TABLE therapists ADD COLUMN failed_logins INTEGER NOT NULL DEFAULT 0 CHECK (failed_logins >= 0);
ALTER TABLE therapists ADD COLUMN locked_until TEXT;   -- ISO-8601 UTC; NULL: not locked
ALTER TABLE therapists ADD COLUMN can_login INTEGER NOT NULL DEFAULT 1 CHECK (can_login IN (0, 1));

CREATE TABLE account_policy (
  id                 INTEGER PRIMARY KEY CHECK (id = 1),
  max_failed_logins  INTEGER NOT NULL CHECK (max_failed_logins BETWEEN 1 AND 100),
  lockout_s          INTEGER NOT NULL CHECK (lockout_s BETWEEN 1 AND 86400)
) STRICT;
INSERT INTO account_policy (id, max_failed_logins, lockout_s) VALUES (1, 5, 900);

ALTER TABLE audit_log ADD COLUMN prev_hash TEXT NOT NULL DEFAULT '';
ALTER TABLE audit_log ADD COLUMN hash TEXT NOT NULL DEFAULT '';
CREATE TEMP TABLE audit_backfill AS
  WITH RECURSIVE
    ordered AS (SELECT row_number() OVER (ORDER BY id) AS n, * FROM audit_log),
    chain(n, id, prev, h) AS (
      SELECT 0, 0, NULL, '0000000000000000000000000000000000000000000000000000000000000000'
      UNION ALL
      SELECT o.n, o.id, c.h, ulel_audit_hash(c.h, o.at, o.therapist_id, o.action, o.subject, o.details)
      FROM chain c JOIN ordered o ON o.n = c.n + 1)
  SELECT id, prev, h FROM chain WHERE n > 0;
UPDATE audit_log SET prev_hash = b.prev, hash = b.h FROM temp.audit_backfill b WHERE b.id = audit_log.id;
DROP TABLE temp.audit_backfill;

CREATE TABLE audit_head (
  id        INTEGER PRIMARY KEY CHECK (id = 1),
  last_id   INTEGER NOT NULL,
  last_hash TEXT NOT NULL,
  entries   INTEGER NOT NULL
) STRICT;
INSERT INTO audit_head (id, last_id, last_hash, entries) VALUES (1,
  COALESCE((SELECT max(id) FROM audit_log), 0),
  COALESCE((SELECT hash FROM audit_log ORDER BY id DESC LIMIT 1),
           '0000000000000000000000000000000000000000000000000000000000000000'),
  (SELECT count(*) FROM audit_log));

CREATE TRIGGER audit_log_no_update BEFORE UPDATE ON audit_log
BEGIN SELECT RAISE(ABORT, 'audit_log is append-only: UPDATE refused'); END;
CREATE TRIGGER audit_log_no_delete BEFORE DELETE ON audit_log
BEGIN SELECT RAISE(ABORT, 'audit_log is append-only: DELETE refused'); END;
CREATE TRIGGER audit_log_chain_only BEFORE INSERT ON audit_log
WHEN NEW.id IS NOT (SELECT last_id + 1 FROM audit_head)
  OR NEW.prev_hash IS NOT (SELECT last_hash FROM audit_head)
  OR NEW.hash IS NOT ulel_audit_hash(NEW.prev_hash, NEW.at, NEW.therapist_id, NEW.action, NEW.subject, NEW.details)
BEGIN SELECT RAISE(ABORT, 'audit_log: a row must extend the hash chain'); END;
CREATE TRIGGER audit_log_advance_head AFTER INSERT ON audit_log
BEGIN UPDATE audit_head SET last_id = NEW.id, last_hash = NEW.hash, entries = entries + 1; END;
CREATE TRIGGER audit_head_follows_log BEFORE UPDATE ON audit_head
WHEN NEW.id IS NOT 1 OR NEW.entries IS NOT OLD.entries + 1
  OR NEW.last_id IS NOT (SELECT max(id) FROM audit_log)
  OR NEW.last_hash IS NOT (SELECT hash FROM audit_log WHERE id = NEW.last_id)
BEGIN SELECT RAISE(ABORT, 'audit_head only follows audit_log'); END;
CREATE TRIGGER audit_head_no_delete BEFORE DELETE ON audit_head
BEGIN SELECT RAISE(ABORT, 'audit_head: DELETE refused'); END;
CREATE TRIGGER audit_head_no_insert BEFORE INSERT ON audit_head
BEGIN SELECT RAISE(ABORT, 'audit_head: INSERT refused'); END;
)sql";

// Version 5 (spasm protection, issue 7):
// each patient's spasm sensitivity, and why a passive-resistance value was withheld.
constexpr const char* kV5SpasmProtection = R"sql(
ALTER TABLE patients ADD COLUMN spasm_sensitivity TEXT NOT NULL DEFAULT 'medium'
  CHECK (spasm_sensitivity IN ('low', 'medium', 'high'));
ALTER TABLE session_joint_results ADD COLUMN passive_fit_note TEXT;
)sql";

// Version 6 (patients archived instead of deleted, issue 9): archived_at is set while a patient
// is archived (NULL: active). An archived patient keeps every session and result; no new session
// can be stored for one, whichever front end tries (the trigger, besides the app's own check).
constexpr const char* kV6PatientArchive = R"sql(
ALTER TABLE patients ADD COLUMN archived_at TEXT;   -- ISO-8601 UTC; NULL: active
CREATE TRIGGER sessions_not_for_archived_patients BEFORE INSERT ON sessions
WHEN (SELECT archived_at FROM patients WHERE id = NEW.patient_id) IS NOT NULL
BEGIN SELECT RAISE(ABORT, 'the patient is archived: restore the patient to run a session'); END;
)sql";

// Version 7 (issue 8): stable event codes and their parameters (NULL for rows stored
// before; front ends then show the stored English message), and the number of events
// the engine's full event ring had to drop.
constexpr const char* kV7EventCodes = R"sql(
ALTER TABLE session_events ADD COLUMN code TEXT;
ALTER TABLE session_events ADD COLUMN from_phase TEXT;
ALTER TABLE session_events ADD COLUMN to_phase TEXT;
ALTER TABLE session_events ADD COLUMN command TEXT;
ALTER TABLE session_events ADD COLUMN refusal TEXT;
ALTER TABLE session_timing ADD COLUMN dropped_events INTEGER NOT NULL DEFAULT 0;
)sql";

// Version 8 (issue 8, one backend name): the simulated backend was stored as 'simulation' (and
// 'simulated' by RobotBackend::name()); it is 'sim' everywhere now (session/backend_kind.hpp).
constexpr const char* kV8BackendNames = R"sql(
UPDATE sessions SET backend = 'sim' WHERE backend IN ('simulation', 'simulated');
)sql";

// Version 9 (issue 9, the protocols screen): which stored protocols are assigned to which patient.
// protocol_name holds the protocol's identifier (protocols.id). One row per pair; an
// assignment is removed by deleting its row (the audit trail keeps who assigned and unassigned).
// IF NOT EXISTS: the tests that take today's schema back to an older version by hand keep the table.
constexpr const char* kV9PatientProtocols = R"sql(
CREATE TABLE IF NOT EXISTS patient_protocols (
  patient_id    INTEGER NOT NULL REFERENCES patients(id),
  protocol_name TEXT NOT NULL REFERENCES protocols(id),
  assigned_at   TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  assigned_by   INTEGER REFERENCES therapists(id),
  PRIMARY KEY (patient_id, protocol_name)
) STRICT;
CREATE INDEX IF NOT EXISTS patient_protocols_by_protocol ON patient_protocols (protocol_name);
)sql";

// Version 10 (issue 9, the report): the clinic's identity that every report's header shows (one
// row, set by an admin; no row: not set), and the therapists' notes on sessions. A note is never
// changed or deleted: writing a session's note again appends a row, and the newest row of a
// session is its note (the older ones stay, with who wrote them and when).
// IF NOT EXISTS: the tests that take today's schema back to an older version by hand keep the tables.
constexpr const char* kV10ClinicAndNotes = R"sql(
CREATE TABLE IF NOT EXISTS clinic (
  id          INTEGER PRIMARY KEY CHECK (id = 1),
  name        TEXT NOT NULL,
  contact     TEXT NOT NULL DEFAULT '',      -- one line: address, phone
  updated_at  TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  updated_by  INTEGER REFERENCES therapists(id)
) STRICT;

CREATE TABLE IF NOT EXISTS session_notes (
  id          INTEGER PRIMARY KEY,
  session_id  INTEGER NOT NULL REFERENCES sessions(id),
  text        TEXT NOT NULL CHECK (length(text) > 0),
  written_at  TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  written_by  INTEGER REFERENCES therapists(id)
) STRICT;
CREATE INDEX IF NOT EXISTS session_notes_session ON session_notes (session_id, id);
CREATE TRIGGER IF NOT EXISTS session_notes_no_update BEFORE UPDATE ON session_notes
BEGIN SELECT RAISE(ABORT, 'session_notes are kept: UPDATE refused (write a new note)'); END;
CREATE TRIGGER IF NOT EXISTS session_notes_no_delete BEFORE DELETE ON session_notes
BEGIN SELECT RAISE(ABORT, 'session_notes are kept: DELETE refused'); END;
)sql";

// Version 11 (issue 9, the station's robot): device configurations an admin approved for sessions
// (device_approvals.hpp): the canonical JSON of a device file, once each, with who and when.
constexpr const char* kV11DeviceApprovals = R"sql(
CREATE TABLE IF NOT EXISTS approved_device_configs (
  id           INTEGER PRIMARY KEY,
  document     TEXT NOT NULL UNIQUE CHECK (length(document) > 0),   -- canonical JSON
  approved_at  TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  approved_by  INTEGER REFERENCES therapists(id)
) STRICT;
)sql";

constexpr Migration kMigrations[] = {
    {1, "therapists, patients, protocols, audit log", kV1People},
    {2, "sessions, per-joint results, timing, events, chunked time series", kV2Sessions},
    {3, "patient identifiers unique without regard to case", kV3PatientKeys},
    {4, "account lockout and login flag, account policy, hash-chained append-only audit log", kV4AccountsAudit},
    {5, "patient spasm sensitivity, passive-fit notes", kV5SpasmProtection},
    {6, "patients archived instead of deleted; no session for an archived patient", kV6PatientArchive},
    {7, "event codes and parameters, dropped-event count", kV7EventCodes},
    {8, "one name per robot backend: 'simulation' becomes 'sim'", kV8BackendNames},
    {9, "protocols assigned to patients", kV9PatientProtocols},
    {10, "the clinic's identity for report headers; therapists' session notes (kept, never changed)",
     kV10ClinicAndNotes},
    {11, "device configurations approved for sessions", kV11DeviceApprovals},
};
/// Versions 1, 2, ..., kSchemaVersion, each once, in order.
constexpr bool contiguous() {
  for (std::size_t i = 0; i < std::size(kMigrations); ++i)
    if (kMigrations[i].version != static_cast<int>(i) + 1) return false;
  return true;
}
static_assert(std::size(kMigrations) == Database::kSchemaVersion && contiguous(),
              "migrations must be versions 1..kSchemaVersion, contiguous");

}  // namespace

std::span<const Migration> schemaMigrations() noexcept { return kMigrations; }

}  // namespace ulel::database
