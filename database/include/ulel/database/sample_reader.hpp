#pragma once
// Reads a session's stored time series back (for tests, metrics and plots).
#include <cstdint>
#include <vector>

#include "ulel/database/sample_encoding.hpp"

namespace ulel::database {

class Database;

/// Every committed sample of the session, in cycle order. Throws NotFoundError for an unknown
/// session, DatabaseError for a corrupt chunk.
[[nodiscard]] std::vector<RecordedSample> readSessionSamples(Database& db, std::int64_t session_id);
/// Samples with t_begin_s <= t_s < t_end_s (whole chunks are decoded, then filtered).
[[nodiscard]] std::vector<RecordedSample> readSessionSamples(Database& db, std::int64_t session_id, double t_begin_s,
                                                             double t_end_s);
/// Number of stored samples (sum over the chunk rows, without decoding).
[[nodiscard]] std::int64_t countSessionSamples(Database& db, std::int64_t session_id);

}  // namespace ulel::database
