#pragma once
// session::SessionSink storing one session in SQLite (called from the recorder
// thread only; give it a connection of its own).
//
// writeSamples()/writeEvent() only buffer in memory (decimating to the session's
// stored_rate_hz: a sample is kept when cycle % cycle_stride == 0). commit()
// writes everything buffered in ONE transaction: chunk rows (see
// sample_encoding.hpp; a chunk never spans a gap in cycles or a commit), the
// events, and the session's samples_stored / last_sample_t_s. A process killed
// at any point keeps every sample up to its last commit(); the next
// Database open marks the session 'interrupted'.
// finish() commits, then writes the summary (per-joint results, timing, status,
// end time) in one transaction; afterwards the sink refuses further writes.
// Audit: each committed pause/resume/stop/e-stop command and safety trip, and the
// final status (session.completed/stopped/faulted), become audit rows in the same
// transaction, by the session's therapist.
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "ulel/database/record_clock.hpp"
#include "ulel/database/sample_encoding.hpp"
#include "ulel/session/telemetry.hpp"

namespace ulel::database {

class Database;
class Statement;

class SqliteSessionSink final : public session::SessionSink {
 public:
  /// Attaches to an existing session in status 'running' (SessionRepository::create); throws
  /// NotFoundError / ValidationError otherwise. max_chunk_samples: samples per chunk row at most.
  /// end_clock: where finish() reads the session's ended_at (empty: the system clock; see
  /// record_clock.hpp), the same clock that gave its started_at.
  SqliteSessionSink(Database& db, std::int64_t session_id, std::size_t max_chunk_samples = 1000,
                    RecordClock end_clock = {});
  /// Commits what is still buffered (errors swallowed) but does not finish: an unfinished session
  /// stays 'running' and is marked 'interrupted' on the next open.
  ~SqliteSessionSink() override;
  SqliteSessionSink(const SqliteSessionSink&) = delete;
  SqliteSessionSink& operator=(const SqliteSessionSink&) = delete;

  /// Cycles must increase; throws ValidationError otherwise (nothing buffered from that batch).
  void writeSamples(const session::TelemetrySample* samples, std::size_t count) override;
  void writeEvent(const session::SessionEvent& event) override;
  /// Throws DatabaseError ("session N: <SQLite's reason>", e.g. database is locked,
  /// database or disk is full, disk I/O error); the buffers are kept, so a later commit() retries.
  void commit() override;
  /// summary.status must not be Running.
  void finish(const session::SessionSummary& summary) override;

  [[nodiscard]] std::int64_t sessionId() const noexcept { return session_id_; }
  [[nodiscard]] std::uint64_t cycleStride() const noexcept { return stride_; }
  /// Samples made durable so far.
  [[nodiscard]] std::uint64_t committedSamples() const noexcept { return committed_samples_; }
  [[nodiscard]] std::size_t pendingSamples() const noexcept { return pending_.size(); }

 private:
  void requireOpen() const;
  void insertChunk(const session::TelemetrySample* first, std::size_t count);
  void auditEvent(const session::SessionEvent& e, std::string_view message);

  Database& db_;
  std::int64_t session_id_;
  std::optional<std::int64_t> therapist_id_;  ///< who runs the session (actor of its audit rows)
  std::size_t max_chunk_;
  RecordClock end_clock_;
  std::uint64_t stride_ = 1;
  double dt_s_ = 0.001;  ///< time between stored samples
  SampleEncoding encoding_ = SampleEncoding::Float32;
  std::vector<session::TelemetrySample> pending_;
  std::vector<session::SessionEvent> pending_events_;
  std::vector<std::byte> channels_, marks_;  ///< reused encode buffers
  bool have_last_cycle_ = false;
  std::uint64_t last_cycle_ = 0;  ///< last cycle seen (kept or not)
  std::uint64_t committed_samples_ = 0;
  bool finished_ = false;
  std::unique_ptr<Statement> insert_chunk_, insert_event_, update_session_;
};

}  // namespace ulel::database
