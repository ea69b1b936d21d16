#include "gui/station.hpp"

#include <QCoreApplication>
#include <QLocale>
#include <QSettings>
#include <algorithm>

#include "gui/station_page.hpp"
#include "session/session_service.hpp"

namespace ulel::app {

session::BackendKind storedBackend(const QString& stored) {
  if (stored == QLatin1String("can")) return session::BackendKind::Canopen;  // stored before the table's names
  return session::parseBackend(stored.toStdString()).value_or(session::BackendKind::Sim);  // "simulated" too
}

Station::Station(std::unique_ptr<Database> db, QObject* parent)
    : QObject(parent), services_(std::make_unique<StationServices>(std::move(db))) {
  loadSettings();
}

Station::~Station() {
  if (translator_installed_) QCoreApplication::removeTranslator(&translator_);
}

void Station::logIn(const Actor& actor) {
  actor_ = actor;
  Q_EMIT actorChanged();
}

bool Station::logOff(LogOffReason reason) {
  if (active_session_ != nullptr) return false;
  if (actor_) Q_EMIT loggingOff(reason);
  actor_.reset();
  current_patient_.reset();
  Q_EMIT actorChanged();
  return true;
}

void Station::setSettings(const StationSettings& s) {
  const bool language_changed = s.language != settings_.language;
  settings_ = s;
  settings_.auto_logoff_min = std::clamp(settings_.auto_logoff_min, 1, 240);
  saveSettings();
  if (language_changed) applyLanguage();
  Q_EMIT settingsChanged();
}

void Station::applyLanguage() {
  if (translator_installed_) QCoreApplication::removeTranslator(&translator_);
  translator_installed_ = false;
  const QLocale locale(settings_.language == QLatin1String("fr") ? QLocale::French : QLocale::English,
                       settings_.language == QLatin1String("fr") ? QLocale::France : QLocale::UnitedStates);
  QLocale::setDefault(locale);
  if (translator_.load(locale, QStringLiteral("ulel"), QStringLiteral("_"), QStringLiteral(":/i18n")))
    translator_installed_ = QCoreApplication::installTranslator(&translator_);
}

void Station::setCurrentPatient(std::optional<std::int64_t> patient_id) {
  if (patient_id == current_patient_) return;
  current_patient_ = patient_id;
  Q_EMIT currentPatientChanged();
}

void Station::setActiveSession(SessionService* s) {
  active_session_ = s;
  Q_EMIT activeSessionChanged(s != nullptr);
}

bool Station::emergencyStop() {
  if (active_session_ == nullptr) return false;
  (void)active_session_->emergencyStop();  // a refusal means it has already ended: nothing moves
  return true;
}

void Station::loadSettings() {
  QSettings s;
  settings_.language = s.value(QStringLiteral("gui/language"),
                               QLocale().language() == QLocale::French ? QStringLiteral("fr") : QStringLiteral("en"))
                           .toString();
  if (settings_.language != QLatin1String("fr")) settings_.language = QStringLiteral("en");
  settings_.auto_logoff_min = std::clamp(s.value(QStringLiteral("gui/auto_logoff_min"), 10).toInt(), 1, 240);
  settings_.recording_rate_hz = s.value(QStringLiteral("gui/recording_rate_hz"), 100).toInt();
  settings_.robot.can =
      storedBackend(s.value(QStringLiteral("robot/backend")).toString()) == session::BackendKind::Canopen;
  settings_.robot.interface = s.value(QStringLiteral("robot/interface")).toString();
  settings_.robot.device_config = s.value(QStringLiteral("robot/device_config")).toString();
  settings_.robot.period_ms = s.value(QStringLiteral("robot/period_ms"), 0).toInt();
}

void Station::saveSettings() const {
  QSettings s;
  s.setValue(QStringLiteral("gui/language"), settings_.language);
  s.setValue(QStringLiteral("gui/auto_logoff_min"), settings_.auto_logoff_min);
  s.setValue(QStringLiteral("gui/recording_rate_hz"), settings_.recording_rate_hz);
  s.setValue(QStringLiteral("robot/backend"),
             QString::fromUtf8(
                 session::toString(settings_.robot.can ? session::BackendKind::Canopen : session::BackendKind::Sim)));
  s.setValue(QStringLiteral("robot/interface"), settings_.robot.interface);
  s.setValue(QStringLiteral("robot/device_config"), settings_.robot.device_config);
  s.setValue(QStringLiteral("robot/period_ms"), settings_.robot.period_ms);
}

void Station::recordDraftDiscard(LogOffReason reason, const std::string& subject, const std::string& what) {
  if (!actor_) return;
  const std::string details =
      std::string(reason == LogOffReason::Inactivity ? "automatic log-off" : "log-off") + ": " + what + " discarded";
  try {
    services_->audit().record(*actor_, kDraftDiscardAction, subject, details);
  } catch (const DatabaseError& e) {
    qWarning("ulel gui: %s (%s; audit row not written: %s)", details.c_str(), subject.c_str(), e.what());
  }
  qInfo("ulel gui: %s (%s)", details.c_str(), subject.c_str());
}

}  // namespace ulel::app
