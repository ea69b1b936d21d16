#pragma once
// Long database work of the station's shell off the GUI thread: Argon2 hashing (log-in, new
// accounts, password resets) and whole-table reads (the audit trail and its hash-chain check).
//
// The services and their connection are not thread-safe, and the station's own connection
// belongs to the GUI thread. The worker therefore has its own connection to the same file
// (WAL: it sees everything the GUI thread committed, and the GUI thread sees its commits) and
// its own services over it (storage/station_services.hpp). They are created by the first job, in the worker's thread,
// and used by one job at a time: the jobs run on a private pool of exactly one thread, and run() refuses a second job
// while one is in flight (the screens show a busy indicator meanwhile). The job's outcome (its exception, if any)
// reaches `done` on the worker's (GUI) thread.
#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QThreadPool>
#include <exception>
#include <functional>
#include <memory>

#include "storage/station_services.hpp"

namespace ulel::app {

class StationWorker : public QObject {
  Q_OBJECT
 public:
  using Work = std::function<void(StationServices& services)>;
  /// error: nullptr on success, otherwise what the work threw.
  using Done = std::function<void(std::exception_ptr error)>;

  /// database_path: the station's file (Station::databasePath()). cost: Argon2 cost of the
  /// accounts the worker creates or re-passwords (Interactive for real use).
  explicit StationWorker(QString database_path, PasswordCost cost = PasswordCost::Interactive,
                         QObject* parent = nullptr);
  /// Waits for a job in flight (its `done` is not called).
  ~StationWorker() override;
  StationWorker(const StationWorker&) = delete;
  StationWorker& operator=(const StationWorker&) = delete;

  [[nodiscard]] bool busy() const noexcept { return busy_; }
  /// Runs work in the worker thread, then done on this object's thread. False (nothing runs)
  /// while another job is in flight.
  bool run(Work work, Done done);

 Q_SIGNALS:
  void busyChanged(bool busy);

 private:
  QString path_;
  PasswordCost cost_;
  QThreadPool pool_;  // one thread: the connection below is used by one thread at a time
  // Created by the first job in the pool's thread; destroyed after the pool has stopped.
  std::unique_ptr<StationServices> services_;
  QFutureWatcher<std::exception_ptr> watcher_;
  Done done_;
  bool busy_ = false;
};

}  // namespace ulel::app
