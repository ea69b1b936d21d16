#include "gui/shell/station_worker.hpp"

#include <QtConcurrent/QtConcurrentRun>
#include <utility>

#include "ulel/database/database.hpp"

namespace ulel::app {

StationWorker::StationWorker(QString database_path, database::PasswordCost cost, QObject* parent)
    : QObject(parent), path_(std::move(database_path)), cost_(cost) {
  pool_.setMaxThreadCount(1);
  pool_.setExpiryTimeout(-1);  // keep the one thread: the connection stays with it
  connect(&watcher_, &QFutureWatcher<std::exception_ptr>::finished, this, [this] {
    const std::exception_ptr error = watcher_.result();
    Done done = std::move(done_);
    done_ = nullptr;
    busy_ = false;
    Q_EMIT busyChanged(false);
    if (done) done(error);
  });
}

StationWorker::~StationWorker() {
  watcher_.disconnect(this);
  pool_.waitForDone();
  access_.reset();
  db_.reset();
}

bool StationWorker::run(Work work, Done done) {
  if (busy_) return false;
  busy_ = true;
  done_ = std::move(done);
  Q_EMIT busyChanged(true);
  watcher_.setFuture(QtConcurrent::run(&pool_, [this, work = std::move(work)]() -> std::exception_ptr {
    try {
      if (!db_) {
        database::DatabaseOptions o;
        o.create_if_missing = false;
        o.mark_running_sessions_interrupted = false;  // the station's own connection did that
        auto db = std::make_unique<database::Database>(path_.toStdString(), o);
        auto access = std::make_unique<AccessControl>(*db, cost_);
        db_ = std::move(db);
        access_ = std::move(access);
      }
      work(*db_, *access_);
      return nullptr;
    } catch (...) {
      return std::current_exception();
    }
  }));
  return true;
}

}  // namespace ulel::app
