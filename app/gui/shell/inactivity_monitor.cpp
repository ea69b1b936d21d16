#include "gui/shell/inactivity_monitor.hpp"

#include <QCoreApplication>
#include <QEvent>

#include "gui/station.hpp"

namespace ulel::app {

InactivityMonitor::InactivityMonitor(Station& station, QObject* parent) : QObject(parent), station_(station) {
  setObjectName(QStringLiteral("inactivityMonitor"));
  timer_.setSingleShot(true);
  timer_.setTimerType(Qt::PreciseTimer);  // minutes either way; precise so that remainingMs() is exact
  connect(&timer_, &QTimer::timeout, this, &InactivityMonitor::expire);
  connect(&station_, &Station::actorChanged, this, &InactivityMonitor::restart);
  connect(&station_, &Station::activeSessionChanged, this, &InactivityMonitor::restart);
  connect(&station_, &Station::settingsChanged, this, &InactivityMonitor::restart);
  QCoreApplication::instance()->installEventFilter(this);
  restart();
}

InactivityMonitor::~InactivityMonitor() {
  if (QCoreApplication::instance() != nullptr) QCoreApplication::instance()->removeEventFilter(this);
}

int InactivityMonitor::timeoutMs() const {
  return override_ms_ ? *override_ms_ : station_.settings().auto_logoff_min * 60 * 1000;
}

void InactivityMonitor::setTimeoutMs(std::optional<int> timeout_ms) {
  override_ms_ = timeout_ms;
  restart();
}

bool InactivityMonitor::eventFilter(QObject* watched, QEvent* event) {
  switch (event->type()) {
    case QEvent::KeyPress:
    case QEvent::MouseButtonPress:
    case QEvent::MouseMove:
    case QEvent::Wheel:
    case QEvent::TouchBegin:
    case QEvent::TouchUpdate:
      if (timer_.isActive()) timer_.start(timeoutMs());
      break;
    default:
      break;
  }
  return QObject::eventFilter(watched, event);
}

void InactivityMonitor::restart() {
  if (station_.actor() && station_.activeSession() == nullptr)
    timer_.start(timeoutMs());
  else
    timer_.stop();
}

void InactivityMonitor::expire() {
  // A session that started without a signal reaching us yet still wins: never log off under it.
  if (station_.activeSession() != nullptr || !station_.actor()) return;
  if (station_.logOff(LogOffReason::Inactivity)) Q_EMIT loggedOff();
}

}  // namespace ulel::app
