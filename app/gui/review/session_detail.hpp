#pragma once
// One recorded session as the review's detail view shows it: its row, the stored time series
// (sample_reader.hpp), its events and its timing statistics. Read on a connection of its own
// (read-only), so the query runs on a worker thread.
#include <QString>
#include <cstdint>
#include <optional>
#include <vector>

#include "ulel/database/sample_encoding.hpp"
#include "ulel/database/sessions.hpp"

namespace ulel::app {

struct SessionDetail {
  database::SessionRecord record;
  std::vector<database::RecordedSample> samples;
  std::vector<database::StoredEvent> events;
  std::optional<session::TimingStatistics> timing;
};

/// Throws database::NotFoundError (unknown session) or DatabaseError.
[[nodiscard]] SessionDetail loadSessionDetail(const QString& database_path, std::int64_t session_id);

}  // namespace ulel::app
