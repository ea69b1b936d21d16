#pragma once
// Small helpers shared by the `ulel` subcommands: argument parsing of vectors,
// JSON conversion of Eigen types, and the error type every command reports.
#include <QJsonArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <stdexcept>

#include "ulel/types.hpp"

namespace ulel::app {

/// A user error: printed as "ulel <command>: <message>" with exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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
