#pragma once
// Small helpers shared by the `ulel` subcommands: argument parsing of vectors,
// JSON conversion of Eigen types, verb dispatch, and the error type every command reports.
#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <functional>
#include <initializer_list>
#include <memory>
#include <stdexcept>

#include "ulel/error.hpp"
#include "ulel/types.hpp"

namespace ulel::app {

/// A user error: printed as "ulel <command>: <message>" with exit code 2. Made from a coded
/// error of a lower layer (ulel/error.hpp), it keeps that error and is printed in the user's
/// language (text/error_text.hpp).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  explicit UsageError(const CodedError& cause)
      : std::runtime_error(cause.what()), cause_(std::make_shared<const CodedError>(cause)) {}
  /// The coded error this one reports, or nullptr.
  [[nodiscard]] const CodedError* cause() const noexcept { return cause_.get(); }

 private:
  std::shared_ptr<const CodedError> cause_;
};

/// "--help" was given: main prints the text to stdout and exits with 0.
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
/// ("unknown <what> command '<verb>'; <usage>").
int dispatchVerb(const QStringList& args, const QString& usage, const char* what, std::initializer_list<Verb> verbs);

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

}  // namespace ulel::app
