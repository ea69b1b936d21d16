#include "cli/cli_support.hpp"

#include <QCoreApplication>
#include <QJsonValue>
#include <cmath>
#include <cstdio>
#include <string>

#include "text/error_text.hpp"

namespace ulel::app {

namespace {
// QCommandLineParser's own texts (its help's headings, --help's description, its parse errors), translated
// by ulel's .qm under Qt's context: Qt's translations (qtbase_*.qm) need not be installed.
[[maybe_unused]] constexpr const char* kQtParserTexts[] = {
    QT_TRANSLATE_NOOP("QCommandLineParser", "Usage: %1"),
    QT_TRANSLATE_NOOP("QCommandLineParser", "[options]"),
    QT_TRANSLATE_NOOP("QCommandLineParser", "Options:"),
    QT_TRANSLATE_NOOP("QCommandLineParser", "Arguments:"),
    QT_TRANSLATE_NOOP("QCommandLineParser", "Displays help on commandline options."),
    QT_TRANSLATE_NOOP("QCommandLineParser", "Displays help including Qt specific options."),
    QT_TRANSLATE_NOOP("QCommandLineParser", "Displays version information."),
    QT_TRANSLATE_NOOP("QCommandLineParser", "Unknown option '%1'."),
    QT_TRANSLATE_NOOP("QCommandLineParser", "Unknown options: %1."),
    QT_TRANSLATE_NOOP("QCommandLineParser", "Missing value after '%1'."),
    QT_TRANSLATE_NOOP("QCommandLineParser", "Unexpected value after '%1'."),
};

/// QCommandLineParser's help begins "Usage: <executable path> [options]": name the command the
/// user typed instead (argv.first(), e.g. "ulel session run").
QString helpTextFor(const QCommandLineParser& parser, const QStringList& argv) {
  QString text = parser.helpText();
  const QStringList app_args = QCoreApplication::arguments();
  if (argv.isEmpty() || app_args.isEmpty()) return text;
  const QString executable = app_args.first();
  const qsizetype at = text.indexOf(executable);
  const qsizetype line_end = text.indexOf(QLatin1Char('\n'));
  if (at >= 0 && (line_end < 0 || at < line_end)) text.replace(at, executable.size(), argv.first());
  return text;
}
}  // namespace

UsageError::UsageError(const UiText& message)
    : std::runtime_error(message.english().toStdString()), message_(message) {}

UsageError::UsageError(const CodedError& cause)
    : std::runtime_error(cause.what()), cause_(std::make_shared<const CodedError>(cause)) {}

QString UsageError::text() const {
  if (cause_) return errorText(*cause_);
  return message_.translated();
}

void parseArguments(QCommandLineParser& parser, const QStringList& argv) {
  if (!parser.parse(argv))  // errorText() is Qt's, already in the user's language
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "%1 (see '%2 --help')"),
                     {parser.errorText(), argv.isEmpty() ? QStringLiteral("ulel") : argv.first()});
  if (parser.optionNames().contains(QStringLiteral("help")) || parser.optionNames().contains(QStringLiteral("h")))
    throw HelpRequested(helpTextFor(parser, argv).toStdString());
}

int dispatchVerb(const QStringList& args, const char* usage, const char* what, std::initializer_list<Verb> verbs) {
  if (args.isEmpty()) throw UsageError(usage);
  const QString verb = args.first();
  const QStringList rest = args.mid(1);
  for (const Verb& v : verbs)
    if (verb == QLatin1String(v.name)) return v.run(rest);
  if (verb == QLatin1String("--help") || verb == QLatin1String("-h")) {
    printOut(Cli::tr(usage) + QStringLiteral("\n"));
    return 0;
  }
  throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "unknown %1 command '%2'; %3"),
                   {QString::fromLatin1(what), verb, UiText(kCliContext, usage)});
}

double parseDouble(const QString& text, const QString& option) {
  bool ok = false;
  const double v = text.trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(v))
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--%1 expects a number, got '%2'"), {option, text});
  return v;
}

long long parseInteger(const QString& text, const QString& option) {
  bool ok = false;
  const long long v = text.trimmed().toLongLong(&ok);
  if (!ok) throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--%1 expects an integer, got '%2'"), {option, text});
  return v;
}

Vec3 parseVec3(const QString& text, const QString& option) {
  const QStringList parts = text.split(QLatin1Char(','));
  if (parts.size() != kJoints)
    throw UsageError(
        QT_TRANSLATE_NOOP("ulel::cli", "--%1 expects three comma-separated numbers (shoulder,elbow,wrist), got '%2'"),
        {option, text});
  Vec3 v;
  for (int i = 0; i < kJoints; ++i) v[i] = parseDouble(parts[i], option);
  return v;
}

QJsonArray toJson(const Vec3& v) { return QJsonArray{v[0], v[1], v[2]}; }

QJsonArray toJson(const Mat3& m) {
  QJsonArray rows;
  for (int i = 0; i < 3; ++i) rows.append(QJsonArray{m(i, 0), m(i, 1), m(i, 2)});
  return rows;
}

void printOut(const QString& text) {
  const QByteArray bytes = text.toUtf8();
  std::fwrite(bytes.constData(), 1, static_cast<size_t>(bytes.size()), stdout);
  std::fflush(stdout);
}

void printJson(const QJsonDocument& json) { printOut(QString::fromUtf8(json.toJson(QJsonDocument::Indented))); }

void printErr(const QString& text) {
  const QByteArray bytes = text.toUtf8();
  std::fwrite(bytes.constData(), 1, static_cast<size_t>(bytes.size()), stderr);
}

}  // namespace ulel::app
