#include "ulel/database/sessions.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "enum_text.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/patient_identifier.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/database/transaction.hpp"

namespace ulel::database {
namespace {

constexpr const char* kSelect =
    "SELECT s.id, s.patient_id, s.therapist_id, s.protocol_id, p.name, s.backend, s.started_at, s.ended_at, "
    "s.status, s.duration_s, s.device_config_json, s.controller, s.observer, s.sample_rate_hz, s.stored_rate_hz, "
    "s.sample_encoding, s.samples_stored, s.samples_produced, s.last_sample_t_s "
    "FROM sessions s JOIN protocols p ON p.id = s.protocol_id ";

void checkJoint(int joint) {
  if (joint < 0 || joint >= kJoints) {
    throw ValidationError("joint index " + std::to_string(joint) + " out of range 0..2");
  }
}

void checkOptionalFinite(const std::optional<double>& v, const char* field, int joint) {
  if (v && !std::isfinite(*v)) {
    throw ValidationError(std::string("session result ") + field + " of joint " + std::to_string(joint) +
                          " must be finite");
  }
}

bool exists(Database& db, const char* sql, auto bind) {
  Statement q(db, sql);
  bind(q);
  return q.step();
}

SessionRecord readSession(const Statement& q) {
  SessionRecord r;
  r.id = q.columnInt64(0);
  r.patient_id = q.columnInt64(1);
  r.therapist_id = q.columnOptionalInt64(2);
  r.protocol_id = q.columnText(3);
  r.protocol_name = q.columnText(4);
  r.backend = q.columnText(5);
  r.started_at = q.columnText(6);
  r.ended_at = q.columnOptionalText(7);
  r.status = detail::parseStatus(q.columnText(8));
  r.duration_s = q.columnOptionalDouble(9);
  r.device_config_json = q.columnText(10);
  r.controller = q.columnText(11);
  r.observer = q.columnText(12);
  r.sample_rate_hz = q.columnDouble(13);
  r.stored_rate_hz = q.columnDouble(14);
  r.encoding = static_cast<SampleEncoding>(q.columnInt64(15));
  r.samples_stored = q.columnInt64(16);
  r.samples_produced = q.columnOptionalInt64(17);
  r.last_sample_t_s = q.columnOptionalDouble(18);
  return r;
}

void loadJointResults(Database& db, SessionRecord& r) {
  Statement q(db,
              "SELECT joint, rte_percent, mcv_Nm, tau_h_rms_Nm, tau_h_peak_Nm, stiffness_Nm_per_rad, "
              "viscosity_Nms_per_rad, passive_fit_note FROM session_joint_results WHERE session_id = ?1");
  q.bindInt64(1, r.id);
  while (q.step()) {
    JointResult& j = r.joints[static_cast<std::size_t>(q.columnInt64(0))];
    j = {q.columnOptionalDouble(1), q.columnOptionalDouble(2), q.columnOptionalDouble(3), q.columnOptionalDouble(4),
         q.columnOptionalDouble(5), q.columnOptionalDouble(6), q.columnOptionalText(7)};
  }
}

constexpr const char* kNoteSelect =
    "SELECT n.id, n.text, n.written_at, n.written_by, t.username FROM session_notes n "
    "LEFT JOIN therapists t ON t.id = n.written_by ";

SessionNote readNote(const Statement& q) {
  return {q.columnInt64(0), q.columnText(1), q.columnText(2), q.columnOptionalInt64(3), q.columnOptionalText(4)};
}

void loadNote(Database& db, SessionRecord& r) {
  Statement q(db, std::string(kNoteSelect) + "WHERE n.session_id = ?1 ORDER BY n.id DESC LIMIT 1");
  if (q.bindInt64(1, r.id).step()) r.note = readNote(q);
}

/// Why a note is refused: {problem}'s stable key and the English words (nullopt: it is fine).
std::optional<std::pair<const char*, std::string>> noteProblem(const std::string& text) {
  const auto length = utf8Length(text);
  if (!length) return std::pair{"not_utf8", std::string("is not valid UTF-8 text")};
  if (*length > kMaxSessionNoteCharacters)
    return std::pair{"too_long", "is longer than " + std::to_string(kMaxSessionNoteCharacters) + " characters"};
  bool blank = true;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\n' && c != '\t' && c != '\r') || u == 0x7f)
      return std::pair{"control_character", std::string("contains a control character")};
    if (c != ' ' && c != '\n' && c != '\t' && c != '\r') blank = false;
  }
  if (blank) return std::pair{"empty", std::string("is empty")};
  return std::nullopt;
}

}  // namespace

std::int64_t SessionRepository::create(const NewSession& s) { return insert(s, nullptr); }

SessionLease SessionRepository::createOwned(const NewSession& s) {
  SessionLease lease;
  (void)insert(s, &lease);
  return lease;
}

std::int64_t SessionRepository::insert(const NewSession& s, SessionLease* lease) {
  if (!std::isfinite(s.sample_rate_hz) || s.sample_rate_hz <= 0.0) {
    throw ValidationError("session sample_rate_hz must be a positive finite rate, got " +
                          std::to_string(s.sample_rate_hz));
  }
  if (!std::isfinite(s.stored_rate_hz) || s.stored_rate_hz <= 0.0 || s.stored_rate_hz > s.sample_rate_hz) {
    throw ValidationError("session stored_rate_hz must be in (0, sample_rate_hz], got " +
                          std::to_string(s.stored_rate_hz));
  }
  const double stride = s.sample_rate_hz / s.stored_rate_hz;
  if (std::abs(stride - std::round(stride)) > 1e-9 * stride) {
    throw ValidationError("session stored_rate_hz " + std::to_string(s.stored_rate_hz) +
                          " must divide sample_rate_hz " + std::to_string(s.sample_rate_hz));
  }
  if (s.encoding != SampleEncoding::Float32 && s.encoding != SampleEncoding::Float64) {
    throw ValidationError("session sample encoding must be Float32 or Float64");
  }
  if (s.protocol_id.empty()) throw ValidationError("session protocol_id must not be empty");
  if (s.backend.empty()) throw ValidationError("session backend must not be empty");
  if (!nlohmann::json::accept(s.device_config_json)) {
    throw ValidationError("session device_config_json is not valid JSON");
  }
  Transaction tx(db_);
  if (!exists(db_, "SELECT 1 FROM patients WHERE id = ?1", [&](Statement& q) { q.bindInt64(1, s.patient_id); })) {
    throw NotFoundError("database.not_found.patient", {{"id", s.patient_id}},
                        "cannot create session: no patient with id " + std::to_string(s.patient_id));
  }
  if (!exists(db_, "SELECT 1 FROM protocols WHERE id = ?1", [&](Statement& q) { q.bindText(1, s.protocol_id); })) {
    throw NotFoundError("database.not_found.protocol", {{"id", s.protocol_id}},
                        "cannot create session: no protocol with id '" + s.protocol_id + "'");
  }
  if (s.therapist_id &&
      !exists(db_, "SELECT 1 FROM therapists WHERE id = ?1", [&](Statement& q) { q.bindInt64(1, *s.therapist_id); })) {
    throw NotFoundError("database.not_found.therapist", {{"id", *s.therapist_id}},
                        "cannot create session: no therapist with id " + std::to_string(*s.therapist_id));
  }
  Statement ins(db_,
                "INSERT INTO sessions (patient_id, therapist_id, protocol_id, backend, started_at, "
                "device_config_json, controller, observer, sample_rate_hz, stored_rate_hz, sample_encoding) "
                "VALUES (?1, ?2, ?3, ?4, COALESCE(?5, strftime('%Y-%m-%dT%H:%M:%fZ', 'now')), ?6, ?7, ?8, ?9, ?10, "
                "?11)");
  ins.bindInt64(1, s.patient_id).bindOptionalInt64(2, s.therapist_id).bindText(3, s.protocol_id);
  ins.bindText(4, s.backend).bindOptionalText(5, s.started_at).bindText(6, s.device_config_json);
  ins.bindText(7, s.controller).bindText(8, s.observer).bindDouble(9, s.sample_rate_hz);
  ins.bindDouble(10, s.stored_rate_hz).bindInt64(11, static_cast<std::int64_t>(s.encoding)).run();
  const std::int64_t id = db_.lastInsertRowId();
  // A start time given by the caller (a history dated in the past) is said in the audit row, which
  // itself is dated when it is written.
  AuditLog(db_).record(s.therapist_id, audit_action::kSessionStart, "session:" + std::to_string(id),
                       "patient " + std::to_string(s.patient_id) + ", protocol " + s.protocol_id +
                           (s.started_at ? ", recorded as started at " + *s.started_at : std::string()));
  // Under the write lock: no other connection can see the row before its lease is held.
  if (lease != nullptr) *lease = SessionLease::acquire(db_.path(), id);
  tx.commit();
  return id;
}

SessionRecord SessionRepository::get(std::int64_t id) const {
  Statement q(db_, std::string(kSelect) + "WHERE s.id = ?1");
  if (!q.bindInt64(1, id).step())
    throw NotFoundError("database.not_found.session", {{"id", id}}, "no session with id " + std::to_string(id));
  SessionRecord r = readSession(q);
  loadJointResults(db_, r);
  loadNote(db_, r);
  return r;
}

std::vector<SessionRecord> SessionRepository::listByPatient(std::int64_t patient_id) const {
  if (!exists(db_, "SELECT 1 FROM patients WHERE id = ?1", [&](Statement& q) { q.bindInt64(1, patient_id); })) {
    throw NotFoundError("database.not_found.patient", {{"id", patient_id}},
                        "no patient with id " + std::to_string(patient_id));
  }
  Statement q(db_, std::string(kSelect) + "WHERE s.patient_id = ?1 ORDER BY s.started_at, s.id");
  q.bindInt64(1, patient_id);
  std::vector<SessionRecord> out;
  while (q.step()) out.push_back(readSession(q));
  for (auto& r : out) {
    loadJointResults(db_, r);
    loadNote(db_, r);
  }
  return out;
}

std::int64_t SessionRepository::addNote(std::int64_t session_id, const std::string& text,
                                        std::optional<std::int64_t> actor) {
  if (const auto problem = noteProblem(text))
    throw ValidationError("session.note.invalid", {{"problem", std::string(problem->first)}},
                          "the session note " + problem->second);
  Transaction tx(db_);
  Statement status(db_, "SELECT status FROM sessions WHERE id = ?1");
  if (!status.bindInt64(1, session_id).step())
    throw NotFoundError("database.not_found.session", {{"id", session_id}},
                        "no session with id " + std::to_string(session_id));
  if (status.columnText(0) == "running")
    throw ValidationError("session.note.running", {{"id", session_id}},
                          "session " + std::to_string(session_id) + " has not ended: write its note once it has");
  Statement ins(db_, "INSERT INTO session_notes (session_id, text, written_by) VALUES (?1, ?2, ?3)");
  ins.bindInt64(1, session_id).bindText(2, text).bindOptionalInt64(3, actor).run();
  const std::int64_t id = db_.lastInsertRowId();
  AuditLog(db_).record(actor, audit_action::kSessionNote, "session:" + std::to_string(session_id),
                       "note " + std::to_string(id) + ", " + std::to_string(*utf8Length(text)) + " characters");
  tx.commit();
  return id;
}

std::vector<SessionNote> SessionRepository::noteHistory(std::int64_t session_id) const {
  Statement q(db_, std::string(kNoteSelect) + "WHERE n.session_id = ?1 ORDER BY n.id");
  q.bindInt64(1, session_id);
  std::vector<SessionNote> out;
  while (q.step()) out.push_back(readNote(q));
  return out;
}

void SessionRepository::saveJointResult(std::int64_t session_id, int joint, const JointResult& r) {
  checkJoint(joint);
  checkOptionalFinite(r.rte_percent, "rte_percent", joint);
  checkOptionalFinite(r.mcv_Nm, "mcv_Nm", joint);
  checkOptionalFinite(r.tau_h_rms_Nm, "tau_h_rms_Nm", joint);
  checkOptionalFinite(r.tau_h_peak_Nm, "tau_h_peak_Nm", joint);
  checkOptionalFinite(r.stiffness_Nm_per_rad, "stiffness_Nm_per_rad", joint);
  checkOptionalFinite(r.viscosity_Nms_per_rad, "viscosity_Nms_per_rad", joint);
  Statement q(db_,
              "INSERT OR REPLACE INTO session_joint_results (session_id, joint, rte_percent, mcv_Nm, tau_h_rms_Nm, "
              "tau_h_peak_Nm, stiffness_Nm_per_rad, viscosity_Nms_per_rad) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
  q.bindInt64(1, session_id).bindInt64(2, joint).bindOptionalDouble(3, r.rte_percent).bindOptionalDouble(4, r.mcv_Nm);
  q.bindOptionalDouble(5, r.tau_h_rms_Nm).bindOptionalDouble(6, r.tau_h_peak_Nm);
  q.bindOptionalDouble(7, r.stiffness_Nm_per_rad).bindOptionalDouble(8, r.viscosity_Nms_per_rad);
  try {
    q.run();
  } catch (const ConstraintError& e) {
    throw ConstraintError("no session with id " + std::to_string(session_id) + " (" + e.what() + ")", e.sqliteCode());
  }
}

void SessionRepository::setPassiveProperties(std::int64_t session_id, int joint, double stiffness_Nm_per_rad,
                                             double viscosity_Nms_per_rad) {
  checkJoint(joint);
  if (!std::isfinite(stiffness_Nm_per_rad) || !std::isfinite(viscosity_Nms_per_rad)) {
    throw ValidationError("passive stiffness/viscosity of joint " + std::to_string(joint) + " must be finite");
  }
  Statement q(db_,
              "INSERT INTO session_joint_results (session_id, joint, stiffness_Nm_per_rad, viscosity_Nms_per_rad) "
              "VALUES (?1, ?2, ?3, ?4) ON CONFLICT (session_id, joint) DO UPDATE SET "
              "stiffness_Nm_per_rad = excluded.stiffness_Nm_per_rad, "
              "viscosity_Nms_per_rad = excluded.viscosity_Nms_per_rad, passive_fit_note = NULL");
  q.bindInt64(1, session_id).bindInt64(2, joint).bindDouble(3, stiffness_Nm_per_rad);
  q.bindDouble(4, viscosity_Nms_per_rad);
  try {
    q.run();
  } catch (const ConstraintError& e) {
    throw ConstraintError("no session with id " + std::to_string(session_id) + " (" + e.what() + ")", e.sqliteCode());
  }
}

void SessionRepository::setPassiveFitWithheld(std::int64_t session_id, int joint, const std::string& reason) {
  checkJoint(joint);
  if (reason.empty()) throw ValidationError("the reason a passive fit is withheld must not be empty");
  Statement q(db_,
              "INSERT INTO session_joint_results (session_id, joint, passive_fit_note) VALUES (?1, ?2, ?3) "
              "ON CONFLICT (session_id, joint) DO UPDATE SET stiffness_Nm_per_rad = NULL, "
              "viscosity_Nms_per_rad = NULL, passive_fit_note = excluded.passive_fit_note");
  q.bindInt64(1, session_id).bindInt64(2, joint).bindText(3, reason);
  try {
    q.run();
  } catch (const ConstraintError& e) {
    throw ConstraintError("no session with id " + std::to_string(session_id) + " (" + e.what() + ")", e.sqliteCode());
  }
}

std::vector<StoredEvent> SessionRepository::events(std::int64_t session_id) const {
  Statement q(db_,
              "SELECT t_s, kind, joint, value, limit_value, message, code, from_phase, to_phase, command, refusal "
              "FROM session_events WHERE session_id = ?1 ORDER BY t_s, id");
  q.bindInt64(1, session_id);
  std::vector<StoredEvent> out;
  while (q.step()) {
    auto text = [&](int column) { return q.isNull(column) ? std::string() : q.columnText(column); };
    out.push_back({q.columnDouble(0), detail::parseEventKind(q.columnText(1)),
                   q.isNull(2) ? -1 : static_cast<int>(q.columnInt64(2)), q.columnDouble(3), q.columnDouble(4),
                   q.columnText(5), text(6), text(7), text(8), text(9), text(10)});
  }
  return out;
}

std::optional<session::TimingStatistics> SessionRepository::timing(std::int64_t session_id) const {
  Statement q(db_,
              "SELECT latency_p50_us, latency_p99_us, latency_p999_us, latency_max_us, compute_p50_us, "
              "compute_p99_us, compute_max_us, cycles, overruns, dropped_samples, realtime_scheduling, "
              "memory_locked, dropped_events FROM session_timing WHERE session_id = ?1");
  if (!q.bindInt64(1, session_id).step()) return std::nullopt;
  session::TimingStatistics t;
  t.latency_p50_us = q.columnDouble(0);
  t.latency_p99_us = q.columnDouble(1);
  t.latency_p999_us = q.columnDouble(2);
  t.latency_max_us = q.columnDouble(3);
  t.compute_p50_us = q.columnDouble(4);
  t.compute_p99_us = q.columnDouble(5);
  t.compute_max_us = q.columnDouble(6);
  t.cycles = static_cast<std::uint64_t>(q.columnInt64(7));
  t.overruns = static_cast<std::uint64_t>(q.columnInt64(8));
  t.dropped_samples = static_cast<std::uint64_t>(q.columnInt64(9));
  t.realtime_scheduling = q.columnInt64(10) != 0;
  t.memory_locked = q.columnInt64(11) != 0;
  t.dropped_events = static_cast<std::uint64_t>(q.columnInt64(12));
  return t;
}

}  // namespace ulel::database
