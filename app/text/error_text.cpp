#include "text/error_text.hpp"

#include <QCoreApplication>
#include <QLocale>
#include <QStringList>
#include <array>
#include <string_view>
#include <utility>
#include <variant>

#include "text/joint_text.hpp"
#include "ulel/angles.hpp"
#include "ulel/joints.hpp"

namespace ulel::app {
namespace {

// One entry per stable code. Placeholders name the error's parameters; an angle parameter
// "x_rad" is shown as {x_deg}, a speed "x_radps" as {x_degps}, an acceleration "x_radps2" as {x_degps2}.
constexpr std::array kTemplates{
    // Protocols: validation (details of protocol.refused).
    ErrorTemplate{"protocol.refused", QT_TRANSLATE_NOOP("error", "protocol \"{protocol}\" refused: ")},
    ErrorTemplate{"protocol.range.below_device_limit",
                  QT_TRANSLATE_NOOP("error",
                                    "{joint}: {quantity} {value_deg}° is below the device limit {limit_deg}° "
                                    "({device_limit_deg}° + {margin_deg}° margin)")},
    ErrorTemplate{"protocol.range.above_device_limit",
                  QT_TRANSLATE_NOOP("error",
                                    "{joint}: {quantity} {value_deg}° is above the device limit {limit_deg}° "
                                    "({device_limit_deg}° - {margin_deg}° margin)")},
    ErrorTemplate{
        "protocol.range.below_patient_minimum",
        QT_TRANSLATE_NOOP("error",
                          "{joint}: {quantity} {value_deg}° is below the patient's prescribed minimum {limit_deg}°")},
    ErrorTemplate{
        "protocol.range.above_patient_maximum",
        QT_TRANSLATE_NOOP("error",
                          "{joint}: {quantity} {value_deg}° is above the patient's prescribed maximum {limit_deg}°")},
    ErrorTemplate{"protocol.range.none_admissible",
                  QT_TRANSLATE_NOOP("error",
                                    "{joint}: no admissible range is left (device range minus margin, "
                                    "intersected with the patient's range)")},
    ErrorTemplate{
        "protocol.patient_range.invalid",
        QT_TRANSLATE_NOOP("error", "{joint}: the patient's range must have finite bounds with minimum below maximum")},
    ErrorTemplate{"protocol.limits.margin_invalid",
                  QT_TRANSLATE_NOOP("error", "the range margin must be a finite, non-negative angle")},
    ErrorTemplate{"protocol.limits.speed_cap_invalid",
                  QT_TRANSLATE_NOOP("error", "the clinical speed cap must be a finite, positive speed")},
    ErrorTemplate{
        "protocol.speed.above_clinical_cap",
        QT_TRANSLATE_NOOP("error", "{joint}: {quantity} {value_degps}°/s exceeds the clinical cap {limit_degps}°/s")},
    ErrorTemplate{
        "protocol.speed.above_device_nominal",
        QT_TRANSLATE_NOOP("error",
                          "{joint}: {quantity} {value_degps}°/s exceeds the device nominal speed {limit_degps}°/s")},
    ErrorTemplate{"protocol.motion.not_finite",
                  QT_TRANSLATE_NOOP("error", "{joint}: minimum and maximum must be finite numbers")},
    ErrorTemplate{
        "protocol.motion.zero_amplitude",
        QT_TRANSLATE_NOOP("error", "{joint}: amplitude is 0 (minimum = maximum = {value_deg}°) on a moving joint")},
    ErrorTemplate{"protocol.motion.max_below_min",
                  QT_TRANSLATE_NOOP("error", "{joint}: maximum {max_deg}° is below minimum {min_deg}°")},
    ErrorTemplate{"protocol.pace.exactly_one",
                  QT_TRANSLATE_NOOP("error", "{joint}: give exactly one of period_s and peak_speed_radps")},
    ErrorTemplate{"protocol.pace.period_invalid",
                  QT_TRANSLATE_NOOP("error", "{joint}: period must be a finite, positive duration (got {value_s} s)")},
    ErrorTemplate{"protocol.pace.peak_speed_invalid",
                  QT_TRANSLATE_NOOP("error", "{joint}: peak speed must be finite and positive")},
    ErrorTemplate{
        "protocol.pace.period_too_long",
        QT_TRANSLATE_NOOP("error", "{joint}: period {value_s} s is longer than the limit of {limit_s} s per cycle")},
    ErrorTemplate{"protocol.pace.peak_speed_too_slow",
                  QT_TRANSLATE_NOOP("error",
                                    "{joint}: peak speed {value_degps}°/s is too slow: one cycle would last "
                                    "{period_s} s, longer than the limit of {limit_s} s")},
    ErrorTemplate{"protocol.ramp.min_duration_invalid",
                  QT_TRANSLATE_NOOP("error", "{ramp}: minimum duration must be finite and non-negative")},
    ErrorTemplate{
        "protocol.ramp.min_duration_too_long",
        QT_TRANSLATE_NOOP("error", "{ramp}: minimum duration {value_s} s is longer than the limit of {limit_s} s")},
    ErrorTemplate{"protocol.ramp.accel_invalid",
                  QT_TRANSLATE_NOOP("error", "{ramp}: acceleration limit must be finite and positive")},
    ErrorTemplate{
        "protocol.ramp.accel_too_low",
        QT_TRANSLATE_NOOP(
            "error", "{ramp}: acceleration limit {value_degps2}°/s² is below the slowest allowed {limit_degps2}°/s²")},
    ErrorTemplate{"protocol.ramp.speed_invalid",
                  QT_TRANSLATE_NOOP("error", "{ramp}: speed limit must be finite and positive")},
    ErrorTemplate{"protocol.ramp.speed_too_low",
                  QT_TRANSLATE_NOOP(
                      "error", "{ramp}: speed limit {value_degps}°/s is below the slowest allowed {limit_degps}°/s")},
    ErrorTemplate{
        "protocol.session.too_long",
        QT_TRANSLATE_NOOP("error",
                          "the session would last at least {value_s} s, longer than the device's maximum "
                          "session length of {limit_s} s (fewer repetitions or sets, shorter periods or rests)")},
    ErrorTemplate{"protocol.order.unknown_joint", QT_TRANSLATE_NOOP("error", "order names an unknown joint")},
    ErrorTemplate{"protocol.order.not_moving",
                  QT_TRANSLATE_NOOP("error", "{joint}: listed in order but does not move")},
    ErrorTemplate{"protocol.order.twice", QT_TRANSLATE_NOOP("error", "{joint}: listed twice in order")},
    ErrorTemplate{"protocol.order.missing", QT_TRANSLATE_NOOP("error", "{joint}: moves but is missing from order")},
    ErrorTemplate{"protocol.progressive.fraction_invalid",
                  QT_TRANSLATE_NOOP("error", "progressive range: start fraction must be in (0, 1]")},
    ErrorTemplate{"protocol.progressive.cycles_out_of_range",
                  QT_TRANSLATE_NOOP("error", "progressive range: cycles must be between 1 and {max} (got {value})")},
    ErrorTemplate{"protocol.rest_pose.not_finite",
                  QT_TRANSLATE_NOOP("error", "{joint}: rest pose must be a finite angle")},
    ErrorTemplate{"protocol.id.empty", QT_TRANSLATE_NOOP("error", "id must not be empty")},
    ErrorTemplate{"protocol.controller.unknown",
                  QT_TRANSLATE_NOOP("error", "unknown controller \"{name}\" (known: {valid})")},
    ErrorTemplate{"protocol.observer.unknown",
                  QT_TRANSLATE_NOOP("error", "unknown observer \"{name}\" (known: {valid})")},
    ErrorTemplate{"protocol.repetitions.out_of_range",
                  QT_TRANSLATE_NOOP("error", "repetitions must be between 1 and {max} (got {value})")},
    ErrorTemplate{"protocol.sets.out_of_range",
                  QT_TRANSLATE_NOOP("error", "sets must be between 1 and {max} (got {value})")},
    ErrorTemplate{"protocol.rest.invalid",
                  QT_TRANSLATE_NOOP("error", "rest between sets must be a finite, non-negative duration")},
    ErrorTemplate{"protocol.rest.too_long",
                  QT_TRANSLATE_NOOP("error", "rest between sets {value_s} s is longer than the limit of {limit_s} s")},
    ErrorTemplate{"protocol.joints.none_moves",
                  QT_TRANSLATE_NOOP("error", "no joint moves: prescribe at least one of shoulder, elbow, wrist")},
    ErrorTemplate{"protocol.start_pose.not_finite",
                  QT_TRANSLATE_NOOP("error", "{joint}: the arm's start pose is not finite")},
    ErrorTemplate{
        "protocol.start_pose.outside_device_range",
        QT_TRANSLATE_NOOP(
            "error",
            "{joint}: the arm's start pose {value_deg}° is outside the device range {min_deg}° to {max_deg}°")},
    // Protocols: files.
    ErrorTemplate{"protocol.file.malformed_json", QT_TRANSLATE_NOOP("error", "malformed JSON: {detail}")},
    ErrorTemplate{"protocol.file.not_an_object", QT_TRANSLATE_NOOP("error", "a protocol file must be a JSON object")},
    ErrorTemplate{"protocol.file.field_missing", QT_TRANSLATE_NOOP("error", "field '{field}' is missing")},
    ErrorTemplate{"protocol.file.field_type", QT_TRANSLATE_NOOP("error", "field '{field}' must be {expected}")},
    ErrorTemplate{"protocol.file.field_out_of_range", QT_TRANSLATE_NOOP("error", "field '{field}' is out of range")},
    ErrorTemplate{"protocol.file.unknown_field", QT_TRANSLATE_NOOP("error", "unknown field '{field}'")},
    ErrorTemplate{"protocol.file.field_conflict",
                  QT_TRANSLATE_NOOP("error", "field '{field}' conflicts with '{other}': give it once")},
    ErrorTemplate{"protocol.file.range_exclusive",
                  QT_TRANSLATE_NOOP("error", "field '{field}': give either min/max or centre/amplitude, not both")},
    ErrorTemplate{"protocol.file.one_pace",
                  QT_TRANSLATE_NOOP(
                      "error", "field '{field}': give exactly one of period_s and peak_speed_radps/peak_speed_degps")},
    ErrorTemplate{"protocol.file.pose_size",
                  QT_TRANSLATE_NOOP("error", "field '{field}' must hold 3 angles (shoulder, elbow, wrist)")},
    ErrorTemplate{
        "protocol.file.format",
        QT_TRANSLATE_NOOP("error", "field '{field}' must be \"{expected}\" (this is not a ULEL protocol file)")},
    ErrorTemplate{
        "protocol.file.version",
        QT_TRANSLATE_NOOP("error", "field '{field}' is {version}: unsupported (this build reads version {supported})")},
    ErrorTemplate{
        "protocol.file.mode",
        QT_TRANSLATE_NOOP("error", "field '{field}' must be \"sequential\" or \"simultaneous\" (got \"{value}\")")},
    ErrorTemplate{
        "protocol.file.order_joint",
        QT_TRANSLATE_NOOP("error",
                          "field '{field}' must list joint names \"shoulder\", \"elbow\", \"wrist\" (got {value})")},
    ErrorTemplate{"protocol.file.cannot_open", QT_TRANSLATE_NOOP("error", "cannot open '{path}': {reason}")},
    ErrorTemplate{"protocol.file.cannot_read", QT_TRANSLATE_NOOP("error", "cannot read '{path}': {reason}")},
    ErrorTemplate{"protocol.file.cannot_write", QT_TRANSLATE_NOOP("error", "cannot write '{path}': {reason}")},
    ErrorTemplate{"protocol.file.not_regular",
                  QT_TRANSLATE_NOOP("error", "'{path}' is not a regular file ({kind}); refused")},
    ErrorTemplate{"protocol.file.too_large",
                  QT_TRANSLATE_NOOP("error", "'{path}' is larger than the limit of {limit_bytes} bytes; refused")},
    ErrorTemplate{
        "protocol.file.read_only",
        QT_TRANSLATE_NOOP("error", "'{path}' is read-only; not replaced (make it writable first to overwrite it)")},
    ErrorTemplate{"protocol.file.not_a_file_name", QT_TRANSLATE_NOOP("error", "'{path}' does not name a file")},
    // Device configurations.
    ErrorTemplate{"device_config.malformed_json",
                  QT_TRANSLATE_NOOP("error", "device configuration: malformed JSON: {detail}")},
    ErrorTemplate{"device_config.not_an_object",
                  QT_TRANSLATE_NOOP("error", "the device configuration must be a JSON object")},
    ErrorTemplate{"device_config.unknown_field",
                  QT_TRANSLATE_NOOP("error", "device configuration: unknown field '{field}'")},
    ErrorTemplate{"device_config.field_type",
                  QT_TRANSLATE_NOOP("error", "device configuration: field '{field}' must be {expected}")},
    ErrorTemplate{"device_config.format",
                  QT_TRANSLATE_NOOP("error", "device configuration: field 'format' must be \"{expected}\"")},
    ErrorTemplate{
        "device_config.version",
        QT_TRANSLATE_NOOP("error",
                          "unsupported device configuration version {version} (this build reads version {supported})")},
    ErrorTemplate{"device_config.invalid", QT_TRANSLATE_NOOP("error", "invalid device configuration: {problem}")},
    ErrorTemplate{"device_config.cannot_read", QT_TRANSLATE_NOOP("error", "cannot read device configuration '{path}'")},
    ErrorTemplate{"device_config.cannot_write",
                  QT_TRANSLATE_NOOP("error", "cannot write device configuration '{path}'")},
    // Database: lookups, the file, migrations.
    ErrorTemplate{"database.not_found.patient", QT_TRANSLATE_NOOP("error", "no patient with id {id}")},
    ErrorTemplate{"database.not_found.patient_identifier",
                  QT_TRANSLATE_NOOP("error", "no patient with identifier '{identifier}'")},
    ErrorTemplate{"database.not_found.protocol", QT_TRANSLATE_NOOP("error", "no protocol with id '{id}'")},
    ErrorTemplate{"database.not_found.session", QT_TRANSLATE_NOOP("error", "no session with id {id}")},
    ErrorTemplate{"database.not_found.therapist", QT_TRANSLATE_NOOP("error", "no therapist with id {id}")},
    ErrorTemplate{"database.not_found.username", QT_TRANSLATE_NOOP("error", "no therapist with username '{username}'")},
    ErrorTemplate{"database.schema.newer",
                  QT_TRANSLATE_NOOP("error",
                                    "database '{path}' has schema version {version}, newer than version {supported} "
                                    "supported by this build; it was not modified (update the application)")},
    ErrorTemplate{"database.schema.negative",
                  QT_TRANSLATE_NOOP("error", "database '{path}' has an invalid negative schema version")},
    ErrorTemplate{"database.foreign.application_id",
                  QT_TRANSLATE_NOOP("error",
                                    "database '{path}' is not a ULEL database (its application_id is "
                                    "{application_id}); it was not modified")},
    ErrorTemplate{"database.foreign.tables",
                  QT_TRANSLATE_NOOP("error",
                                    "database '{path}' is not a ULEL database (it holds tables of another "
                                    "application); it was not modified")},
    ErrorTemplate{"database.migration.failed",
                  QT_TRANSLATE_NOOP("error", "schema migration {version} ({description}) failed: {message}")},
    ErrorTemplate{"database.failure", QT_TRANSLATE_NOOP("error", "database error: {message}")},
    ErrorTemplate{"database.sqlite", QT_TRANSLATE_NOOP("error", "database error: {message}")},
    // The clinic's identity (the reports' header) and the therapists' session notes.
    ErrorTemplate{"clinic.name.invalid",
                  QT_TRANSLATE_NOOP("error", "the clinic's name {problem} (one line of 1 to 120 characters)")},
    ErrorTemplate{
        "clinic.contact.invalid",
        QT_TRANSLATE_NOOP("error", "the clinic's address and phone line {problem} (one line of up to 200 characters)")},
    ErrorTemplate{"device_config.document.invalid",
                  QT_TRANSLATE_NOOP("error", "the device configuration to approve {problem} (up to 1 MiB of JSON)")},
    ErrorTemplate{"session.note.invalid",
                  QT_TRANSLATE_NOOP("error", "the session note {problem} (1 to 4000 characters of text)")},
    ErrorTemplate{"session.note.running",
                  QT_TRANSLATE_NOOP("error", "session {id} has not ended: write its note once it has")},
    // Patients.
    ErrorTemplate{"patient.identifier.invalid",
                  QT_TRANSLATE_NOOP("error",
                                    "patient identifier {problem} (an identifier is 1 to {max_characters} characters, "
                                    "without control or invisible characters or white space at either end)")},
    ErrorTemplate{"patient.identifier.duplicate",
                  QT_TRANSLATE_NOOP("error", "a patient with identifier '{existing}' already exists")},
    ErrorTemplate{"patient.name.empty", QT_TRANSLATE_NOOP("error", "patient name must not be empty")},
    ErrorTemplate{"patient.name.not_utf8", QT_TRANSLATE_NOOP("error", "patient name is not valid UTF-8 text")},
    ErrorTemplate{
        "patient.birth_date.invalid",
        QT_TRANSLATE_NOOP("error", "patient birth date must be a date YYYY-MM-DD from 1900-01-01 on, got '{value}'")},
    ErrorTemplate{"patient.birth_date.future",
                  QT_TRANSLATE_NOOP("error", "patient birth date {value} is in the future (today is {today})")},
    ErrorTemplate{"patient.height.out_of_range",
                  QT_TRANSLATE_NOOP("error", "patient height must be a finite value in (0, {max_m}] m, got {value_m}")},
    ErrorTemplate{
        "patient.mass.out_of_range",
        QT_TRANSLATE_NOOP("error", "patient mass must be a finite value in (0, {max_kg}] kg, got {value_kg}")},
    ErrorTemplate{"patient.range.out_of_bounds",
                  QT_TRANSLATE_NOOP("error",
                                    "patient {joint} prescribed range must be finite and within ±{bound_deg}°, got "
                                    "[{min_deg}°, {max_deg}°]")},
    ErrorTemplate{
        "patient.range.min_not_below_max",
        QT_TRANSLATE_NOOP("error",
                          "patient {joint} prescribed range: minimum {min_deg}° must be below maximum {max_deg}°")},
};

// Words that parameters carry as stable keys: what a limit applies to, a ramp, a type.
struct Word {
  const char* param;
  const char* value;
  const char* source;
};
constexpr std::array kWords{
    Word{"quantity", "min", QT_TRANSLATE_NOOP("error-word", "minimum")},
    Word{"quantity", "max", QT_TRANSLATE_NOOP("error-word", "maximum")},
    Word{"quantity", "rest_pose", QT_TRANSLATE_NOOP("error-word", "rest pose")},
    Word{"quantity", "peak_speed", QT_TRANSLATE_NOOP("error-word", "peak speed")},
    Word{"quantity", "ramp_in", QT_TRANSLATE_NOOP("error-word", "ramp-in speed limit")},
    Word{"quantity", "ramp_out", QT_TRANSLATE_NOOP("error-word", "ramp-out speed limit")},
    Word{"ramp", "ramp_in", QT_TRANSLATE_NOOP("error-word", "ramp-in")},
    Word{"ramp", "ramp_out", QT_TRANSLATE_NOOP("error-word", "ramp-out")},
    Word{"expected", "number", QT_TRANSLATE_NOOP("error-word", "a number")},
    Word{"expected", "numbers", QT_TRANSLATE_NOOP("error-word", "numbers")},
    Word{"expected", "integer", QT_TRANSLATE_NOOP("error-word", "an integer")},
    Word{"expected", "string", QT_TRANSLATE_NOOP("error-word", "a string")},
    Word{"expected", "object", QT_TRANSLATE_NOOP("error-word", "an object")},
    Word{"expected", "array", QT_TRANSLATE_NOOP("error-word", "an array")},
    Word{"expected", "boolean", QT_TRANSLATE_NOOP("error-word", "true or false")},
    Word{"expected", "three_objects",
         QT_TRANSLATE_NOOP("error-word", "an array of exactly 3 objects (shoulder, elbow, wrist)")},
    Word{"expected", "observer", QT_TRANSLATE_NOOP("error-word", "a string naming an observer")},
    // What is wrong with a line of text (clinic.*.invalid, session.note.invalid).
    Word{"problem", "empty", QT_TRANSLATE_NOOP("error-word", "is empty")},
    Word{"problem", "not_utf8", QT_TRANSLATE_NOOP("error-word", "is not valid UTF-8 text")},
    Word{"problem", "too_long", QT_TRANSLATE_NOOP("error-word", "is too long")},
    Word{"problem", "control_character",
         QT_TRANSLATE_NOOP("error-word", "contains a control character (a line break, a tab, ...)")},
    Word{"problem", "edge_space", QT_TRANSLATE_NOOP("error-word", "begins or ends with white space")},
};

const char* templateOf(const std::string& code) {
  for (const auto& t : kTemplates) {
    if (code == t.code) return t.source;
  }
  return nullptr;
}

QString number(double v, int decimals) { return QLocale().toString(v, 'f', decimals); }

QString valueText(const std::string& name, const ErrorValue& value) {
  if (const auto* s = std::get_if<std::string>(&value)) {
    if (name == "joint") {
      if (const auto j = jointIndex(*s)) return jointLabel(*j);
    }
    for (const auto& w : kWords) {
      if (name == w.param && *s == w.value) return QCoreApplication::translate("error-word", w.source);
    }
    return QString::fromStdString(*s);
  }
  if (const auto* i = std::get_if<std::int64_t>(&value)) return QLocale().toString(static_cast<qlonglong>(*i));
  const double d = std::get<double>(value);
  return QLocale().toString(d, 'g', 6);
}

bool endsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

// {name} for every parameter, and the display forms of SI angles and rates in degrees.
void fill(QString& text, const std::vector<ErrorParam>& params) {
  for (const ErrorParam& p : params) {
    const std::string_view n = p.name;
    const auto* d = std::get_if<double>(&p.value);
    const QString shown = d != nullptr && endsWith(n, "_s") ? number(*d, 1) : valueText(p.name, p.value);
    text.replace(QStringLiteral("{%1}").arg(QString::fromStdString(p.name)), shown);
    if (d == nullptr) continue;
    for (const auto& [si, deg] : {std::pair<std::string_view, std::string_view>{"_radps2", "_degps2"},
                                  {"_radps", "_degps"},
                                  {"_rad", "_deg"}}) {
      if (!endsWith(n, si)) continue;
      const std::string key = std::string(n.substr(0, n.size() - si.size())) + std::string(deg);
      text.replace(QStringLiteral("{%1}").arg(QString::fromStdString(key)), number(radToDeg(*d), 1));
      break;
    }
  }
}

}  // namespace

std::span<const ErrorTemplate> errorTemplates() noexcept { return kTemplates; }

QString errorText(const std::string& code, const std::vector<ErrorParam>& params, const std::string& english) {
  const char* source = templateOf(code);
  if (source == nullptr) return QString::fromStdString(english);
  QString text = QCoreApplication::translate("error", source);
  if (text == QString::fromUtf8(source)) return QString::fromStdString(english);  // no translation: English as thrown
  fill(text, params);
  // A file's error: the path in front, unless the text names it.
  if (findParam(params, "path") != nullptr && !QString::fromUtf8(source).contains(QLatin1String("{path}")))
    text = QStringLiteral("%1: %2").arg(valueText("path", *findParam(params, "path")), text);
  return text;
}

QString errorText(const CodedError& error) {
  if (error.details().empty()) return errorText(error.code(), error.params(), error.what());
  const char* source = templateOf(error.code());
  QString head = source != nullptr ? QCoreApplication::translate("error", source) : QString();
  if (source == nullptr || head == QString::fromUtf8(source)) return QString::fromUtf8(error.what());
  fill(head, error.params());
  QStringList parts;
  for (const CodedMessage& m : error.details()) parts << errorText(m.code, m.params, m.text);
  return head + parts.join(QStringLiteral("; "));
}

}  // namespace ulel::app
