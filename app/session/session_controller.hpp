#pragma once
// The session of a front end with an event loop (the GUI's Run-session page): owns the SessionService
// for every backend and runs what waits on a worker thread with a database connection of its own: the
// service's construction (the simulated arm's storage, the real robot's start-up: NMT, SDO
// configuration, referencing, switch-on) and finish() (the engine's join, the brake handshake and
// deactivate(): CiA 402 transitions with a 2 s timeout each on the real robot, then up to 60 s of
// storage retries). The caller's thread only receives the signals, in this order:
//   prepared (service() exists, Ready) or prepareFailed;
//   started (start() was accepted);
//   phase(StoppingRobot), phase(Saving) while finish() runs;
//   finished (the outcome, or why the end could not be stored); service() is gone after it.
// Commands and observation go to service() directly: they never wait (session_service.hpp).
//
// Threads: the object lives in the caller's thread (the GUI thread); one worker at a time. The
// destructor waits for a running worker, then destroys the service (a live session is emergency-stopped
// and stored by the service's destructor). QtCore only.
#include <QObject>
#include <QString>
#include <QTimer>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "access/access_control.hpp"
#include "session/session_request.hpp"
#include "session/session_service.hpp"

class QThread;

namespace ulel::database {
class Database;
}

namespace ulel::app {

class SessionController : public QObject {
  Q_OBJECT
 public:
  enum class Stage : std::uint8_t {
    Idle,           ///< no service
    Preparing,      ///< the worker constructs the service
    Ready,          ///< prepared, waiting for start()
    Running,        ///< started; the page drains it until it has Ended
    StoppingRobot,  ///< finish(): the engine joins, brakes engage, the backend deactivates
    Saving,         ///< finish(): the backend is off; the end is being stored
  };

  explicit SessionController(QObject* parent = nullptr);
  ~SessionController() override;
  SessionController(const SessionController&) = delete;
  SessionController& operator=(const SessionController&) = delete;

  /// Constructs the service on the worker, on its own connection to the file at db_path. False (nothing
  /// done) unless Idle.
  bool prepare(std::string db_path, Actor actor, SessionRequest request);
  /// The service from prepared() until finished(); nullptr otherwise.
  [[nodiscard]] SessionService* service() const noexcept { return service_.get(); }
  [[nodiscard]] Stage stage() const noexcept { return stage_; }
  /// The worker runs (Preparing, StoppingRobot, Saving).
  [[nodiscard]] bool busy() const noexcept { return worker_ != nullptr; }
  /// The service's start(); emits started() when accepted.
  session::CommandRefusal start();
  /// Runs the service's finish() on the worker (Ready: stored Stopped, without motion). No-op unless Ready
  /// or Running.
  void finish();

 Q_SIGNALS:
  void prepared();
  void prepareFailed(std::exception_ptr error);
  void started();
  void phase(ulel::app::SessionController::Stage stage);
  /// outcome: what finish() returned; error: why the end could not be stored (English) if it threw.
  void finished(const std::optional<ulel::app::SessionOutcome>& outcome, const QString& error);

 private:
  void setStage(Stage s);
  void runWorker(std::function<void()> work, std::function<void()> done);
  void release(std::unique_ptr<SessionService> service, std::unique_ptr<database::Database> db);

  std::unique_ptr<database::Database> db_;  // declared before service_: destroyed after it
  std::unique_ptr<SessionService> service_;
  Stage stage_ = Stage::Idle;
  QThread* worker_ = nullptr;
  std::vector<QThread*> releasing_;  // threads destroying finished services
  QTimer stage_poll_;                // StoppingRobot -> Saving once the service reports the backend stopped
  // Written by the finishing worker, read once it has ended (QThread::finished orders them).
  std::optional<SessionOutcome> outcome_;
  QString finish_error_;
};

}  // namespace ulel::app
