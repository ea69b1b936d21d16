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

// Every stable code, the source text of its translation (context "error"): the English text is the
// error's own what(), written once where it is thrown. A translation's placeholders name the error's
// parameters; an angle parameter "x_rad" is shown as {x_deg}, a speed "x_radps" as {x_degps}, an
// acceleration "x_radps2" as {x_degps2}.
constexpr std::array kCodes{
    // Protocols: validation (details of protocol.refused).
    QT_TRANSLATE_NOOP("error", "protocol.refused"),
    QT_TRANSLATE_NOOP("error", "protocol.range.below_device_limit"),
    QT_TRANSLATE_NOOP("error", "protocol.range.above_device_limit"),
    QT_TRANSLATE_NOOP("error", "protocol.range.below_patient_minimum"),
    QT_TRANSLATE_NOOP("error", "protocol.range.above_patient_maximum"),
    QT_TRANSLATE_NOOP("error", "protocol.range.none_admissible"),
    QT_TRANSLATE_NOOP("error", "protocol.patient_range.invalid"),
    QT_TRANSLATE_NOOP("error", "protocol.limits.margin_invalid"),
    QT_TRANSLATE_NOOP("error", "protocol.limits.speed_cap_invalid"),
    QT_TRANSLATE_NOOP("error", "protocol.speed.above_clinical_cap"),
    QT_TRANSLATE_NOOP("error", "protocol.speed.above_device_nominal"),
    QT_TRANSLATE_NOOP("error", "protocol.motion.not_finite"),
    QT_TRANSLATE_NOOP("error", "protocol.motion.zero_amplitude"),
    QT_TRANSLATE_NOOP("error", "protocol.motion.max_below_min"),
    QT_TRANSLATE_NOOP("error", "protocol.pace.exactly_one"),
    QT_TRANSLATE_NOOP("error", "protocol.pace.period_invalid"),
    QT_TRANSLATE_NOOP("error", "protocol.pace.peak_speed_invalid"),
    QT_TRANSLATE_NOOP("error", "protocol.pace.period_too_long"),
    QT_TRANSLATE_NOOP("error", "protocol.pace.peak_speed_too_slow"),
    QT_TRANSLATE_NOOP("error", "protocol.ramp.min_duration_invalid"),
    QT_TRANSLATE_NOOP("error", "protocol.ramp.min_duration_too_long"),
    QT_TRANSLATE_NOOP("error", "protocol.ramp.accel_invalid"),
    QT_TRANSLATE_NOOP("error", "protocol.ramp.accel_too_low"),
    QT_TRANSLATE_NOOP("error", "protocol.ramp.speed_invalid"),
    QT_TRANSLATE_NOOP("error", "protocol.ramp.speed_too_low"),
    QT_TRANSLATE_NOOP("error", "protocol.session.too_long"),
    QT_TRANSLATE_NOOP("error", "protocol.order.unknown_joint"),
    QT_TRANSLATE_NOOP("error", "protocol.order.not_moving"),
    QT_TRANSLATE_NOOP("error", "protocol.order.twice"),
    QT_TRANSLATE_NOOP("error", "protocol.order.missing"),
    QT_TRANSLATE_NOOP("error", "protocol.progressive.fraction_invalid"),
    QT_TRANSLATE_NOOP("error", "protocol.progressive.cycles_out_of_range"),
    QT_TRANSLATE_NOOP("error", "protocol.rest_pose.not_finite"),
    QT_TRANSLATE_NOOP("error", "protocol.id.empty"),
    QT_TRANSLATE_NOOP("error", "protocol.controller.unknown"),
    QT_TRANSLATE_NOOP("error", "protocol.observer.unknown"),
    QT_TRANSLATE_NOOP("error", "protocol.repetitions.out_of_range"),
    QT_TRANSLATE_NOOP("error", "protocol.sets.out_of_range"),
    QT_TRANSLATE_NOOP("error", "protocol.rest.invalid"),
    QT_TRANSLATE_NOOP("error", "protocol.rest.too_long"),
    QT_TRANSLATE_NOOP("error", "protocol.joints.none_moves"),
    QT_TRANSLATE_NOOP("error", "protocol.start_pose.not_finite"),
    QT_TRANSLATE_NOOP("error", "protocol.start_pose.outside_device_range"),
    // Protocols: files.
    QT_TRANSLATE_NOOP("error", "protocol.file.malformed_json"),
    QT_TRANSLATE_NOOP("error", "protocol.file.not_an_object"),
    QT_TRANSLATE_NOOP("error", "protocol.file.field_missing"),
    QT_TRANSLATE_NOOP("error", "protocol.file.field_type"),
    QT_TRANSLATE_NOOP("error", "protocol.file.field_out_of_range"),
    QT_TRANSLATE_NOOP("error", "protocol.file.unknown_field"),
    QT_TRANSLATE_NOOP("error", "protocol.file.field_conflict"),
    QT_TRANSLATE_NOOP("error", "protocol.file.range_exclusive"),
    QT_TRANSLATE_NOOP("error", "protocol.file.one_pace"),
    QT_TRANSLATE_NOOP("error", "protocol.file.pose_size"),
    QT_TRANSLATE_NOOP("error", "protocol.file.format"),
    QT_TRANSLATE_NOOP("error", "protocol.file.version"),
    QT_TRANSLATE_NOOP("error", "protocol.file.mode"),
    QT_TRANSLATE_NOOP("error", "protocol.file.order_joint"),
    QT_TRANSLATE_NOOP("error", "protocol.file.cannot_open"),
    QT_TRANSLATE_NOOP("error", "protocol.file.cannot_read"),
    QT_TRANSLATE_NOOP("error", "protocol.file.cannot_write"),
    QT_TRANSLATE_NOOP("error", "protocol.file.not_regular"),
    QT_TRANSLATE_NOOP("error", "protocol.file.too_large"),
    QT_TRANSLATE_NOOP("error", "protocol.file.read_only"),
    QT_TRANSLATE_NOOP("error", "protocol.file.not_a_file_name"),
    // Device configurations.
    QT_TRANSLATE_NOOP("error", "device_config.malformed_json"),
    QT_TRANSLATE_NOOP("error", "device_config.not_an_object"),
    QT_TRANSLATE_NOOP("error", "device_config.unknown_field"),
    QT_TRANSLATE_NOOP("error", "device_config.field_type"),
    QT_TRANSLATE_NOOP("error", "device_config.format"),
    QT_TRANSLATE_NOOP("error", "device_config.version"),
    QT_TRANSLATE_NOOP("error", "device_config.invalid"),
    QT_TRANSLATE_NOOP("error", "device_config.cannot_read"),
    QT_TRANSLATE_NOOP("error", "device_config.cannot_write"),
    // Database: lookups, the file, migrations.
    QT_TRANSLATE_NOOP("error", "database.not_found.patient"),
    QT_TRANSLATE_NOOP("error", "database.not_found.patient_identifier"),
    QT_TRANSLATE_NOOP("error", "database.not_found.protocol"),
    QT_TRANSLATE_NOOP("error", "database.not_found.session"),
    QT_TRANSLATE_NOOP("error", "database.not_found.therapist"),
    QT_TRANSLATE_NOOP("error", "database.not_found.username"),
    QT_TRANSLATE_NOOP("error", "database.schema.newer"),
    QT_TRANSLATE_NOOP("error", "database.schema.negative"),
    QT_TRANSLATE_NOOP("error", "database.foreign.application_id"),
    QT_TRANSLATE_NOOP("error", "database.foreign.tables"),
    QT_TRANSLATE_NOOP("error", "database.migration.failed"),
    QT_TRANSLATE_NOOP("error", "database.failure"),
    QT_TRANSLATE_NOOP("error", "database.sqlite"),
    // The clinic's identity (the reports' header) and the therapists' session notes.
    QT_TRANSLATE_NOOP("error", "clinic.name.invalid"),
    QT_TRANSLATE_NOOP("error", "clinic.contact.invalid"),
    QT_TRANSLATE_NOOP("error", "device_config.document.invalid"),
    QT_TRANSLATE_NOOP("error", "session.note.invalid"),
    QT_TRANSLATE_NOOP("error", "session.note.running"),
    // Patients.
    QT_TRANSLATE_NOOP("error", "patient.identifier.invalid"),
    QT_TRANSLATE_NOOP("error", "patient.identifier.duplicate"),
    QT_TRANSLATE_NOOP("error", "patient.name.empty"),
    QT_TRANSLATE_NOOP("error", "patient.name.not_utf8"),
    QT_TRANSLATE_NOOP("error", "patient.birth_date.invalid"),
    QT_TRANSLATE_NOOP("error", "patient.birth_date.future"),
    QT_TRANSLATE_NOOP("error", "patient.height.out_of_range"),
    QT_TRANSLATE_NOOP("error", "patient.mass.out_of_range"),
    QT_TRANSLATE_NOOP("error", "patient.range.out_of_bounds"),
    QT_TRANSLATE_NOOP("error", "patient.range.min_not_below_max"),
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

const char* codeOf(const std::string& code) {
  for (const char* c : kCodes) {
    if (code == c) return c;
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

std::span<const char* const> errorCodes() noexcept { return kCodes; }

QString errorText(const std::string& code, const std::vector<ErrorParam>& params, const std::string& english) {
  const char* source = codeOf(code);
  if (source == nullptr) return QString::fromStdString(english);
  QString text = QCoreApplication::translate("error", source);
  if (text == QString::fromUtf8(source)) return QString::fromStdString(english);  // no translation: English as thrown
  // A file's error: the path in front, unless the translation names it.
  const bool path_in_front = findParam(params, "path") != nullptr && !text.contains(QLatin1String("{path}"));
  fill(text, params);
  if (path_in_front) text = QStringLiteral("%1: %2").arg(valueText("path", *findParam(params, "path")), text);
  return text;
}

QString errorText(const CodedError& error) {
  if (error.details().empty()) return errorText(error.code(), error.params(), error.what());
  const char* source = codeOf(error.code());
  QString head = source != nullptr ? QCoreApplication::translate("error", source) : QString();
  if (source == nullptr || head == QString::fromUtf8(source)) return QString::fromUtf8(error.what());
  fill(head, error.params());
  QStringList parts;
  for (const CodedMessage& m : error.details()) parts << errorText(m.code, m.params, m.text);
  return head + parts.join(QStringLiteral("; "));
}

}  // namespace ulel::app
