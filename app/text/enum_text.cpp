#include "text/enum_text.hpp"

#include <QCoreApplication>
#include <array>

#include "ulel/control/controller_kind.hpp"
#include "ulel/observe/observer_kind.hpp"

namespace ulel::app {
namespace {

constexpr const char* kContext = "ulel::enum";

QString translated(const char* source) { return QCoreApplication::translate(kContext, source); }

QString verbatim(std::string_view name) { return QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size())); }

struct NameText {
  std::string_view name;
  const char* title;        // marked for translation
  const char* description;  // marked for translation
};

// The same rows as control::kControllers and observe::kObservers (the tests check both ways).
constexpr std::array<NameText, 4> kControllerTexts{{
    {"aitsmc", QT_TRANSLATE_NOOP("ulel::enum", "AITSMC"),
     QT_TRANSLATE_NOOP("ulel::enum", "adaptive integral terminal sliding-mode control (thesis ch. 4)")},
    {"adaptive", QT_TRANSLATE_NOOP("ulel::enum", "Adaptive"),
     QT_TRANSLATE_NOOP("ulel::enum", "adaptive control with the online parameter estimator (ch. 3)")},
    {"adaptive-noest", QT_TRANSLATE_NOOP("ulel::enum", "Adaptive, no estimator"),
     QT_TRANSLATE_NOOP("ulel::enum", "adaptive control without the estimator (ch. 3)")},
    {"pd", QT_TRANSLATE_NOOP("ulel::enum", "PD"), QT_TRANSLATE_NOOP("ulel::enum", "PD with gravity compensation")},
}};

constexpr std::array<NameText, 6> kObserverTexts{{
    {"sm-momentum", QT_TRANSLATE_NOOP("ulel::enum", "Sliding-mode momentum"),
     QT_TRANSLATE_NOOP("ulel::enum", "third-order sliding-mode observer on the generalized momentum")},
    {"ekf-sm-momentum", QT_TRANSLATE_NOOP("ulel::enum", "EKF + sliding-mode momentum"),
     QT_TRANSLATE_NOOP("ulel::enum", "sliding-mode momentum observer on a positions-only EKF's velocity")},
    {"smo", QT_TRANSLATE_NOOP("ulel::enum", "SMO (thesis)"),
     QT_TRANSLATE_NOOP("ulel::enum", "the thesis's sliding-mode observer (ch. 5)")},
    {"ekf", QT_TRANSLATE_NOOP("ulel::enum", "EKF"), QT_TRANSLATE_NOOP("ulel::enum", "extended Kalman filter")},
    {"momentum", QT_TRANSLATE_NOOP("ulel::enum", "Momentum"),
     QT_TRANSLATE_NOOP("ulel::enum", "generalized-momentum observer")},
    {"none", QT_TRANSLATE_NOOP("ulel::enum", "No observer"), QT_TRANSLATE_NOOP("ulel::enum", "no observer")},
}};

template <std::size_t N>
const NameText* find(const std::array<NameText, N>& table, std::string_view name) {
  for (const auto& t : table)
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace

QString sessionStatusText(session::SessionStatus s) {
  switch (s) {
    case session::SessionStatus::Running:
      return QCoreApplication::translate("ulel::enum", "running");
    case session::SessionStatus::Completed:
      return QCoreApplication::translate("ulel::enum", "completed");
    case session::SessionStatus::Stopped:
      return QCoreApplication::translate("ulel::enum", "stopped");
    case session::SessionStatus::Faulted:
      return QCoreApplication::translate("ulel::enum", "faulted");
    case session::SessionStatus::Interrupted:
      return QCoreApplication::translate("ulel::enum", "interrupted");
  }
  return QString::fromLatin1(session::toString(s));
}

QString phaseText(session::Phase p) {
  switch (p) {
    case session::Phase::Idle:
      return QCoreApplication::translate("ulel::enum", "idle");
    case session::Phase::PreChecks:
      return QCoreApplication::translate("ulel::enum", "pre-checks");
    case session::Phase::RampIn:
      return QCoreApplication::translate("ulel::enum", "ramp-in");
    case session::Phase::Exercise:
      return QCoreApplication::translate("ulel::enum", "exercise");
    case session::Phase::Paused:
      return QCoreApplication::translate("ulel::enum", "paused");
    case session::Phase::RampOut:
      return QCoreApplication::translate("ulel::enum", "ramp-out");
    case session::Phase::Completed:
      return QCoreApplication::translate("ulel::enum", "completed");
    case session::Phase::Stopping:
      return QCoreApplication::translate("ulel::enum", "stopping");
    case session::Phase::Stopped:
      return QCoreApplication::translate("ulel::enum", "stopped");
    case session::Phase::Faulted:
      return QCoreApplication::translate("ulel::enum", "faulted");
  }
  return QString::fromLatin1(session::toString(p));
}

QString sexText(database::Sex s) {
  switch (s) {
    case database::Sex::Female:
      return QCoreApplication::translate("ulel::enum", "female");
    case database::Sex::Male:
      return QCoreApplication::translate("ulel::enum", "male");
    case database::Sex::Other:
      return QCoreApplication::translate("ulel::enum", "other");
    case database::Sex::Unspecified:
      return QCoreApplication::translate("ulel::enum", "not specified");
  }
  return QString::fromLatin1(database::toText(s));
}

QString affectedSideText(database::AffectedSide s) {
  switch (s) {
    case database::AffectedSide::Left:
      return QCoreApplication::translate("ulel::enum", "left");
    case database::AffectedSide::Right:
      return QCoreApplication::translate("ulel::enum", "right");
    case database::AffectedSide::Both:
      return QCoreApplication::translate("ulel::enum", "both");
    case database::AffectedSide::None:
      return QCoreApplication::translate("ulel::enum", "none");
  }
  return QString::fromLatin1(database::toText(s));
}

QString spasmSensitivityText(session::SpasmSensitivity s) {
  switch (s) {
    case session::SpasmSensitivity::Low:
      return QCoreApplication::translate("ulel::enum", "low");
    case session::SpasmSensitivity::Medium:
      return QCoreApplication::translate("ulel::enum", "medium");
    case session::SpasmSensitivity::High:
      return QCoreApplication::translate("ulel::enum", "high");
  }
  return QString::fromLatin1(session::toString(s));
}

QString roleText(database::Role r) {
  switch (r) {
    case database::Role::Therapist:
      return QCoreApplication::translate("ulel::enum", "therapist");
    case database::Role::Admin:
      return QCoreApplication::translate("ulel::enum", "administrator");
  }
  return QString::fromLatin1(database::toText(r));
}

QString auditProblemText(database::AuditProblemKind k) {
  switch (k) {
    case database::AuditProblemKind::EditedRow:
      return QCoreApplication::translate("ulel::enum", "edited");
    case database::AuditProblemKind::InsertedRows:
      return QCoreApplication::translate("ulel::enum", "inserted");
    case database::AuditProblemKind::MissingRows:
      return QCoreApplication::translate("ulel::enum", "missing");
    case database::AuditProblemKind::TailMismatch:
      return QCoreApplication::translate("ulel::enum", "tail");
  }
  return QString::fromLatin1(database::toText(k));
}

QString controllerTitle(std::string_view name) {
  const NameText* t = find(kControllerTexts, name);
  return t ? translated(t->title) : verbatim(name);
}

QString controllerDescription(std::string_view name) {
  const NameText* t = find(kControllerTexts, name);
  return t ? translated(t->description) : QString();
}

QString observerTitle(std::string_view name) {
  const NameText* t = find(kObserverTexts, name);
  return t ? translated(t->title) : verbatim(name);
}

QString observerDescription(std::string_view name) {
  const NameText* t = find(kObserverTexts, name);
  return t ? translated(t->description) : QString();
}

}  // namespace ulel::app
