#pragma once
// Therapy sessions: creation (status 'running'), per-joint results, events,
// timing, and listing a patient's sessions in date order. The time series is
// written by SqliteSessionSink and read back by sample_reader.hpp.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ulel/database/sample_encoding.hpp"
#include "ulel/database/session_lease.hpp"
#include "ulel/session/backend_kind.hpp"
#include "ulel/session/telemetry.hpp"

namespace ulel::database {

class Database;

struct NewSession {
  std::int64_t patient_id = 0;
  std::optional<std::int64_t> therapist_id;
  std::string protocol_id;
  /// The backend's stable name (session/backend_kind.hpp): "sim", "canopen".
  std::string backend = std::string(session::toString(session::BackendKind::Sim));
  std::string device_config_json = "{}";  ///< device configuration used (JSON object)
  std::string controller;                 ///< e.g. "computed-torque"
  std::string observer;                   ///< e.g. "momentum", "" for none
  double sample_rate_hz = 1000.0;         ///< control cycle rate
  double stored_rate_hz = 100.0;          ///< time-series rate on disk; must divide sample_rate_hz (1000: lossless)
  SampleEncoding encoding = SampleEncoding::Float32;
  std::optional<std::string> started_at;  ///< ISO-8601 UTC; nullopt: now
};

/// Per-joint results; nullopt where not computed (e.g. no observer, no identification).
struct JointResult {
  std::optional<double> rte_percent;
  std::optional<double> mcv_Nm;
  std::optional<double> tau_h_rms_Nm;
  std::optional<double> tau_h_peak_Nm;
  std::optional<double> stiffness_Nm_per_rad;   ///< identified passive stiffness
  std::optional<double> viscosity_Nms_per_rad;  ///< identified passive viscosity
  /// Why stiffness and viscosity were withheld (poor conditioning, low R², negative value).
  std::optional<std::string> passive_fit_note;
};

/// A therapist's note on a session (the newest version; older ones are kept, noteHistory()).
struct SessionNote {
  std::int64_t id = 0;
  std::string text;                        ///< as written (line breaks kept)
  std::string written_at;                  ///< ISO-8601 UTC
  std::optional<std::int64_t> written_by;  ///< therapist id (nullopt: setup mode)
  std::optional<std::string> author;       ///< that therapist's username
};
/// A note is 1..kMaxSessionNoteCharacters characters (Unicode code points) of valid UTF-8, not
/// only white space, without control characters other than line breaks and tabs.
inline constexpr std::size_t kMaxSessionNoteCharacters = 4000;

struct SessionRecord {
  std::int64_t id = 0;
  std::int64_t patient_id = 0;
  std::optional<std::int64_t> therapist_id;
  std::string protocol_id;
  std::string protocol_name;
  std::string backend;
  std::string started_at;
  std::optional<std::string> ended_at;
  session::SessionStatus status = session::SessionStatus::Running;
  std::optional<double> duration_s;
  std::string device_config_json;
  std::string controller;
  std::string observer;
  double sample_rate_hz = 0.0;
  double stored_rate_hz = 0.0;
  SampleEncoding encoding = SampleEncoding::Float32;
  std::int64_t samples_stored = 0;               ///< committed time-series samples
  std::optional<std::int64_t> samples_produced;  ///< engine's count (from the summary)
  std::optional<double> last_sample_t_s;
  std::array<JointResult, kJoints> joints{};
  std::optional<SessionNote> note;  ///< the therapist's note (newest version), if any
};

struct StoredEvent {
  double t_s = 0.0;
  session::EventKind kind = session::EventKind::Info;
  int joint = -1;
  double value = 0.0;
  double limit = 0.0;
  std::string message;  ///< English text as stored
  /// Stable keys (session/event_code.hpp, toString of Phase, SessionCommand, CommandRefusal);
  /// "" for rows stored before events had codes, and for parameters the code does not use.
  std::string code;
  std::string from_phase, to_phase;  ///< code "transition"
  std::string command;               ///< codes "command.accepted", "command.refused"
  std::string refusal;               ///< code "command.refused", e.g. "command.not_paused"
};

class SessionRepository {
 public:
  explicit SessionRepository(Database& db) : db_(db) {}

  /// New session with status 'running' (audit entry 'session.start' by therapist_id). Throws ValidationError (rates,
  /// JSON), NotFoundError / ConstraintError (unknown patient, therapist or protocol).
  /// The row has no owner: any later open of the database marks it 'interrupted' while it is
  /// still 'running' (imports, tests). A session that records uses createOwned().
  std::int64_t create(const NewSession& s);
  /// create() and the session's lease, taken before the row becomes visible to other
  /// connections: while the lease lives the session is never marked interrupted. Throws as
  /// create(), or DatabaseError if the lock file beside the database cannot be used.
  [[nodiscard]] SessionLease createOwned(const NewSession& s);
  [[nodiscard]] SessionRecord get(std::int64_t id) const;
  /// A patient's sessions, oldest first, each with its per-joint results.
  [[nodiscard]] std::vector<SessionRecord> listByPatient(std::int64_t patient_id) const;

  /// Writes all fields of one joint's results (insert or replace).
  void saveJointResult(std::int64_t session_id, int joint, const JointResult& r);
  /// Sets only the identified passive properties of one joint, keeping the other results.
  void setPassiveProperties(std::int64_t session_id, int joint, double stiffness_Nm_per_rad,
                            double viscosity_Nms_per_rad);
  /// Records that the joint's passive fit was not physically meaningful: stiffness and
  /// viscosity stay NULL and `reason` is kept (shown by the report). Not empty.
  void setPassiveFitWithheld(std::int64_t session_id, int joint, const std::string& reason);

  /// Writes the therapist's note on an ended session (a new version: the older ones are kept) and
  /// audits 'session.note' by `actor`, in one transaction. Returns the note's id. Throws
  /// NotFoundError (no such session), ValidationError "session.note.invalid" {problem: "empty",
  /// "not_utf8", "too_long", "control_character"} (see
  /// kMaxSessionNoteCharacters) or "session.note.running" {id} (the session has not ended).
  std::int64_t addNote(std::int64_t session_id, const std::string& text, std::optional<std::int64_t> actor);
  /// Every version of the session's note, oldest first.
  [[nodiscard]] std::vector<SessionNote> noteHistory(std::int64_t session_id) const;

  [[nodiscard]] std::vector<StoredEvent> events(std::int64_t session_id) const;
  [[nodiscard]] std::optional<session::TimingStatistics> timing(std::int64_t session_id) const;

 private:
  std::int64_t insert(const NewSession& s, SessionLease* lease);

  Database& db_;
};

}  // namespace ulel::database
