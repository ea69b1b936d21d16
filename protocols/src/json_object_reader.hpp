#pragma once
// Private helper of protocol_file.cpp: reads the fields of one JSON object, each
// read registering the key as known, so finish() can refuse every unknown field.
// Errors are ProtocolErrors naming the full field path ("joints.elbow.min_deg").
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ulel/protocols/protocol_error.hpp"

namespace ulel::protocols::detail {

/// nlohmann's message without its "[json.exception.parse_error.101] " prefix, e.g.
/// "parse error at line 3, column 14: syntax error ..." or "number overflow parsing '1e999'".
[[nodiscard]] std::string describeJsonError(const nlohmann::json::exception& e);

/// A unit suffix of a field name and its factor to SI ("_deg" -> pi/180).
struct Unit {
  const char* suffix;
  double to_si;
};

class JsonObjectReader {
 public:
  /// `path` is the prefix of this object's fields, "" at the top level, "ramp_in." inside.
  JsonObjectReader(const nlohmann::json& object, std::string path);

  [[nodiscard]] bool has(const std::string& key);
  [[nodiscard]] std::string field(const std::string& key) const { return path_ + key; }
  /// Throws ProtocolError `code` with parameters {field: the full path of key, extra...} and
  /// the message "field '<path>' <what>".
  [[noreturn]] void fail(const std::string& key, const std::string& code, const std::string& what,
                         std::vector<ErrorParam> extra = {}) const;

  [[nodiscard]] const nlohmann::json& required(const std::string& key);
  [[nodiscard]] double number(const std::string& key);
  [[nodiscard]] std::optional<double> optionalNumber(const std::string& key);
  [[nodiscard]] int integer(const std::string& key);
  [[nodiscard]] std::optional<int> optionalInteger(const std::string& key);
  [[nodiscard]] std::string string(const std::string& key);
  [[nodiscard]] std::optional<std::string> optionalString(const std::string& key);
  [[nodiscard]] const nlohmann::json* optionalObject(const std::string& key);
  [[nodiscard]] const nlohmann::json* optionalArray(const std::string& key);
  /// At most one of base + unit.suffix present; its value converted to SI.
  template <size_t N>
  [[nodiscard]] std::optional<double> optionalQuantity(const std::string& base, const Unit (&units)[N]) {
    std::optional<double> value;
    std::string found;
    for (const Unit& u : units) {
      const std::string key = base + u.suffix;
      if (const auto v = optionalNumber(key)) {
        if (value)
          fail(key, "protocol.file.field_conflict", "conflicts with '" + field(found) + "': give the quantity once",
               {{"other", field(found)}});
        value = *v * u.to_si;
        found = key;
      }
    }
    return value;
  }
  /// Refuses every field no read has asked for.
  void finish() const;

 private:
  const nlohmann::json& object_;
  std::string path_;
  std::set<std::string> known_;
};

}  // namespace ulel::protocols::detail
