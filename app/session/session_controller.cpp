#include "session/session_controller.hpp"

#include <QThread>
#include <algorithm>
#include <utility>

#include "ulel/database/database.hpp"

namespace ulel::app {

SessionController::SessionController(QObject* parent) : QObject(parent) {
  stage_poll_.setInterval(10);
  connect(&stage_poll_, &QTimer::timeout, this, [this] {
    if (stage_ == Stage::StoppingRobot && service_ && service_->backendStopped()) setStage(Stage::Saving);
    if (stage_ != Stage::StoppingRobot) stage_poll_.stop();
  });
}

SessionController::~SessionController() {
  stage_poll_.stop();
  for (QThread* t : releasing_) {
    t->wait();
    delete t;
  }
  if (worker_ != nullptr) {
    worker_->wait();  // the window closes while the worker runs: let it end
    delete worker_;
    worker_ = nullptr;
  }
  service_.reset();  // a live session is emergency-stopped and its end stored (the service's destructor)
  db_.reset();
}

void SessionController::setStage(Stage s) {
  if (stage_ == s) return;
  stage_ = s;
  Q_EMIT phase(s);
}

void SessionController::runWorker(std::function<void()> work, std::function<void()> done) {
  worker_ = QThread::create(std::move(work));
  worker_->setObjectName(QStringLiteral("sessionWorker"));
  connect(worker_, &QThread::finished, this, [this, done = std::move(done)] {
    worker_->deleteLater();
    worker_ = nullptr;
    done();
  });
  worker_->start();
}

void SessionController::release(std::unique_ptr<SessionService> service, std::unique_ptr<database::Database> db) {
  // A finished service's destructor closes the bus and the recorder's connection (tens of ms): off this thread too.
  auto holder = std::make_shared<std::pair<std::unique_ptr<SessionService>, std::unique_ptr<database::Database>>>(
      std::move(service), std::move(db));
  QThread* t = QThread::create([holder] {
    holder->first.reset();
    holder->second.reset();
  });
  releasing_.push_back(t);
  connect(t, &QThread::finished, this, [this, t] {
    releasing_.erase(std::remove(releasing_.begin(), releasing_.end(), t), releasing_.end());
    t->deleteLater();
  });
  t->start();
}

bool SessionController::prepare(std::string db_path, Actor actor, SessionRequest request) {
  if (stage_ != Stage::Idle || worker_ != nullptr) return false;
  setStage(Stage::Preparing);
  // The worker fills its own holder; the members take it over on this thread once it has ended (service() is
  // read here meanwhile).
  struct Prepared {
    std::unique_ptr<database::Database> db;
    std::unique_ptr<SessionService> service;
    std::exception_ptr error;
  };
  auto p = std::make_shared<Prepared>();
  runWorker(
      [p, path = std::move(db_path), actor = std::move(actor), request = std::move(request)] {
        try {
          p->db = std::make_unique<database::Database>(path);
          p->service = std::make_unique<SessionService>(*p->db, actor, request);
        } catch (...) {
          p->error = std::current_exception();
          p->service.reset();
          p->db.reset();
        }
      },
      [this, p] {
        if (!p->service) {
          setStage(Stage::Idle);
          Q_EMIT prepareFailed(p->error);
          return;
        }
        db_ = std::move(p->db);
        service_ = std::move(p->service);
        setStage(Stage::Ready);
        Q_EMIT prepared();
      });
  return true;
}

session::CommandRefusal SessionController::start() {
  if (!service_ || stage_ != Stage::Ready) return session::CommandRefusal::NotStarted;
  const session::CommandRefusal r = service_->start();
  if (r == session::CommandRefusal::None) {
    setStage(Stage::Running);
    Q_EMIT started();
  }
  return r;
}

void SessionController::finish() {
  if (!service_ || worker_ != nullptr || (stage_ != Stage::Ready && stage_ != Stage::Running)) return;
  outcome_.reset();
  finish_error_.clear();
  setStage(Stage::StoppingRobot);
  stage_poll_.start();
  runWorker(
      [this] {
        try {
          outcome_ = service_->finish();
        } catch (const std::exception& e) {
          finish_error_ = QString::fromStdString(e.what());
        } catch (...) {
          finish_error_ = QStringLiteral("unknown error");
        }
      },
      [this] {
        stage_poll_.stop();
        // The receivers forget the service first (the station's emergency stop points at it), then it goes:
        // finished, its destructor only releases (the device lock, the connections).
        std::unique_ptr<SessionService> service = std::move(service_);
        std::unique_ptr<database::Database> db = std::move(db_);
        const std::optional<SessionOutcome> outcome = std::move(outcome_);
        outcome_.reset();
        setStage(Stage::Idle);
        Q_EMIT finished(outcome, finish_error_);
        release(std::move(service), std::move(db));
      });
}

}  // namespace ulel::app
