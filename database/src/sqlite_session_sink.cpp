#include "ulel/database/sqlite_session_sink.hpp"

#include <sqlite3.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>

#include "enum_text.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/database/transaction.hpp"
#include "ulel/session/command_mailbox.hpp"

namespace ulel::database {

using session::SessionEvent;
using session::TelemetrySample;

namespace {

/// The event's code and the parameters its code uses (?8..?12; NULL where unused).
void bindEventParameters(Statement& q, const SessionEvent& e) {
  using session::EventCode;
  auto optional = [&q](int index, bool used, const char* key) {
    if (used) {
      q.bindText(index, key);
    } else {
      q.bindNull(index);
    }
  };
  const bool transition = e.code == EventCode::Transition;
  const bool command = e.code == EventCode::CommandAccepted || e.code == EventCode::CommandRefused;
  optional(8, e.code != EventCode::None, session::toString(e.code));
  optional(9, transition, session::toString(e.from));
  optional(10, transition, session::toString(e.to));
  optional(11, command, session::toString(e.command));
  optional(12, e.code == EventCode::CommandRefused, session::toString(e.refusal));
}

}  // namespace

SqliteSessionSink::SqliteSessionSink(Database& db, std::int64_t session_id, std::size_t max_chunk_samples,
                                     RecordClock end_clock)
    : db_(db), session_id_(session_id), max_chunk_(max_chunk_samples), end_clock_(std::move(end_clock)) {
  if (max_chunk_ == 0 || max_chunk_ > 100000) throw ValidationError("max_chunk_samples must be in 1..100000");
  Statement q(db_,
              "SELECT status, sample_rate_hz, stored_rate_hz, sample_encoding, samples_stored, therapist_id "
              "FROM sessions WHERE id = ?1");
  if (!q.bindInt64(1, session_id).step())
    throw NotFoundError("database.not_found.session", {{"id", session_id}},
                        "no session with id " + std::to_string(session_id));
  if (q.columnText(0) != "running") {
    throw ValidationError("session " + std::to_string(session_id) + " is '" + q.columnText(0) +
                          "', a recorder can only attach to a 'running' session");
  }
  const double rate = q.columnDouble(1);
  const double stored = q.columnDouble(2);
  stride_ = static_cast<std::uint64_t>(std::llround(rate / stored));
  dt_s_ = static_cast<double>(stride_) / rate;
  encoding_ = static_cast<SampleEncoding>(q.columnInt64(3));
  committed_samples_ = static_cast<std::uint64_t>(q.columnInt64(4));
  therapist_id_ = q.columnOptionalInt64(5);
  insert_chunk_ = std::make_unique<Statement>(
      db_,
      "INSERT INTO session_samples (session_id, first_cycle, sample_count, cycle_stride, t_first_s, dt_s, encoding, "
      "channels, marks) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)");
  insert_event_ = std::make_unique<Statement>(
      db_,
      "INSERT INTO session_events (session_id, t_s, kind, joint, value, limit_value, message, code, from_phase, "
      "to_phase, command, refusal) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12)");
  update_session_ = std::make_unique<Statement>(
      db_,
      "UPDATE sessions SET samples_stored = samples_stored + ?2, last_sample_t_s = COALESCE(?3, last_sample_t_s) "
      "WHERE id = ?1 AND status = 'running'");
  pending_.reserve(4096);
}

SqliteSessionSink::~SqliteSessionSink() {
  if (finished_) return;
  try {
    commit();
  } catch (...) {
    // Destructor: the data up to the previous commit is safe; nothing more can be done here.
  }
}

void SqliteSessionSink::requireOpen() const {
  if (finished_) throw ValidationError("session " + std::to_string(session_id_) + " is already finished");
}

void SqliteSessionSink::writeSamples(const TelemetrySample* samples, std::size_t count) {
  requireOpen();
  bool have = have_last_cycle_;
  std::uint64_t last = last_cycle_;
  for (std::size_t i = 0; i < count; ++i) {
    if (have && samples[i].cycle <= last) {
      throw ValidationError("session " + std::to_string(session_id_) + ": sample cycle " +
                            std::to_string(samples[i].cycle) + " does not follow cycle " + std::to_string(last));
    }
    have = true;
    last = samples[i].cycle;
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (samples[i].cycle % stride_ == 0) pending_.push_back(samples[i]);
  }
  have_last_cycle_ = have;
  last_cycle_ = last;
}

void SqliteSessionSink::writeEvent(const SessionEvent& event) {
  requireOpen();
  pending_events_.push_back(event);
}

void SqliteSessionSink::insertChunk(const TelemetrySample* first, std::size_t count) {
  channels_.clear();
  marks_.clear();
  encodeChannels({first, count}, encoding_, channels_);
  encodeMarks({first, count}, marks_);
  Statement& q = *insert_chunk_;
  q.bindInt64(1, session_id_).bindInt64(2, static_cast<std::int64_t>(first->cycle));
  q.bindInt64(3, static_cast<std::int64_t>(count)).bindInt64(4, static_cast<std::int64_t>(stride_));
  q.bindDouble(5, first->t_s).bindDouble(6, dt_s_).bindInt64(7, static_cast<std::int64_t>(encoding_));
  q.bindBlob(8, channels_).bindBlob(9, marks_);
  q.run();
  q.reset();
}

void SqliteSessionSink::commit() {
  requireOpen();
  if (pending_.empty() && pending_events_.empty()) return;
  try {
    Transaction tx(db_);
    std::size_t begin = 0;
    for (std::size_t i = 1; i <= pending_.size(); ++i) {
      const bool split =
          i == pending_.size() || pending_[i].cycle != pending_[i - 1].cycle + stride_ || i - begin >= max_chunk_;
      if (split) {
        insertChunk(&pending_[begin], i - begin);
        begin = i;
      }
    }
    for (const SessionEvent& e : pending_events_) {
      const std::size_t len = strnlen(e.message.data(), e.message.size());
      Statement& q = *insert_event_;
      q.bindInt64(1, session_id_).bindDouble(2, e.t_s).bindText(3, detail::eventKindText(e.kind));
      if (e.joint >= 0 && e.joint < kJoints) {
        q.bindInt64(4, e.joint);
      } else {
        q.bindNull(4);
      }
      q.bindDouble(5, e.value).bindDouble(6, e.limit).bindText(7, std::string_view(e.message.data(), len));
      bindEventParameters(q, e);
      q.run();
      q.reset();
      auditEvent(e, std::string_view(e.message.data(), len));
    }
    Statement& u = *update_session_;
    u.bindInt64(1, session_id_).bindInt64(2, static_cast<std::int64_t>(pending_.size()));
    u.bindOptionalDouble(3, pending_.empty() ? std::nullopt : std::optional<double>(pending_.back().t_s));
    u.run();
    const int updated = db_.changes();
    u.reset();
    if (updated != 1) {
      throw ValidationError("session " + std::to_string(session_id_) +
                            " is no longer 'running' (marked by another "
                            "connection?); samples not stored");
    }
    tx.commit();
  } catch (const DatabaseError& e) {
    insert_chunk_->reset();
    insert_event_->reset();
    update_session_->reset();
    if (e.sqliteCode() == 0 || dynamic_cast<const ValidationError*>(&e) != nullptr) throw;
    // SQLite's own words, without the SQL text: the recorder stores this as the fault's reason.
    throw DatabaseError("session " + std::to_string(session_id_) + ": " + sqlite3_errstr(e.sqliteCode()),
                        e.sqliteCode());
  } catch (...) {
    insert_chunk_->reset();
    insert_event_->reset();
    update_session_->reset();
    throw;
  }
  committed_samples_ += pending_.size();
  pending_.clear();
  pending_events_.clear();
}

void SqliteSessionSink::auditEvent(const SessionEvent& e, std::string_view message) {
  // Commands the therapist (or a front end on their behalf) gave, and every safety trip.
  const char* action = nullptr;
  if (e.kind == session::EventKind::SafetyTrip) {
    action = audit_action::kSafetyTrip;
  } else if (e.kind == session::EventKind::Command && e.code == session::EventCode::CommandAccepted) {
    // By the event's code and command, never by its text (which is free to change).
    switch (e.command) {
      case session::SessionCommand::Pause:
        action = audit_action::kSessionPause;
        break;
      case session::SessionCommand::Resume:
        action = audit_action::kSessionResume;
        break;
      case session::SessionCommand::Stop:
        action = audit_action::kSessionStop;
        break;
      case session::SessionCommand::EmergencyStop:
        action = audit_action::kSessionEmergencyStop;
        break;
      case session::SessionCommand::Start:  // the session row's own 'session.start' covers it
        break;
    }
  }
  if (action == nullptr) return;
  char t[32];
  std::snprintf(t, sizeof t, "t = %.3f s: ", e.t_s);
  AuditLog(db_).record(therapist_id_, action, "session:" + std::to_string(session_id_), t + std::string(message));
}

void SqliteSessionSink::finish(const session::SessionSummary& summary) {
  requireOpen();
  if (summary.status == session::SessionStatus::Running) {
    throw ValidationError("session " + std::to_string(session_id_) + ": finish() needs a final status, not running");
  }
  if (!std::isfinite(summary.duration_s) || summary.duration_s < 0.0) {
    throw ValidationError("session " + std::to_string(session_id_) + ": duration_s must be finite and >= 0");
  }
  // NaN means "not defined" (e.g. the RTE of a joint that stays at q = 0) and is stored as NULL;
  // an infinity is an error.
  for (int j = 0; j < kJoints; ++j) {
    if (std::isinf(summary.rte_percent[j]) || std::isinf(summary.mcv_Nm[j]) || std::isinf(summary.tau_h_rms_Nm[j]) ||
        std::isinf(summary.tau_h_peak_Nm[j])) {
      throw ValidationError("session " + std::to_string(session_id_) + ": summary of joint " + std::to_string(j) +
                            " is infinite");
    }
  }
  commit();
  Transaction tx(db_);
  Statement res(db_,
                "INSERT INTO session_joint_results (session_id, joint, rte_percent, mcv_Nm, tau_h_rms_Nm, "
                "tau_h_peak_Nm) VALUES (?1, ?2, ?3, ?4, ?5, ?6) ON CONFLICT (session_id, joint) DO UPDATE SET "
                "rte_percent = excluded.rte_percent, mcv_Nm = excluded.mcv_Nm, tau_h_rms_Nm = excluded.tau_h_rms_Nm, "
                "tau_h_peak_Nm = excluded.tau_h_peak_Nm");
  for (int j = 0; j < kJoints; ++j) {
    auto defined = [](double v) { return std::isnan(v) ? std::nullopt : std::optional<double>(v); };
    res.bindInt64(1, session_id_).bindInt64(2, j).bindOptionalDouble(3, defined(summary.rte_percent[j]));
    res.bindOptionalDouble(4, defined(summary.mcv_Nm[j])).bindOptionalDouble(5, defined(summary.tau_h_rms_Nm[j]));
    res.bindOptionalDouble(6, defined(summary.tau_h_peak_Nm[j]));
    res.run();
    res.reset();
  }
  const auto& t = summary.timing;
  Statement tim(db_,
                "INSERT OR REPLACE INTO session_timing (session_id, latency_p50_us, latency_p99_us, latency_p999_us, "
                "latency_max_us, compute_p50_us, compute_p99_us, compute_max_us, cycles, overruns, dropped_samples, "
                "realtime_scheduling, memory_locked, dropped_events) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, "
                "?11, ?12, ?13, ?14)");
  tim.bindInt64(1, session_id_).bindDouble(2, t.latency_p50_us).bindDouble(3, t.latency_p99_us);
  tim.bindDouble(4, t.latency_p999_us).bindDouble(5, t.latency_max_us).bindDouble(6, t.compute_p50_us);
  tim.bindDouble(7, t.compute_p99_us).bindDouble(8, t.compute_max_us);
  tim.bindInt64(9, static_cast<std::int64_t>(t.cycles)).bindInt64(10, static_cast<std::int64_t>(t.overruns));
  tim.bindInt64(11, static_cast<std::int64_t>(t.dropped_samples)).bindInt64(12, t.realtime_scheduling ? 1 : 0);
  tim.bindInt64(13, t.memory_locked ? 1 : 0).bindInt64(14, static_cast<std::int64_t>(t.dropped_events)).run();
  Statement end(db_,
                "UPDATE sessions SET status = ?2, duration_s = ?3, samples_produced = ?4, "
                "ended_at = COALESCE(?5, strftime('%Y-%m-%dT%H:%M:%fZ', 'now')) WHERE id = ?1 AND status = 'running'");
  end.bindInt64(1, session_id_).bindText(2, detail::statusText(summary.status)).bindDouble(3, summary.duration_s);
  end.bindOptionalText(5, end_clock_ ? std::optional<std::string>(utcTimeText(end_clock_())) : std::nullopt);
  end.bindInt64(4, static_cast<std::int64_t>(summary.samples)).run();
  if (db_.changes() != 1) {
    throw ValidationError("session " + std::to_string(session_id_) + " is no longer 'running'; summary not stored");
  }
  const char* outcome = summary.status == session::SessionStatus::Completed ? audit_action::kSessionCompleted
                        : summary.status == session::SessionStatus::Faulted ? audit_action::kSessionFaulted
                                                                            : audit_action::kSessionStopped;
  AuditLog(db_).record(
      therapist_id_, outcome, "session:" + std::to_string(session_id_),
      std::string(detail::statusText(summary.status)) + " after " + std::to_string(summary.duration_s) + " s");
  tx.commit();
  finished_ = true;
}

}  // namespace ulel::database
