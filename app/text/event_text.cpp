#include "text/event_text.hpp"

#include <QCoreApplication>
#include <QLocale>

#include <cmath>
#include <cstring>
#include <string>

#include "text/joint_text.hpp"
#include "ulel/angles.hpp"

namespace ulel::app {

namespace {

constexpr const char* kContext = "ulel::event";

QString translated(const char* text) { return QCoreApplication::translate(kContext, text); }

/// A stable key's translated name, from a table of (key, English) pairs; the key itself if unknown.
template <std::size_t N>
QString named(const char* const (&table)[N][2], const std::string& key) {
  for (const auto& row : table)
    if (key == row[0]) return translated(row[1]);
  return QString::fromStdString(key);
}

constexpr const char* kPhases[][2] = {
    {"idle", QT_TRANSLATE_NOOP("ulel::event", "idle")},
    {"pre-checks", QT_TRANSLATE_NOOP("ulel::event", "pre-checks")},
    {"ramp-in", QT_TRANSLATE_NOOP("ulel::event", "ramp-in")},
    {"exercise", QT_TRANSLATE_NOOP("ulel::event", "exercise")},
    {"paused", QT_TRANSLATE_NOOP("ulel::event", "paused")},
    {"ramp-out", QT_TRANSLATE_NOOP("ulel::event", "ramp-out")},
    {"completed", QT_TRANSLATE_NOOP("ulel::event", "completed")},
    {"stopping", QT_TRANSLATE_NOOP("ulel::event", "stopping")},
    {"stopped", QT_TRANSLATE_NOOP("ulel::event", "stopped")},
    {"faulted", QT_TRANSLATE_NOOP("ulel::event", "faulted")},
};
constexpr const char* kCommands[][2] = {
    {"start", QT_TRANSLATE_NOOP("ulel::event", "start")},
    {"pause", QT_TRANSLATE_NOOP("ulel::event", "pause")},
    {"resume", QT_TRANSLATE_NOOP("ulel::event", "resume")},
    {"stop", QT_TRANSLATE_NOOP("ulel::event", "stop")},
    {"emergency-stop", QT_TRANSLATE_NOOP("ulel::event", "emergency stop")},
};
constexpr const char* kRefusals[][2] = {
    {"command.not_started", QT_TRANSLATE_NOOP("ulel::event", "the session has not started yet")},
    {"command.already_started", QT_TRANSLATE_NOOP("ulel::event", "the session has already started")},
    {"command.not_paused", QT_TRANSLATE_NOOP("ulel::event", "the session is not paused")},
    {"command.already_paused", QT_TRANSLATE_NOOP("ulel::event", "the session is already paused")},
    {"command.not_active", QT_TRANSLATE_NOOP("ulel::event", "the arm is not moving yet")},
    {"command.already_stopping", QT_TRANSLATE_NOOP("ulel::event", "the session is already stopping")},
    {"command.session_ended", QT_TRANSLATE_NOOP("ulel::event", "the session has ended")},
    {"command.mailbox_full", QT_TRANSLATE_NOOP("ulel::event", "too many commands at once")},
};
/// The joint's translated name (text/joint_text.hpp); "arm" for an event of no single joint.
QString joint(int j) {
  return j >= 0 && j < kJoints ? jointLabel(j) : QCoreApplication::translate("ulel::event", "arm");
}
QString fixed(double v, int decimals) { return QLocale().toString(v, 'f', decimals); }

}  // namespace

QString eventText(const database::StoredEvent& e) {
  const std::string& c = e.code;
  if (c == "transition")
    return QCoreApplication::translate("ulel::event", "%1 → %2")
        .arg(named(kPhases, e.from_phase), named(kPhases, e.to_phase));
  if (c == "command.accepted")
    return QCoreApplication::translate("ulel::event", "Command: %1").arg(named(kCommands, e.command));
  if (c == "command.refused")
    return QCoreApplication::translate("ulel::event", "Command refused: %1 (%2)")
        .arg(named(kCommands, e.command), named(kRefusals, e.refusal));
  if (c == "safety.joint_limit")
    return QCoreApplication::translate("ulel::event", "Range of motion exceeded on the %1: %2° (limit %3°)")
        .arg(joint(e.joint), degreesText(e.value), degreesText(e.limit));
  if (c == "safety.velocity_limit")
    return QCoreApplication::translate("ulel::event", "Speed limit exceeded on the %1: %2°/s (limit %3°/s)")
        .arg(joint(e.joint), degreesText(e.value), degreesText(e.limit));
  if (c == "safety.torque_limit")
    return QCoreApplication::translate("ulel::event", "Torque limit exceeded on the %1: %2 N·m (limit %3 N·m)")
        .arg(joint(e.joint), fixed(e.value, 2), fixed(e.limit, 2));
  if (c == "safety.tracking_error")
    return QCoreApplication::translate("ulel::event", "Tracking error too large on the %1: %2° (limit %3°)")
        .arg(joint(e.joint), degreesText(e.value), degreesText(e.limit));
  if (c == "safety.interaction_limit")
    return QCoreApplication::translate("ulel::event", "Interaction torque too large on the %1: %2 N·m (limit %3 N·m)")
        .arg(joint(e.joint), fixed(e.value, 2), fixed(e.limit, 2));
  if (c == "safety.watchdog")
    return QCoreApplication::translate("ulel::event", "Control cycle late: %1 ms (limit %2 ms)")
        .arg(fixed(1e3 * e.value, 1), fixed(1e3 * e.limit, 1));
  if (c == "safety.torque_saturated")
    return QCoreApplication::translate("ulel::event", "Torque command limited on the %1 (limit %2 N·m)")
        .arg(joint(e.joint), fixed(e.limit, 2));
  if (c == "spasm.trip" || c == "spasm.max_reached")
    return QCoreApplication::translate("ulel::event", "Spasm on the %1: %2 N·m (threshold %3 N·m)")
               .arg(joint(e.joint), fixed(e.value, 2), fixed(e.limit, 2)) +
           (c == "spasm.max_reached"
                ? QCoreApplication::translate("ulel::event", "; spasm limit reached, session stopped")
                : QString());
  if (c == "spasm.calm")
    return QCoreApplication::translate("ulel::event", "Spasm on the %1 subsided (peak %2 N·m)")
        .arg(joint(e.joint), fixed(e.value, 2));
  if (c == "spasm.not_subsiding")
    return QCoreApplication::translate("ulel::event", "Spasm on the %1 did not subside: session stopped")
        .arg(joint(e.joint));
  if (c == "prechecks.not_referenced")
    return QCoreApplication::translate("ulel::event",
                                       "Pre-checks failed: the %1's position is not referenced (confirm the "
                                       "reference pose first)")
        .arg(joint(e.joint));
  if (c == "prechecks.not_at_start")
    return QCoreApplication::translate("ulel::event",
                                       "Pre-checks failed: the %1 is %2° from the start position (tolerance %3°)")
        .arg(joint(e.joint), degreesText(std::fabs(e.value)), degreesText(e.limit));
  if (c == "safety.backend_health" && e.joint >= 0 && e.joint < kJoints) {  // a drive fault: value = error code
    const QString code =
        QString::number(static_cast<unsigned>(std::lround(e.value)) & 0xFFFFu, 16).rightJustified(4, u'0').toUpper();
    return QCoreApplication::translate("ulel::event", "Drive fault on the %1 (error code 0x%2): safe stop")
        .arg(joint(e.joint), code);
  }
  if (c == "safety.brake_not_released")
    return QCoreApplication::translate("ulel::event",
                                       "Brake of the %1 not released after %2 s: no torque applied, session stopped")
        .arg(joint(e.joint), fixed(e.value, 2));
  if (c == "safety.brake_not_engaged")
    return QCoreApplication::translate("ulel::event",
                                       "Brake of the %1 not engaged %2 s after the end: drives disabled anyway")
        .arg(joint(e.joint), fixed(e.value, 2));
  if (c == "session.max_length")
    return QCoreApplication::translate("ulel::event", "Maximum session length reached (%1 s): controlled stop")
        .arg(fixed(e.limit, 0));
  return QString::fromStdString(e.message);  // no code (older rows) or no sentence of its own
}

}  // namespace ulel::app
