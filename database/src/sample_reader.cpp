#include "ulel/database/sample_reader.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "ulel/database/database.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/statement.hpp"

namespace ulel::database {
namespace {

void requireSession(Database& db, std::int64_t session_id) {
  Statement q(db, "SELECT 1 FROM sessions WHERE id = ?1");
  if (!q.bindInt64(1, session_id).step())
    throw NotFoundError("database.not_found.session", {{"id", session_id}},
                        "no session with id " + std::to_string(session_id));
}

}  // namespace

std::vector<RecordedSample> readSessionSamples(Database& db, std::int64_t session_id, double t_begin_s,
                                               double t_end_s) {
  requireSession(db, session_id);
  Statement q(db,
              "SELECT first_cycle, sample_count, cycle_stride, t_first_s, dt_s, encoding, channels, marks "
              "FROM session_samples WHERE session_id = ?1 AND t_first_s + (sample_count - 1) * dt_s >= ?2 "
              "AND t_first_s < ?3 ORDER BY first_cycle");
  q.bindInt64(1, session_id).bindDouble(2, t_begin_s).bindDouble(3, t_end_s);
  std::vector<RecordedSample> out;
  {
    Statement n(db,
                "SELECT COALESCE(SUM(sample_count), 0) FROM session_samples WHERE session_id = ?1 AND "
                "t_first_s + (sample_count - 1) * dt_s >= ?2 AND t_first_s < ?3");
    n.bindInt64(1, session_id).bindDouble(2, t_begin_s).bindDouble(3, t_end_s).step();
    out.reserve(static_cast<std::size_t>(n.columnInt64(0)));
  }
  while (q.step()) {
    decodeChunk(static_cast<std::uint64_t>(q.columnInt64(0)), static_cast<std::size_t>(q.columnInt64(1)),
                static_cast<std::uint64_t>(q.columnInt64(2)), q.columnDouble(3), q.columnDouble(4),
                static_cast<SampleEncoding>(q.columnInt64(5)), q.columnBlob(6), q.columnBlob(7), out);
  }
  std::erase_if(out, [&](const RecordedSample& s) { return s.t_s < t_begin_s || s.t_s >= t_end_s; });
  return out;
}

std::vector<RecordedSample> readSessionSamples(Database& db, std::int64_t session_id) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  return readSessionSamples(db, session_id, -kInf, kInf);
}

std::int64_t countSessionSamples(Database& db, std::int64_t session_id) {
  requireSession(db, session_id);
  Statement q(db, "SELECT COALESCE(SUM(sample_count), 0) FROM session_samples WHERE session_id = ?1");
  q.bindInt64(1, session_id).step();
  return q.columnInt64(0);
}

}  // namespace ulel::database
