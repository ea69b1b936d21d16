#pragma once
// Small helpers shared by the `ulel` subcommands: argument parsing of vectors,
// JSON conversion of Eigen types, verb dispatch, and the error type every command reports.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <functional>
#include <initializer_list>
#include <memory>
#include <stdexcept>

#include "text/ui_text.hpp"
#include "ulel/error.hpp"
#include "ulel/types.hpp"

namespace ulel::app {

/// The translation context of the command line's own texts (help, messages, errors).
inline constexpr const char* kCliContext = "ulel::cli";

/// The command line's texts in the user's language: Cli::tr("…") (context "ulel::cli").
struct Cli {
  Q_DECLARE_TR_FUNCTIONS(ulel::cli)
};

/// A user error: printed as "ulel <command>: <message>" with exit code 2, in the user's language
/// (main translates it where it prints it; what() is the English). Made from a coded error of a
/// lower layer (ulel/error.hpp), it keeps that error and prints it through text/error_text.hpp.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const UiText& message);
  /// A message of the command line: `source` marked QT_TRANSLATE_NOOP("ulel::cli", …); `args` fill %1, %2, ….
  explicit UsageError(const char* source, std::initializer_list<UiText> args = {})
      : UsageError(UiText(kCliContext, source, args)) {}
  explicit UsageError(const CodedError& cause);
  /// The coded error this one reports, or nullptr.
  [[nodiscard]] const CodedError* cause() const noexcept { return cause_.get(); }
  /// The message in the user's language.
  [[nodiscard]] QString text() const;

 private:
  UiText message_;
  std::shared_ptr<const CodedError> cause_;
};

/// "--help" was given: main prints the text (already in the user's language) to stdout and exits with 0.
class HelpRequested : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses argv (argv[0] is the command's name) without QCommandLineParser::process(), which
/// would exit with 1 by itself: an unknown option, a missing value or a value given to a flag
/// ("--realtime=yes") becomes a UsageError naming it; --help becomes HelpRequested.
void parseArguments(QCommandLineParser& parser, const QStringList& argv);

/// One verb of a subcommand ("ulel patient add"): its name and what runs it on the remaining arguments.
struct Verb {
  const char* name;
  std::function<int(const QStringList&)> run;
};

/// Runs the verb named by args[0] on args[1..] and returns its exit code. "--help" / "-h" prints
/// `usage` to stdout and returns 0; no verb, or an unknown one, throws UsageError
/// ("unknown <what> command '<verb>'; <usage>"). `usage` is marked QT_TRANSLATE_NOOP("ulel::cli", …).
int dispatchVerb(const QStringList& args, const char* usage, const char* what, std::initializer_list<Verb> verbs);

/// "a,b,c" -> Vec3; throws UsageError naming the option on anything else.
[[nodiscard]] Vec3 parseVec3(const QString& text, const QString& option);
/// Parses a finite double; throws UsageError naming the option.
[[nodiscard]] double parseDouble(const QString& text, const QString& option);
[[nodiscard]] long long parseInteger(const QString& text, const QString& option);

[[nodiscard]] QJsonArray toJson(const Vec3& v);
[[nodiscard]] QJsonArray toJson(const Mat3& m);  ///< row-major array of 3 rows

/// Writes text to stdout / stderr (UTF-8).
void printOut(const QString& text);
void printErr(const QString& text);
/// Writes JSON to stdout, indented (every --json output).
void printJson(const QJsonDocument& json);

/// A list command's rows: with `json` (--json), an array of each row's to_json(row); otherwise
/// each row's to_line(row), or `none` when there is no row.
template <typename Rows, typename ToJson, typename ToLine>
void printRows(bool json, const Rows& rows, const QString& none, ToJson to_json, ToLine to_line) {
  if (json) {
    QJsonArray a;
    for (const auto& row : rows) a.append(to_json(row));
    printJson(QJsonDocument(a));
    return;
  }
  if (rows.empty()) printOut(none);
  for (const auto& row : rows) printOut(to_line(row));
}

}  // namespace ulel::app
