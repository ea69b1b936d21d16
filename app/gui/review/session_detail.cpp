#include "gui/review/session_detail.hpp"

#include "ulel/database/database.hpp"
#include "ulel/database/sample_reader.hpp"

namespace ulel::app {

SessionDetail loadSessionDetail(const QString& database_path, std::int64_t session_id) {
  database::Database db(database_path.toStdString(), database::DatabaseOptions::reader());
  const database::SessionRepository sessions(db);
  SessionDetail d;
  d.record = sessions.get(session_id);
  d.samples = database::readSessionSamples(db, session_id);
  d.events = sessions.events(session_id);
  d.timing = sessions.timing(session_id);
  return d;
}

}  // namespace ulel::app
