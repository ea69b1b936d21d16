#include "json_object_reader.hpp"

namespace ulel::protocols::detail {
using nlohmann::json;

std::string describeJsonError(const json::exception& e) {
  std::string what = e.what();
  if (what.rfind("[json.exception.", 0) == 0) {
    const auto end = what.find("] ");
    if (end != std::string::npos) what.erase(0, end + 2);
  }
  return what;
}

JsonObjectReader::JsonObjectReader(const json& object, std::string path) : object_(object), path_(std::move(path)) {}

bool JsonObjectReader::has(const std::string& key) {
  known_.insert(key);
  return object_.contains(key);
}

void JsonObjectReader::fail(const std::string& key, const std::string& code, const std::string& what,
                            std::vector<ErrorParam> extra) const {
  std::vector<ErrorParam> params{{"field", field(key)}};
  params.insert(params.end(), std::make_move_iterator(extra.begin()), std::make_move_iterator(extra.end()));
  throw ProtocolError(code, std::move(params), "field '" + field(key) + "' " + what);
}

namespace {
constexpr const char* kMissing = "protocol.file.field_missing";
constexpr const char* kType = "protocol.file.field_type";
}  // namespace

const json& JsonObjectReader::required(const std::string& key) {
  if (!has(key)) fail(key, kMissing, "is missing");
  return object_.at(key);
}

std::optional<double> JsonObjectReader::optionalNumber(const std::string& key) {
  if (!has(key)) return std::nullopt;
  const json& v = object_.at(key);
  if (!v.is_number()) fail(key, kType, "must be a number", {{"expected", "number"}});
  return v.get<double>();
}

double JsonObjectReader::number(const std::string& key) {
  if (!has(key)) fail(key, kMissing, "is missing");
  return *optionalNumber(key);
}

std::optional<int> JsonObjectReader::optionalInteger(const std::string& key) {
  if (!has(key)) return std::nullopt;
  const json& v = object_.at(key);
  if (!v.is_number_integer()) fail(key, kType, "must be an integer", {{"expected", "integer"}});
  const auto x = v.get<long long>();
  if (x < -1000000 || x > 1000000) fail(key, "protocol.file.field_out_of_range", "is out of range");
  return static_cast<int>(x);
}

int JsonObjectReader::integer(const std::string& key) {
  if (!has(key)) fail(key, kMissing, "is missing");
  return *optionalInteger(key);
}

std::optional<std::string> JsonObjectReader::optionalString(const std::string& key) {
  if (!has(key)) return std::nullopt;
  const json& v = object_.at(key);
  if (!v.is_string()) fail(key, kType, "must be a string", {{"expected", "string"}});
  return v.get<std::string>();
}

std::string JsonObjectReader::string(const std::string& key) {
  if (!has(key)) fail(key, kMissing, "is missing");
  return *optionalString(key);
}

const json* JsonObjectReader::optionalObject(const std::string& key) {
  if (!has(key)) return nullptr;
  const json& v = object_.at(key);
  if (!v.is_object()) fail(key, kType, "must be an object", {{"expected", "object"}});
  return &v;
}

const json* JsonObjectReader::optionalArray(const std::string& key) {
  if (!has(key)) return nullptr;
  const json& v = object_.at(key);
  if (!v.is_array()) fail(key, kType, "must be an array", {{"expected", "array"}});
  return &v;
}

void JsonObjectReader::finish() const {
  for (const auto& [key, _] : object_.items()) {
    if (!known_.count(key))
      throw ProtocolError("protocol.file.unknown_field", {{"field", field(key)}}, "unknown field '" + field(key) + "'");
  }
}

}  // namespace ulel::protocols::detail
