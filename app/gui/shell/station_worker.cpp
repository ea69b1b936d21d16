#include "gui/shell/station_worker.hpp"

#include <QtConcurrent/QtConcurrentRun>
#include <utility>

namespace ulel::app {

StationWorker::StationWorker(QString database_path, PasswordCost cost, QObject* parent)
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
  services_.reset();
}

bool StationWorker::run(Work work, Done done) {
  if (busy_) return false;
  busy_ = true;
  done_ = std::move(done);
  Q_EMIT busyChanged(true);
  watcher_.setFuture(QtConcurrent::run(&pool_, [this, work = std::move(work)]() -> std::exception_ptr {
    try {
      if (!services_) services_ = std::make_unique<StationServices>(openWorkerConnection(path_.toStdString()), cost_);
      work(*services_);
      return nullptr;
    } catch (...) {
      return std::current_exception();
    }
  }));
  return true;
}

}  // namespace ulel::app
